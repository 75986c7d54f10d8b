#pragma once
// Where a piece of user input came from, so every error can point at it.
#include <string>

namespace causeway {

struct SourceLocation {
  std::string file;  // path as the user gave it; empty when not from a file
  int line = 0;      // 1-based; 0 means unknown
  int column = 0;    // 1-based; 0 means unknown

  bool known() const { return line > 0; }
  // "FILE:LINE:COL" (or what is known of it).
  std::string str() const;
};

}  // namespace causeway
