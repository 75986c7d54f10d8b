#pragma once
// The user error raised when a system is structurally singular: no assignment of
// equations to unknowns exists. It carries the Dulmage–Mendelsohn diagnosis in
// the integer indices of the graph that was analysed, so the caller can name the
// over- and under-determined equations and variables.
#include <string>
#include <utility>

#include "core/common/error.hpp"
#include "core/structure/diagnostics.hpp"

namespace causeway::structure {

class StructuralError : public ModelError {
 public:
  StructuralError(std::string message, DulmageMendelsohn diagnosis)
      : ModelError(std::move(message)), diagnosis_(std::move(diagnosis)) {}

  const DulmageMendelsohn& diagnosis() const { return diagnosis_; }

 private:
  DulmageMendelsohn diagnosis_;
};

}  // namespace causeway::structure
