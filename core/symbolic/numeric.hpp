#pragma once
// Numerical meaning of each operation, shared by constant folding, the slow
// evaluator and the compiled tape so they can never disagree.
#include <cmath>

#include "core/symbolic/op.hpp"

namespace causeway::symbolic {

// Modelica's div semantics: truncation toward zero.
inline double modelica_rem(double x, double y) { return x - std::trunc(x / y) * y; }
inline double modelica_mod(double x, double y) { return x - std::floor(x / y) * y; }
inline double truth(bool b) { return b ? 1.0 : 0.0; }

// Value of a numeric operation on already-evaluated arguments. Operations with
// no value of their own (Der, Pre, Sample, ...) are the caller's business.
inline double apply_op(Op op, double a, double b = 0.0, double c = 0.0) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Pow: return std::pow(a, b);
    case Op::Neg: return -a;
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Asin: return std::asin(a);
    case Op::Acos: return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Sinh: return std::sinh(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Tanh: return std::tanh(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Log10: return std::log10(a);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Abs: return std::fabs(a);
    case Op::Sign: return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
    case Op::Floor: return std::floor(a);
    case Op::Ceil: return std::ceil(a);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Min: return a < b ? a : b;
    case Op::Max: return a > b ? a : b;
    case Op::Mod: return modelica_mod(a, b);
    case Op::Rem: return modelica_rem(a, b);
    case Op::Lt: return truth(a < b);
    case Op::Le: return truth(a <= b);
    case Op::Gt: return truth(a > b);
    case Op::Ge: return truth(a >= b);
    case Op::Eq: return truth(a == b);
    case Op::Ne: return truth(a != b);
    case Op::And: return truth(a != 0.0 && b != 0.0);
    case Op::Or: return truth(a != 0.0 || b != 0.0);
    case Op::Not: return truth(a == 0.0);
    case Op::IfThenElse: return a != 0.0 ? b : c;
    case Op::NoEvent: return a;
    case Op::Smooth: return b;
    default: return std::nan("");
  }
}

// True when apply_op gives the operation's value (so constants may be folded).
inline bool is_numeric(Op op) {
  switch (op) {
    case Op::Constant: case Op::Symbol: case Op::Time: case Op::Der: case Op::Pre:
    case Op::Initial: case Op::Sample: case Op::Edge: case Op::Change: case Op::Delay:
    case Op::Table1D: case Op::Table2D:  // need their node's table: interpolation.hpp
      return false;
    default:
      return true;
  }
}

}  // namespace causeway::symbolic
