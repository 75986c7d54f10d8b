#include "core/solve/dae_problem.hpp"

#include <limits>

namespace causeway::solve {

double DaeProblem::next_time_event(double) const { return std::numeric_limits<double>::infinity(); }

}  // namespace causeway::solve
