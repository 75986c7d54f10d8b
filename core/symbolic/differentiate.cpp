#include "core/symbolic/differentiate.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/common/error.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/interpolation.hpp"
#include "core/symbolic/traversal.hpp"

namespace causeway::symbolic {
namespace {

// Forward-mode chain rule over the DAG. `leaf` gives the derivative of
// symbols and of time; everything else follows the textbook rules.
template <class Leaf>
Expr chain_rule(const Expr& root, const Leaf& leaf) {
  detail::Scratch<Linearized> scratch;
  Linearized& dag = *scratch;
  linearize_into(std::span(&root, 1), dag);
  detail::Scratch<std::vector<Expr>> d_scratch;
  std::vector<Expr>& d = *d_scratch;
  d.resize(dag.nodes.size());
  for (std::size_t i = 0; i < dag.nodes.size(); ++i) {
    const Expr& n = dag.nodes[i];
    auto da = [&](std::size_t k) { return d[dag.arguments[i][k]]; };
    auto a = [&](std::size_t k) { return n.arg(k); };
    Expr r;
    switch (n.op()) {
      case Op::Constant: r = 0.0; break;
      case Op::Symbol: case Op::Time: r = leaf(n); break;
      case Op::Add: r = da(0) + da(1); break;
      case Op::Sub: r = da(0) - da(1); break;
      case Op::Mul: r = da(0) * a(1) + a(0) * da(1); break;
      case Op::Div: r = da(0) / a(1) - a(0) * da(1) / (a(1) * a(1)); break;
      case Op::Neg: r = -da(0); break;
      case Op::Pow:
        if (da(1).is_constant(0.0))  // exponent constant in time or wrt
          r = a(1) * pow(a(0), a(1) - 1.0) * da(0);
        else
          r = n * (da(1) * log(a(0)) + a(1) * da(0) / a(0));
        break;
      case Op::Sin: r = cos(a(0)) * da(0); break;
      case Op::Cos: r = -(sin(a(0)) * da(0)); break;
      case Op::Tan: r = da(0) / (cos(a(0)) * cos(a(0))); break;
      case Op::Asin: r = da(0) / sqrt(1.0 - a(0) * a(0)); break;
      case Op::Acos: r = -(da(0) / sqrt(1.0 - a(0) * a(0))); break;
      case Op::Atan: r = da(0) / (1.0 + a(0) * a(0)); break;
      case Op::Sinh: r = cosh(a(0)) * da(0); break;
      case Op::Cosh: r = sinh(a(0)) * da(0); break;
      case Op::Tanh: r = (1.0 - n * n) * da(0); break;
      case Op::Exp: r = n * da(0); break;
      case Op::Log: r = da(0) / a(0); break;
      case Op::Log10: r = da(0) / (a(0) * std::log(10.0)); break;
      case Op::Sqrt: r = da(0) / (2.0 * n); break;
      case Op::Abs: r = Expr::create(Op::Sign, {a(0)}) * da(0); break;
      case Op::Sign: case Op::Floor: case Op::Ceil: r = 0.0; break;
      case Op::Atan2:  // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
        r = (a(1) * da(0) - a(0) * da(1)) / (a(0) * a(0) + a(1) * a(1));
        break;
      case Op::Min:
        r = if_then_else(no_event(less(a(0), a(1))), da(0), da(1));
        break;
      case Op::Max:
        r = if_then_else(no_event(greater(a(0), a(1))), da(0), da(1));
        break;
      case Op::Mod:
        r = da(0) - Expr::create(Op::Floor, {a(0) / a(1)}) * da(1);
        break;
      case Op::Rem:  // trunc(x/y) is piecewise constant, like floor
        r = da(0) - (a(0) - n) / a(1) * da(1);
        break;
      case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
      case Op::And: case Op::Or: case Op::Not: case Op::Initial: case Op::Sample:
      case Op::Edge: case Op::Change: case Op::Pre:
        r = 0.0;  // piecewise constant between events
        break;
      case Op::IfThenElse: r = if_then_else(a(0), da(1), da(2)); break;
      case Op::NoEvent: r = no_event(da(0)); break;
      case Op::Smooth:
        r = Expr::create(Op::Smooth, {a(0).is_constant() && a(0).value() > 0 ? a(0) - 1.0 : a(0),
                                      da(1)});
        break;
      case Op::Table1D:  // the segment is piecewise constant
        r = table_lookup(static_cast<int>(n.symbol_id()), a(0), a(1), table_order(n.value()) + 1) * da(0);
        break;
      case Op::Table2D: {
        int id = static_cast<int>(n.symbol_id());
        int d1 = table_order_1(n.value()), d2 = table_order_2(n.value());
        r = table_lookup_2d(id, a(0), a(1), d1 + 1, d2) * da(0) +
            table_lookup_2d(id, a(0), a(1), d1, d2 + 1) * da(1);
        break;
      }
      case Op::Der:
        internal_error("differentiate: der() must be replaced by derivative symbols first");
      case Op::Delay:
        internal_error("differentiate: delay() must be replaced by its delayed value first");
    }
    d[i] = r;
  }
  return d[dag.roots[0]];
}

// Polynomial degree of e in v, capped at 2 ("non-linear"); 0 means free of v.
int degree_in(const Expr& root, SymbolId v) {
  detail::Scratch<Linearized> scratch;
  Linearized& dag = *scratch;
  linearize_into(std::span(&root, 1), dag);
  detail::Scratch<std::vector<int>> degree_scratch;
  std::vector<int>& degree = *degree_scratch;
  degree.resize(dag.nodes.size());
  for (std::size_t i = 0; i < dag.nodes.size(); ++i) {
    const Expr& n = dag.nodes[i];
    auto deg = [&](std::size_t k) { return degree[dag.arguments[i][k]]; };
    int g = 0;
    switch (n.op()) {
      case Op::Symbol: g = n.symbol_id() == v ? 1 : 0; break;
      case Op::Add: case Op::Sub: g = std::max(deg(0), deg(1)); break;
      case Op::Neg: g = deg(0); break;
      case Op::Mul: g = std::min(2, deg(0) + deg(1)); break;
      case Op::Div: g = deg(1) > 0 ? 2 : deg(0); break;
      default:
        for (std::size_t k = 0; k < n.arity(); ++k)
          if (deg(k) > 0) g = 2;
    }
    degree[i] = g;
  }
  return degree[dag.roots[0]];
}

}  // namespace

Expr differentiate(const Expr& e, SymbolId wrt) {
  return chain_rule(e, [wrt](const Expr& leaf) -> Expr {
    return leaf.is_symbol() && leaf.symbol_id() == wrt ? 1.0 : 0.0;
  });
}

Expr differentiate_time(const Expr& e, const std::function<Expr(SymbolId)>& derivative_of) {
  return chain_rule(e, [&](const Expr& leaf) -> Expr {
    return leaf.is_symbol() ? derivative_of(leaf.symbol_id()) : Expr(1.0);
  });
}

namespace {

// The common shape, solved without differentiating: a signed sum of terms of
// which exactly one holds v, as v, c*v, v*c or v/c with c free of v.
std::optional<LinearSolution> solve_linear_sum(const Expr& residual, SymbolId v) {
  detail::Scratch<std::vector<std::pair<Expr, double>>> terms_scratch, stack_scratch;
  std::vector<std::pair<Expr, double>>& terms = *terms_scratch;
  std::vector<std::pair<Expr, double>>& stack = *stack_scratch;
  terms.clear();
  stack.clear();
  stack.emplace_back(residual, 1.0);
  while (!stack.empty()) {
    auto [e, sign] = stack.back();
    stack.pop_back();
    switch (e.op()) {
      case Op::Add: stack.push_back({e.arg(1), sign}); stack.push_back({e.arg(0), sign}); break;
      case Op::Sub: stack.push_back({e.arg(1), -sign}); stack.push_back({e.arg(0), sign}); break;
      case Op::Neg: stack.push_back({e.arg(0), -sign}); break;
      default: terms.emplace_back(e, sign);
    }
  }
  auto is_v = [v](const Expr& e) { return e.is_symbol() && e.symbol_id() == v; };
  std::optional<Expr> coefficient;
  Expr rest = 0.0;
  for (const auto& [term, sign] : terms) {
    if (!depends_on(term, v)) {
      rest = sign > 0 ? rest + term : rest - term;
      continue;
    }
    if (coefficient) return std::nullopt;  // v in two terms: leave it to the general path
    Expr c;
    if (is_v(term)) c = 1.0;
    else if (term.op() == Op::Mul && is_v(term.arg(0)) && !depends_on(term.arg(1), v)) c = term.arg(1);
    else if (term.op() == Op::Mul && is_v(term.arg(1)) && !depends_on(term.arg(0), v)) c = term.arg(0);
    else if (term.op() == Op::Div && is_v(term.arg(0)) && !depends_on(term.arg(1), v)) c = 1.0 / term.arg(1);
    else return std::nullopt;
    coefficient = sign > 0 ? c : -c;
  }
  if (!coefficient || coefficient->is_constant(0.0)) return std::nullopt;
  return LinearSolution{-rest / *coefficient, *coefficient};
}

}  // namespace

std::optional<LinearSolution> solve_linear(const Expr& residual, SymbolId v) {
  if (auto quick = solve_linear_sum(residual, v)) return quick;
  if (degree_in(residual, v) != 1) return std::nullopt;
  Expr coefficient = differentiate(residual, v);
  if (coefficient.is_constant(0.0)) return std::nullopt;
  Expr rest = rewrite(residual, [v](const Expr& n) -> std::optional<Expr> {
    if (n.is_symbol() && n.symbol_id() == v) return Expr(0.0);
    return std::nullopt;
  });
  return LinearSolution{-rest / coefficient, coefficient};
}

}  // namespace causeway::symbolic

namespace causeway::symbolic {
namespace {

// The partial derivative of node n with respect to its argument j.
Expr local_partial(const Expr& n, std::size_t j) {
  auto a = [&](std::size_t k) { return n.arg(k); };
  switch (n.op()) {
    case Op::Add: return 1.0;
    case Op::Sub: return j == 0 ? Expr(1.0) : Expr(-1.0);
    case Op::Mul: return j == 0 ? a(1) : a(0);
    case Op::Div: return j == 0 ? 1.0 / a(1) : -(a(0) / (a(1) * a(1)));
    case Op::Neg: return -1.0;
    case Op::Pow:
      if (j == 0) return a(1) * pow(a(0), a(1) - 1.0);
      return a(1).is_constant() ? Expr(0.0) : n * log(a(0));
    case Op::Sin: return cos(a(0));
    case Op::Cos: return -sin(a(0));
    case Op::Tan: return 1.0 / (cos(a(0)) * cos(a(0)));
    case Op::Asin: return 1.0 / sqrt(1.0 - a(0) * a(0));
    case Op::Acos: return -(1.0 / sqrt(1.0 - a(0) * a(0)));
    case Op::Atan: return 1.0 / (1.0 + a(0) * a(0));
    case Op::Sinh: return cosh(a(0));
    case Op::Cosh: return sinh(a(0));
    case Op::Tanh: return 1.0 - n * n;
    case Op::Exp: return n;
    case Op::Log: return 1.0 / a(0);
    case Op::Log10: return 1.0 / (a(0) * std::log(10.0));
    case Op::Sqrt: return 0.5 / n;
    case Op::Abs: return Expr::create(Op::Sign, {a(0)});
    case Op::Atan2: {
      Expr r2 = a(0) * a(0) + a(1) * a(1);
      return j == 0 ? a(1) / r2 : -(a(0) / r2);
    }
    case Op::Min: {
      Expr first = no_event(less(a(0), a(1)));
      return j == 0 ? if_then_else(first, 1.0, 0.0) : if_then_else(first, 0.0, 1.0);
    }
    case Op::Max: {
      Expr first = no_event(greater(a(0), a(1)));
      return j == 0 ? if_then_else(first, 1.0, 0.0) : if_then_else(first, 0.0, 1.0);
    }
    case Op::Mod: return j == 0 ? Expr(1.0) : -Expr::create(Op::Floor, {a(0) / a(1)});
    case Op::Rem: return j == 0 ? Expr(1.0) : -((a(0) - n) / a(1));
    case Op::IfThenElse:
      if (j == 0) return 0.0;
      return j == 1 ? if_then_else(a(0), 1.0, 0.0) : if_then_else(a(0), 0.0, 1.0);
    case Op::NoEvent: return 1.0;
    case Op::Smooth: return j == 0 ? Expr(0.0) : Expr(1.0);
    case Op::Table1D:
      if (j == 1) return 0.0;
      return table_lookup(static_cast<int>(n.symbol_id()), a(0), a(1), table_order(n.value()) + 1);
    case Op::Table2D: {
      int id = static_cast<int>(n.symbol_id());
      int d1 = table_order_1(n.value()), d2 = table_order_2(n.value());
      return j == 0 ? table_lookup_2d(id, a(0), a(1), d1 + 1, d2) : table_lookup_2d(id, a(0), a(1), d1, d2 + 1);
    }
    case Op::Der:
      internal_error("gradient: der() must be replaced by derivative symbols first");
    default:
      return 0.0;  // piecewise constant
  }
}

// The adjoint contributions of one gradient sweep: per node, a list in the
// order they were made, kept as linked entries in one array (most nodes get
// exactly one).
struct Contributions {
  struct Entry {
    Expr value;
    std::int32_t next;
  };
  std::vector<std::int32_t> head, tail;
  std::vector<Entry> entries;
  void reset(std::size_t nodes) {
    head.assign(nodes, -1);
    tail.assign(nodes, -1);
    entries.clear();
  }
  void add(std::size_t node, const Expr& value) {
    auto k = static_cast<std::int32_t>(entries.size());
    entries.push_back({value, -1});
    if (head[node] < 0) head[node] = k;
    else entries[tail[node]].next = k;
    tail[node] = k;
  }
};

void gradient_sweep(const Expr& e, std::vector<std::pair<SymbolId, Expr>>& result,
                    const std::span<const std::uint8_t>* wanted);

}  // namespace

std::vector<std::pair<SymbolId, Expr>> gradient(const Expr& e) {
  std::vector<std::pair<SymbolId, Expr>> result;
  gradient_into(e, result);
  return result;
}

void gradient_into(const Expr& e, std::vector<std::pair<SymbolId, Expr>>& result) {
  gradient_sweep(e, result, nullptr);
}

void gradient_into(const Expr& e, std::vector<std::pair<SymbolId, Expr>>& result,
                   std::span<const std::uint8_t> wanted) {
  gradient_sweep(e, result, &wanted);
}

namespace {

void gradient_sweep(const Expr& e, std::vector<std::pair<SymbolId, Expr>>& result,
                    const std::span<const std::uint8_t>* wanted) {
  result.clear();
  detail::Scratch<Linearized> scratch;
  Linearized& dag = *scratch;
  linearize_into(std::span(&e, 1), dag);
  const std::vector<Expr>& order = dag.nodes;
  // With `wanted`: which nodes depend on a wanted symbol; adjoints flow into those only.
  detail::Scratch<std::vector<std::uint8_t>> active_scratch;
  std::vector<std::uint8_t>& active = *active_scratch;
  if (wanted) {
    active.assign(order.size(), 0);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Expr& n = order[k];
      if (n.is_symbol()) {
        active[k] = n.symbol_id() < wanted->size() && (*wanted)[n.symbol_id()];
        continue;
      }
      for (std::size_t j = 0; j < n.arity(); ++j) active[k] |= active[dag.arguments[k][j]];
    }
    if (!active[order.size() - 1]) return;
  }
  detail::Scratch<Contributions> contributions_scratch;
  Contributions& contributions = *contributions_scratch;
  contributions.reset(order.size());
  contributions.add(order.size() - 1, 1.0);
  detail::Scratch<std::vector<Expr>> terms_scratch, next_scratch;
  std::vector<Expr>& terms = *terms_scratch;
  std::vector<Expr>& next = *next_scratch;
  for (std::size_t k = order.size(); k-- > 0;) {
    const Expr& n = order[k];
    std::int32_t first = contributions.head[k];
    if (first < 0) continue;
    Expr adjoint;
    if (contributions.entries[first].next < 0) {
      adjoint = contributions.entries[first].value;
    } else {
      terms.clear();
      for (std::int32_t c = first; c >= 0; c = contributions.entries[c].next)
        terms.push_back(contributions.entries[c].value);
      // Sum the adjoint contributions pairwise to keep the sum shallow.
      while (terms.size() > 1) {
        next.clear();
        for (std::size_t j = 0; j + 1 < terms.size(); j += 2) next.push_back(terms[j] + terms[j + 1]);
        if (terms.size() % 2) next.push_back(terms.back());
        terms.swap(next);
      }
      adjoint = terms[0];
    }
    if (adjoint.is_constant(0.0)) continue;
    if (n.is_symbol()) {
      result.emplace_back(n.symbol_id(), adjoint);
      continue;
    }
    if (n.arity() == 0) continue;
    for (std::size_t j = 0; j < n.arity(); ++j) {
      if (wanted && !active[dag.arguments[k][j]]) continue;
      Expr partial = local_partial(n, j);
      if (partial.is_constant(0.0)) continue;
      contributions.add(dag.arguments[k][j], adjoint * partial);
    }
  }
  // First-occurrence order, as symbols_of gives.
  std::reverse(result.begin(), result.end());
}

}  // namespace

}  // namespace causeway::symbolic
