#include "core/structure/bipartite_graph.hpp"

#include <algorithm>
#include <string>

#include "core/common/error.hpp"

namespace causeway::structure {

int BipartiteGraph::add_equation(std::vector<int> variables) {
  std::sort(variables.begin(), variables.end());
  variables.erase(std::unique(variables.begin(), variables.end()), variables.end());
  if (!variables.empty() && (variables.front() < 0 || variables.back() >= num_variables)) {
    internal_error("add_equation: variable index out of range");
  }
  equation_variables.push_back(std::move(variables));
  return num_equations++;
}

int BipartiteGraph::add_variable() { return num_variables++; }

std::vector<std::vector<int>> BipartiteGraph::variable_equations() const {
  std::vector<std::vector<int>> transpose(num_variables);
  for (int e = 0; e < num_equations; ++e) {
    for (int v : equation_variables[e]) transpose[v].push_back(e);
  }
  return transpose;
}

int Matching::size() const {
  return static_cast<int>(std::count_if(equation_to_variable.begin(), equation_to_variable.end(),
                                        [](int v) { return v != kNone; }));
}

namespace {
int decimal_digits(int n) {
  int digits = 1;
  while (n >= 10) {
    n /= 10;
    ++digits;
  }
  return digits;
}
}  // namespace

// Layout: one header line per decimal digit of the variable index (read top to
// bottom), then one line per equation: its index, then per variable 'M' (matched
// to this equation), 'x' (occurs) or '.'.
std::string incidence_string(const BipartiteGraph& graph, const Matching* matching) {
  const int label_width = decimal_digits(std::max(graph.num_equations - 1, 0));
  const int header_lines = decimal_digits(std::max(graph.num_variables - 1, 0));
  std::string out;
  for (int line = header_lines - 1; line >= 0; --line) {
    out.append(label_width + 1, ' ');
    for (int v = 0; v < graph.num_variables; ++v) {
      int digit = v;
      for (int k = 0; k < line; ++k) digit /= 10;
      out += static_cast<char>('0' + digit % 10);
    }
    out += '\n';
  }
  for (int e = 0; e < graph.num_equations; ++e) {
    std::string label = std::to_string(e);
    out.append(label_width - static_cast<int>(label.size()), ' ');
    out += label;
    out += ' ';
    std::string row(graph.num_variables, '.');
    for (int v : graph.equation_variables[e]) row[v] = 'x';
    if (matching != nullptr && e < static_cast<int>(matching->equation_to_variable.size())) {
      int matched = matching->equation_to_variable[e];
      if (matched != kNone) row[matched] = 'M';
    }
    out += row;
    out += '\n';
  }
  return out;
}

std::string index_list(const std::vector<int>& indices) {
  std::string out;
  for (int i : indices) out += (out.empty() ? "" : ", ") + std::to_string(i);
  return out;
}

}  // namespace causeway::structure
