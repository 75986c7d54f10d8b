#pragma once
// Tables from CSV files next to the netlist (NETLIST.md 1.1:
// `fileName: data/route.csv`). Numbers separated by commas, semicolons, tabs
// or spaces; lines starting with '#' and a first line that is not numeric (a
// header of column names) are skipped. Every row must have as many numbers
// as the first.
#include <string>
#include <vector>

#include "core/common/source_location.hpp"

namespace causeway::model {

// `file_name` relative to the folder of the netlist that named it (`where`).
std::string resolve_next_to(const std::string& file_name, const SourceLocation& where);

// ModelError naming FILE:LINE for a missing file, a bad number or a ragged row.
std::vector<std::vector<double>> read_table_file(const std::string& path, const SourceLocation& where);

}  // namespace causeway::model
