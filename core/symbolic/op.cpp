#include "core/symbolic/op.hpp"

namespace causeway::symbolic {

int arity(Op op) {
  switch (op) {
    case Op::Constant: case Op::Symbol: case Op::Time: case Op::Initial:
      return 0;
    case Op::Neg: case Op::Sin: case Op::Cos: case Op::Tan: case Op::Asin: case Op::Acos:
    case Op::Atan: case Op::Sinh: case Op::Cosh: case Op::Tanh: case Op::Exp: case Op::Log:
    case Op::Log10: case Op::Sqrt: case Op::Abs: case Op::Sign: case Op::Floor: case Op::Ceil:
    case Op::Not: case Op::Der: case Op::Pre: case Op::NoEvent: case Op::Edge: case Op::Change:
      return 1;
    case Op::IfThenElse:
      return 3;
    default:
      return 2;
  }
}

std::string_view function_name(Op op) {
  switch (op) {
    case Op::Sin: return "sin";
    case Op::Cos: return "cos";
    case Op::Tan: return "tan";
    case Op::Asin: return "asin";
    case Op::Acos: return "acos";
    case Op::Atan: return "atan";
    case Op::Sinh: return "sinh";
    case Op::Cosh: return "cosh";
    case Op::Tanh: return "tanh";
    case Op::Exp: return "exp";
    case Op::Log: return "log";
    case Op::Log10: return "log10";
    case Op::Sqrt: return "sqrt";
    case Op::Abs: return "abs";
    case Op::Sign: return "sign";
    case Op::Floor: return "floor";
    case Op::Ceil: return "ceil";
    case Op::Atan2: return "atan2";
    case Op::Min: return "min";
    case Op::Max: return "max";
    case Op::Mod: return "mod";
    case Op::Rem: return "rem";
    case Op::Der: return "der";
    case Op::Pre: return "pre";
    case Op::NoEvent: return "noEvent";
    case Op::Smooth: return "smooth";
    case Op::Initial: return "initial";
    case Op::Sample: return "sample";
    case Op::Edge: return "edge";
    case Op::Change: return "change";
    case Op::Delay: return "delay";
    case Op::Table1D: return "table1D";
    case Op::Table2D: return "table2D";
    default: return {};
  }
}

bool is_relation(Op op) { return op >= Op::Lt && op <= Op::Ne; }

}  // namespace causeway::symbolic
