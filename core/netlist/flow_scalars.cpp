#include "core/netlist/flow_scalars.hpp"

#include <cctype>

namespace causeway::netlist::yaml {

namespace {

constexpr char kOpenBracket = '\x01';
constexpr char kCloseBracket = '\x02';
constexpr char kComma = '\x03';

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The last non-blank character before `pos` on the same line, or '\n' if none.
char previous_on_line(const std::string& text, std::size_t pos) {
  while (pos > 0) {
    char c = text[--pos];
    if (c == '\n') return '\n';
    if (c != ' ' && c != '\t') return c;
  }
  return '\n';
}

}  // namespace

std::string protect_flow_text(const std::string& text) {
  std::string out = text;
  int flow_depth = 0;    // open [ and { of flow collections
  int nested_depth = 0;  // open ( and subscript [ inside the current plain scalar
  char quote = 0;        // the open quote character, 0 outside quotes
  for (std::size_t pos = 0; pos < text.size(); ++pos) {
    char c = text[pos];
    if (quote) {
      if (quote == '"' && c == '\\')
        ++pos;
      else if (c == quote)
        quote = 0;
      continue;
    }
    char before = pos > 0 ? text[pos - 1] : '\n';
    if (c == '#' && nested_depth == 0 && (before == ' ' || before == '\t' || before == '\n')) {
      while (pos < text.size() && text[pos] != '\n') ++pos;  // a comment
      continue;
    }
    char previous = previous_on_line(text, pos);
    bool value_start = previous == '\n' || previous == ':' || previous == '-' || previous == '?' ||
                       (flow_depth > 0 && (previous == '[' || previous == '{' || previous == ','));
    if (nested_depth > 0) {
      if (c == '\n')
        nested_depth = 0;  // an unbalanced '(' must not swallow the file
      else if (c == '(')
        ++nested_depth;
      else if (c == ')')
        --nested_depth;
      else if (c == '[')
        ++nested_depth, out[pos] = kOpenBracket;
      else if (c == ']')
        --nested_depth, out[pos] = kCloseBracket;
      else if (c == ',')
        out[pos] = kComma;
      continue;
    }
    if ((c == '"' || c == '\'') && value_start) {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (flow_depth > 0 && c == '[' && (is_name_char(before) || before == ')' || before == ']')) {
        nested_depth = 1;
        out[pos] = kOpenBracket;
      } else if (flow_depth > 0 || value_start) {
        ++flow_depth;
      }
    } else if ((c == ']' || c == '}') && flow_depth > 0) {
      --flow_depth;
    } else if (c == '(' && flow_depth > 0) {
      nested_depth = 1;
    }
  }
  return out;
}

std::string restore_flow_text(std::string scalar) {
  for (char& c : scalar) {
    if (c == kOpenBracket)
      c = '[';
    else if (c == kCloseBracket)
      c = ']';
    else if (c == kComma)
      c = ',';
  }
  return scalar;
}

}  // namespace causeway::netlist::yaml
