#include "core/netlist/assertion_syntax.hpp"

#include <memory>
#include <string>

#include "core/common/error.hpp"
#include "core/netlist/expression_parser.hpp"

namespace causeway::netlist {
namespace {

constexpr std::string_view kUsage =
    "write assert(condition, \"message\") or assert(condition, \"message\", AssertionLevel.warning)";

std::size_t skip_spaces(std::string_view text, std::size_t at) {
  while (at < text.size() && (text[at] == ' ' || text[at] == '\t')) ++at;
  return at;
}

std::string_view trimmed(std::string_view text) {
  std::size_t first = skip_spaces(text, 0), last = text.size();
  while (last > first && (text[last - 1] == ' ' || text[last - 1] == '\t')) --last;
  return text.substr(first, last - first);
}

SourceLocation at_offset(SourceLocation where, std::size_t offset) {
  if (where.known()) where.column += static_cast<int>(offset);
  return where;
}

}  // namespace

bool is_assertion(std::string_view text) {
  std::size_t at = skip_spaces(text, 0);
  if (text.substr(at, 6) != "assert") return false;
  return skip_spaces(text, at + 6) < text.size() && text[skip_spaces(text, at + 6)] == '(';
}

WhenDecl parse_assertion(std::string_view text, const SourceLocation& where) {
  auto fail = [&](const std::string& what, std::size_t offset) -> ModelError {
    return ModelError("'" + std::string(text) + "': " + what + "; " + std::string(kUsage), at_offset(where, offset));
  };
  const std::size_t open = text.find('(');
  std::size_t close = text.size();
  while (close > open && (text[close - 1] == ' ' || text[close - 1] == '\t')) --close;
  if (close == open || text[close - 1] != ')') throw fail("no closing parenthesis", close);
  --close;  // at the ')'
  // The message is the first string: a condition holds no quotes.
  const std::size_t quote = text.find('"', open);
  if (quote == std::string_view::npos || quote > close) throw fail("no message in quotes", open + 1);
  std::size_t comma = quote;
  while (comma > open + 1 && (text[comma - 1] == ' ' || text[comma - 1] == '\t')) --comma;
  if (comma <= open + 1 || text[comma - 1] != ',') throw fail("a condition, then a comma, before the message", open + 1);
  --comma;
  const std::string_view condition = text.substr(open + 1, comma - open - 1);
  if (trimmed(condition).empty()) throw fail("no condition", open + 1);

  std::string message;
  std::size_t at = quote + 1;
  for (; at < close && text[at] != '"'; ++at) {
    if (text[at] == '\\' && at + 1 < close) ++at;  // \" and \\ stand for themselves
    message += text[at];
  }
  if (at >= close) throw fail("the message's closing quote is missing", quote);
  WhenDecl decl;
  std::string_view rest = trimmed(text.substr(at + 1, close - at - 1));
  if (!rest.empty()) {
    if (rest.front() != ',') throw fail("'" + std::string(rest) + "' after the message", at + 1);
    const std::string_view level = trimmed(rest.substr(1));
    if (level == "AssertionLevel.warning")
      decl.assertion_warning = true;
    else if (level != "AssertionLevel.error")
      throw fail("the level is AssertionLevel.error or AssertionLevel.warning, not '" + std::string(level) + "'",
                 at + 1);
  }

  auto negation = std::make_shared<ExprNode>();
  negation->kind = ExprNode::Kind::Unary;
  negation->unary_operator = UnaryOperator::Not;
  negation->where = at_offset(where, open + 1);
  negation->operands.push_back(parse_expression(condition, at_offset(where, open + 1)));
  decl.condition = std::move(negation);
  decl.condition_text = std::string(trimmed(condition));
  decl.assertion_message = std::move(message);
  decl.where = where;
  return decl;
}

}  // namespace causeway::netlist
