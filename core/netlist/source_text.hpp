#pragma once
// The text of every netlist read in this process, so that an error raised at
// any later stage can quote the line it points at (Cantera-style excerpts).
// The reader registers each file; instantiation throws located_error(...).
#include <string>

#include "core/common/error.hpp"
#include "core/common/source_location.hpp"

namespace causeway::netlist {

void remember_source(const std::string& file, const std::string& text);
// The line `where` points at, without its line break; "" if unknown.
std::string source_line(const SourceLocation& where);
// A ModelError at `where` whose excerpt is the source line (when known).
ModelError located_error(const std::string& message, const SourceLocation& where,
                         const std::string& component = {});

}  // namespace causeway::netlist
