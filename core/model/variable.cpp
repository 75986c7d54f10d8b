#include "core/model/variable.hpp"

#include "core/common/error.hpp"

namespace causeway::model {

StateSelect parse_state_select(const std::string& text, const SourceLocation& where) {
  if (text == "never") return StateSelect::Never;
  if (text == "avoid") return StateSelect::Avoid;
  if (text == "default") return StateSelect::Default;
  if (text == "prefer") return StateSelect::Prefer;
  if (text == "always") return StateSelect::Always;
  throw ModelError("unknown stateSelect '" + text + "'; valid: never, avoid, default, prefer, always",
                   where);
}

const char* to_string(StateSelect s) {
  switch (s) {
    case StateSelect::Never: return "never";
    case StateSelect::Avoid: return "avoid";
    case StateSelect::Default: return "default";
    case StateSelect::Prefer: return "prefer";
    case StateSelect::Always: return "always";
  }
  return "default";
}

void ArrayParameter::assign_vector(std::vector<symbolic::Expr> values) {
  matrix = false;
  rows = values.size();
  columns = 1;
  elements = std::move(values);
}

void ArrayParameter::assign_matrix(std::size_t row_count, std::size_t column_count,
                                   std::vector<symbolic::Expr> values) {
  matrix = true;
  rows = row_count;
  columns = column_count;
  elements = std::move(values);
}

}  // namespace causeway::model
