#pragma once
// Two tiers of failure (STYLE.md lesson 6):
//  - ModelError: the user's model or input is wrong. Carries a location and the
//    component path so the message can be acted on. The CLI exits 1.
//  - internal_error(): a broken invariant of Causeway itself.
// SolverError (solve/) is the third kind: the run started and failed (exit 3).
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/source_location.hpp"

namespace causeway {

class ModelError : public std::runtime_error {
 public:
  ModelError(std::string message, SourceLocation where = {}, std::string component = {},
             std::string excerpt = {});

  const std::string& message() const { return message_; }
  const SourceLocation& where() const { return where_; }
  const std::string& component() const { return component_; }
  // The same error, attributed to a component when it names none yet.
  ModelError in_component(const std::string& component) const;
  // "FILE:LINE:COL: error: MESSAGE (in component X)\n  excerpt\n  ^"
  std::string formatted() const;

 private:
  std::string message_;
  SourceLocation where_;
  std::string component_;
  std::string excerpt_;
};

// Throws std::logic_error("internal error: ...").
[[noreturn]] void internal_error(const std::string& what);

// The names among `candidates` closest to `name` (edit distance), best first,
// for "did you mean" hints. At most `limit` names.
std::vector<std::string> closest_names(const std::string& name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t limit = 3);

}  // namespace causeway
