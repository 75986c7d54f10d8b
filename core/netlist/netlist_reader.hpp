#pragma once
// Reads a netlist YAML file (NETLIST.md section 1) into the AST of
// netlist_ast.hpp. Only reads: names stay unresolved and values unconverted,
// but the syntax is checked completely: every equation, expression, connector
// path, for-header and unit string is parsed, every key is known.
//
// Errors are ModelError at FILE:LINE:COL with the source line as excerpt:
//   rc.yaml:12:5: error: unknown key 'tolerence' in experiment; did you mean 'tolerance'? ...
// The file's text is kept (source_text.hpp) so later stages can quote it too.
//
// Accepted forms beyond the table of NETLIST.md (all in the AST):
//   - `uses`, `import`, `outputs`, `initial`, `do` take a single string or a list;
//   - `extends: T`, `extends: {type: T, <modifiers>}` or a list of those;
//   - parameters: `name: value` or {value, unit, description, min, max, type};
//     a mapping is always this attribute form, so a record given by its fields
//     is written {type: RecordType, value: {field: ...}};
//     variables: {start, fixed, nominal, unit, stateSelect, min, max, description};
//   - when blocks: {when: c, do: [...], elsewhen: [{when: c2, do: [...]}, ...]};
//   - `for` connections may have several iterators ("i in 1:N, j in 1:M") and
//     `connect` may be a list of connection sets.
//   - unquoted Modelica text in flow lists, e.g. [V.p, cell[1].p] and
//     [reinit(v, -0.8*pre(v))], which plain YAML would split (flow_scalars.hpp).
// A model needs at least one of components, equations, extends or models.
#include <string>

#include "core/netlist/netlist_ast.hpp"

namespace causeway::netlist {

// Throws ModelError if the file cannot be read or is not a valid netlist.
ModelDecl read_netlist_file(const std::string& path);
// `file_name` is used in locations and to resolve relative imports.
ModelDecl read_netlist_string(const std::string& text, const std::string& file_name);

}  // namespace causeway::netlist
