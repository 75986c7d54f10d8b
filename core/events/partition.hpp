#pragma once
// Separates the discrete part of a flat system (hybrid_system.hpp): discrete
// variables leave the continuous unknowns, their equations become discrete
// equations, and relations, pre(), edge(), change() and sample() in every
// equation are replaced by discrete symbols. What is left is a continuous DAE
// for the structural analysis.
#include "core/events/hybrid_system.hpp"
#include "core/flatten/flat_system.hpp"

namespace causeway::events {

// Modifies `flat` in place. ModelError for a discrete variable that is not
// assigned as `v = expression`, or pre() of something that is not a variable.
HybridSystem partition(flatten::FlatSystem& flat);

}  // namespace causeway::events
