#pragma once
// Where each symbol of a DaeForm lives in tape memory:
//   [ y (n) | y' (n) | parameters (p) | discrete values (d) | time | initial() flag | cj ]
#include <cstdint>
#include <unordered_map>

#include "core/analysis/dae_form.hpp"
#include "core/compile/tape.hpp"

namespace causeway::compile {

struct InputLayout {
  std::uint32_t slots = 0;       // n
  std::uint32_t parameters = 0;  // p
  std::uint32_t discretes = 0;   // d: relation values, samples, discrete variables, pre values
  symbolic::SymbolMap<std::uint32_t> index;

  std::uint32_t y(std::uint32_t k) const { return k; }
  std::uint32_t yp(std::uint32_t k) const { return slots + k; }
  std::uint32_t parameter(std::uint32_t k) const { return 2 * slots + k; }
  std::uint32_t discrete(std::uint32_t k) const { return 2 * slots + parameters + k; }
  std::uint32_t time() const { return 2 * slots + parameters + discretes; }
  std::uint32_t initial_flag() const { return time() + 1; }
  std::uint32_t cj() const { return time() + 2; }
  std::uint32_t count() const { return time() + 3; }

  explicit InputLayout(const analysis::DaeForm& form);
  TapeBuilder builder() const { return TapeBuilder(index, count(), time(), initial_flag()); }
  // Copies parameter values into a tape's memory.
  void write_parameters(const analysis::DaeForm& form, double* memory) const;
  // Copies the current discrete values (in HybridSystem::discrete_symbols order).
  void write_discretes(const double* values, double* memory) const;
};

}  // namespace causeway::compile
