#include "core/symbolic/print.hpp"

#include <charconv>
#include <cmath>
#include <unordered_map>

#include "core/symbolic/interpolation.hpp"
#include "core/symbolic/traversal.hpp"

namespace causeway::symbolic {
namespace {

// Modelica precedence, loosest first.
enum Precedence { kIf = 0, kOr, kAnd, kNot, kRelation, kAdditive, kMultiplicative, kUnary, kPower, kPrimary };

Precedence precedence_of(const Expr& e) {
  switch (e.op()) {
    case Op::IfThenElse: return kIf;
    case Op::Or: return kOr;
    case Op::And: return kAnd;
    case Op::Not: return kNot;
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne: return kRelation;
    case Op::Add: case Op::Sub: return kAdditive;
    case Op::Mul: case Op::Div: return kMultiplicative;
    case Op::Neg: return kUnary;
    case Op::Pow: return kPower;
    case Op::Constant: return e.value() < 0 ? kUnary : kPrimary;
    default: return kPrimary;
  }
}

std::string_view infix(Op op) {
  switch (op) {
    case Op::Add: return " + ";
    case Op::Sub: return " - ";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Pow: return "^";
    case Op::Lt: return " < ";
    case Op::Le: return " <= ";
    case Op::Gt: return " > ";
    case Op::Ge: return " >= ";
    case Op::Eq: return " == ";
    case Op::Ne: return " <> ";
    case Op::And: return " and ";
    case Op::Or: return " or ";
    default: return {};
  }
}

}  // namespace

std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string to_modelica(const Expr& root) {
  Linearized dag = linearize(root);
  std::vector<std::string> text(dag.nodes.size());
  for (std::size_t i = 0; i < dag.nodes.size(); ++i) {
    const Expr& n = dag.nodes[i];
    auto arg = [&](std::size_t k, Precedence needed) {
      const std::string& s = text[dag.arguments[i][k]];
      // Modelica allows a sign only at the start of an arithmetic expression:
      // a*(-b), a - (-2), but -a*b.
      bool signed_operand = precedence_of(n.arg(k)) == kUnary;
      bool leading = k == 0 && (n.op() == Op::Add || n.op() == Op::Sub || n.op() == Op::Mul ||
                                n.op() == Op::Div);
      bool arithmetic = n.op() == Op::Add || n.op() == Op::Sub || n.op() == Op::Mul ||
                        n.op() == Op::Div || n.op() == Op::Pow;
      if (signed_operand && arithmetic && !leading) return "(" + s + ")";
      return precedence_of(n.arg(k)) < needed ? "(" + s + ")" : s;
    };
    std::string s;
    Precedence p = precedence_of(n);
    switch (n.op()) {
      case Op::Constant: s = format_number(n.value()); break;
      case Op::Symbol: s = symbol_name(n.symbol_id()); break;
      case Op::Time: s = "time"; break;
      case Op::Neg: s = "-" + arg(0, kPower); break;
      case Op::Not: s = "not " + arg(0, kRelation); break;
      case Op::IfThenElse:
        s = "if " + arg(0, kOr) + " then " + arg(1, kOr) + " else " + arg(2, kIf);
        break;
      case Op::Add: case Op::Mul: case Op::And: case Op::Or:
        s = arg(0, p) + std::string(infix(n.op())) + arg(1, p);
        break;
      case Op::Sub: case Op::Div:  // left-associative: the right side needs tighter binding
        s = arg(0, p) + std::string(infix(n.op())) + arg(1, Precedence(p + 1));
        break;
      case Op::Pow:
        s = arg(0, kPrimary) + "^" + arg(1, kPrimary);
        break;
      case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
        s = arg(0, kAdditive) + std::string(infix(n.op())) + arg(1, kAdditive);
        break;
      case Op::Table1D: {  // "table(tab.table[:,2], u)", "der1 table(...)" for a derivative
        const Table1D& t = table_1d(static_cast<int>(n.symbol_id()));
        int order = table_order(n.value());
        s = std::string(order ? "derivative" + std::to_string(order) + "_" : "") + "table(\"" +
            t.name() + "\", " + text[dag.arguments[i][0]] + ")";
        break;
      }
      case Op::Table2D: {
        const Table2D& t = table_2d(static_cast<int>(n.symbol_id()));
        int d1 = table_order_1(n.value()), d2 = table_order_2(n.value());
        s = std::string(d1 || d2 ? "derivative" + std::to_string(d1) + std::to_string(d2) + "_" : "") +
            "table(\"" + t.name() + "\", " + text[dag.arguments[i][0]] + ", " + text[dag.arguments[i][1]] + ")";
        break;
      }
      default: {
        s = std::string(function_name(n.op())) + "(";
        for (std::size_t k = 0; k < n.arity(); ++k) {
          if (k > 0) s += ", ";
          s += text[dag.arguments[i][k]];
        }
        s += ")";
      }
    }
    text[i] = std::move(s);
  }
  return text[dag.roots[0]];
}

}  // namespace causeway::symbolic
