#pragma once
// Reading the files a netlist imports (`import: [lib/cells.yaml]`), whose
// `models` become usable types. Paths are resolved by the reader against the
// folder of the importing file (ImportDecl::resolved).
#include <vector>

#include "core/netlist/netlist_ast.hpp"

namespace causeway::netlist {

// The files `root` imports, directly or through other imports, each read once,
// in dependency order (a file after the files it imports). Throws ModelError
// at the import for a missing file or an import cycle.
std::vector<ModelDecl> read_imports(const ModelDecl& root);

}  // namespace causeway::netlist
