#pragma once
// Wording of "did you mean" hints, shared by every netlist error that names a
// wrong word (unit, function, key), so they all read alike.
#include <string>
#include <vector>

namespace causeway::netlist {

// "; did you mean 'tolerance'?" (closest names first), or "" if nothing is close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);
// "'a', 'b', 'c'"
std::string quoted_list(const std::vector<std::string>& names);

}  // namespace causeway::netlist
