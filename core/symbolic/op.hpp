#pragma once
// The one operation enum of the symbolic kernel (STYLE.md lesson 3).
#include <cstdint>
#include <string_view>

namespace causeway::symbolic {

enum class Op : std::uint8_t {
  // leaves
  Constant,  // a double
  Symbol,    // an unknown, a parameter or a derivative: identified by SymbolId
  Time,      // the independent variable
  // arithmetic
  Add, Sub, Mul, Div, Pow, Neg,
  // elementary functions of one argument
  Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Exp, Log, Log10, Sqrt,
  Abs, Sign, Floor, Ceil,
  // functions of two arguments
  Atan2, Min, Max, Mod, Rem,
  // relations and logic: values are 1.0 (true) or 0.0 (false)
  Lt, Le, Gt, Ge, Eq, Ne, And, Or, Not,
  // if c then a else b
  IfThenElse,
  // Modelica operators kept symbolic until a later stage gives them meaning
  Der,        // der(x): replaced by derivative symbols when flattening
  Pre,        // pre(x)
  NoEvent,    // noEvent(e): e without generating events
  Smooth,     // smooth(order, e): e, known to be order times differentiable
  Initial,    // initial(): true during initialization
  Sample,     // sample(start, period)
  Edge,       // edge(b)
  Change,     // change(v)
  Delay,      // delay(e, T): e at time - T (T over parameters); events/partition.cpp
  // interpolation tables (interpolation.hpp): the table id is the node's
  // symbol field, the derivative order its value field
  Table1D,  // (u, segment)
  Table2D,  // (u1, u2)
};

// How many arguments an operation takes (-1: not fixed).
int arity(Op op);
// The Modelica name of a function-like operation ("sin", "der", ...), empty for operators.
std::string_view function_name(Op op);
// True for Lt..Ne: the operations that generate events outside noEvent.
bool is_relation(Op op);

}  // namespace causeway::symbolic
