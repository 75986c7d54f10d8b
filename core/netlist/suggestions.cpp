#include "core/netlist/suggestions.hpp"

#include "core/common/error.hpp"

namespace causeway::netlist {

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  auto close = closest_names(name, candidates);
  if (close.empty()) return {};
  return "; did you mean " + quoted_list(close) + "?";
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) out += (k ? ", '" : "'") + names[k] + "'";
  return out;
}

}  // namespace causeway::netlist
