#include "core/analysis/singularity_report.hpp"

namespace causeway::analysis {
namespace {

constexpr std::size_t kListed = 12;  // beyond this, a count

std::string list_equations(const WorkingSystem& system, const std::vector<int>& equations) {
  std::string out;
  for (std::size_t k = 0; k < equations.size() && k < kListed; ++k)
    out += "\n      " + system.describe(system.equations[equations[k]]);
  if (equations.size() > kListed)
    out += "\n      ... and " + std::to_string(equations.size() - kListed) + " more";
  return out;
}

std::string list_variables(const WorkingSystem& system, const std::vector<int>& variables) {
  std::string out;
  for (std::size_t k = 0; k < variables.size() && k < kListed; ++k) {
    const auto& v = system.variables[variables[k]];
    out += (k ? ", " : "") + v.name;
  }
  if (variables.size() > kListed) out += ", ... and " + std::to_string(variables.size() - kListed) + " more";
  return out;
}

}  // namespace

ModelError singularity_error(const std::string& headline, const WorkingSystem& system,
                             const structure::DulmageMendelsohn& d) {
  std::string message = headline;
  SourceLocation where;
  std::string component;
  if (!d.overdetermined_equations.empty()) {
    message += "\n  over-determined: " + std::to_string(d.overdetermined_equations.size()) +
               " equations for " + std::to_string(d.overdetermined_variables.size()) +
               " unknowns";
    if (!d.overdetermined_variables.empty())
      message += " (" + list_variables(system, d.overdetermined_variables) + ")";
    message += ":" + list_equations(system, d.overdetermined_equations);
    where = system.where(system.equations[d.overdetermined_equations.front()]);
  }
  if (!d.underdetermined_variables.empty()) {
    message += "\n  under-determined: " + std::to_string(d.underdetermined_variables.size()) +
               " unknowns (" + list_variables(system, d.underdetermined_variables) + ") in only " +
               std::to_string(d.underdetermined_equations.size()) + " equations";
    if (!d.underdetermined_equations.empty())
      message += ":" + list_equations(system, d.underdetermined_equations);
    const auto& v = system.variables[d.underdetermined_variables.front()];
    if (!where.known()) where = v.where;
    component = v.component;
    message += "\n  hint: a missing reference (such as a ground) or a missing connection "
               "leaves unknowns free";
  }
  return ModelError(message, where, component);
}

}  // namespace causeway::analysis
