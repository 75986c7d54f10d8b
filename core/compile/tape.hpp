#pragma once
// A flat instruction tape: expressions compiled once into a list of
// three-address instructions over one memory array, so evaluation never walks
// expression trees. Common subexpressions (shared DAG nodes) are computed once.
//
// Memory layout: [inputs | constants | temporaries]. The caller writes the
// inputs (e.g. y, y', parameters, time), runs the tape, reads the outputs.
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/symbolic/expr.hpp"
#include "core/symbolic/symbol_map.hpp"

namespace causeway::compile {

struct Instruction {
  symbolic::Op op;
  std::uint32_t result;
  std::uint32_t a, b, c;
};

class Tape {
 public:
  // Runs every instruction over `memory` (sized memory_size(), constants and
  // inputs already in place; see fresh_memory()).
  void run(double* memory) const;
  std::vector<double> fresh_memory() const;  // constants filled in, inputs 0
  std::size_t memory_size() const { return memory_size_; }
  const std::vector<std::uint32_t>& outputs() const { return outputs_; }
  std::size_t instructions() const { return code_.size(); }

 private:
  friend class TapeBuilder;
  std::vector<Instruction> code_;
  std::vector<std::pair<std::uint32_t, double>> constants_;
  std::vector<std::uint32_t> outputs_;
  std::size_t memory_size_ = 0;
};

class TapeBuilder {
 public:
  // `inputs`: symbol → memory index (< input_count). `time_input` and
  // `initial_input` are the memory indices of time and of the initial() flag.
  TapeBuilder(symbolic::SymbolMap<std::uint32_t> inputs, std::uint32_t input_count,
              std::uint32_t time_input, std::uint32_t initial_input);
  // ModelError when an expression uses something a tape cannot evaluate
  // (a symbol that is not an input, or pre()/sample() before events exist).
  Tape build(std::span<const symbolic::Expr> outputs) const;

 private:
  symbolic::SymbolMap<std::uint32_t> inputs_;
  std::uint32_t input_count_;
  std::uint32_t time_input_;
  std::uint32_t initial_input_;
};

}  // namespace causeway::compile
