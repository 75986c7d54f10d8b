#pragma once
// Lets Modelica text appear unquoted inside YAML flow collections, as the
// netlist contract writes it: `[V.p, cell[1].p]`, `connect: [cell[i].n, cell[i+1].p]`,
// `do: [reinit(v, -0.8*pre(v))]`. Plain YAML reads '[' ']' ',' there as flow
// indicators. Before parsing, the brackets of subscripts and the commas and
// brackets inside parentheses or subscripts are swapped for control bytes of
// the same length (so every line:column stays right); restore_flow_text()
// swaps them back in each scalar read. A '[' is a subscript when it follows a
// name character, ')' or ']' directly; anywhere else it opens a flow list.
#include <string>

namespace causeway::netlist::yaml {

std::string protect_flow_text(const std::string& text);
std::string restore_flow_text(std::string scalar);

}  // namespace causeway::netlist::yaml
