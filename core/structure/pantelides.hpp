#pragma once
// Pantelides' index reduction (C. C. Pantelides, "The consistent initialization
// of differential-algebraic systems", SIAM J. Sci. Stat. Comput. 9(2), 1988),
// in the form Modelica tools use: equations are matched one at a time to
// highest-derivative variables; when no augmenting path exists, the equations
// and variables visited by the failed search (a set violating Hall's condition)
// are differentiated and the search repeats from the derivative of the equation.
//
// Conventions:
//  - variable_derivative[x] == der_x when der(x) is a variable (kNone otherwise).
//    A variable with a derivative is a state candidate: known for the matching.
//  - Differentiating equation e structurally gives incidence
//    vars(e) ∪ {der(v) : v ∈ vars(e)}; missing derivative variables are appended.
//  - Structural index (Pryce, BIT 41(2) 2001, "A simple structural analysis
//    method for DAEs", §4): index = max_e (times e was differentiated)
//    + 1 if some variable is algebraic (it has neither a derivative nor an
//    integral in the reduced system), else + 0. So an ODE has index 0, a
//    semi-explicit index-1 DAE (or a purely algebraic system) index 1, the
//    Cartesian pendulum index 3.
#include <vector>

#include "core/structure/bipartite_graph.hpp"
#include "core/structure/structural_error.hpp"

namespace causeway::structure {

struct IndexReduction {
  // The input graph plus the appended differentiated equations and new
  // derivative variables (input indices are unchanged).
  BipartiteGraph graph;
  std::vector<int> variable_derivative;  // per variable: its time derivative, or kNone
  std::vector<int> variable_integral;    // inverse of variable_derivative
  std::vector<int> variable_order;       // derivative order: 0 if variable_integral is kNone
  std::vector<int> equation_derivative;  // per equation: its time derivative, or kNone
  std::vector<int> equation_integral;    // inverse of equation_derivative
  std::vector<int> equation_order;       // times differentiated: 0 for input equations
  // Perfect matching of the highest-derivative equations (equation_derivative ==
  // kNone) to the highest-derivative variables (variable_derivative == kNone).
  // Lower equations and state candidates are unmatched.
  Matching matching;
  int differentiated_equations = 0;  // equations appended (each differentiation counts)
  int index = 0;                     // structural index, as defined above
  int num_input_equations = 0;
  int num_input_variables = 0;
};

// `variable_derivative` is the input derivative map (x -> der_x), sized
// graph.num_variables, or empty when no derivatives occur.
// Throws StructuralError (indices of the input graph) when the system is
// structurally singular: the standard precondition is that equations can be
// matched to distinct variable families (x, der(x), der(der(x)), ... count as
// one unknown: Pryce's signature matrix has a finite transversal); otherwise
// no number of differentiations helps. The error names each family by its
// undifferentiated variable.
IndexReduction pantelides(const BipartiteGraph& graph, std::vector<int> variable_derivative);

}  // namespace causeway::structure
