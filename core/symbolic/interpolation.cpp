#include "core/symbolic/interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "core/common/error.hpp"

namespace causeway::symbolic {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double sign_of(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

// Hermite slopes at the points of one continuous piece (no repeated
// abscissa) by the rule of `smoothness`; m: the secant slopes (size n-1).
std::vector<double> hermite_slopes(const double* x, const double* y, std::size_t n, Smoothness smoothness) {
  std::vector<double> t(n, 0.0);
  if (n < 2) return t;
  std::vector<double> m(n - 1), h(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    m[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) return {m[0], m[0]};
  switch (smoothness) {
    case Smoothness::ContinuousDerivative:
    case Smoothness::ModifiedContinuousDerivative: {
      // Akima (1970): secants extended by two on each side, then weights from
      // the secants' differences; modified Akima (makima) adds |m1 + m2|/2.
      std::vector<double> e(n + 3);
      for (std::size_t k = 0; k + 1 < n; ++k) e[k + 2] = m[k];
      e[1] = 2 * e[2] - e[3];
      e[0] = 2 * e[1] - e[2];
      e[n + 1] = 2 * e[n] - e[n - 1];
      e[n + 2] = 2 * e[n + 1] - e[n];
      bool modified = smoothness == Smoothness::ModifiedContinuousDerivative;
      for (std::size_t k = 0; k < n; ++k) {
        double m0 = e[k], m1 = e[k + 1], m2 = e[k + 2], m3 = e[k + 3];
        double w1 = std::abs(m3 - m2) + (modified ? std::abs(m3 + m2) / 2 : 0.0);
        double w2 = std::abs(m1 - m0) + (modified ? std::abs(m1 + m0) / 2 : 0.0);
        t[k] = w1 + w2 == 0.0 ? (m1 + m2) / 2 : (w1 * m1 + w2 * m2) / (w1 + w2);
      }
      break;
    }
    case Smoothness::MonotoneContinuousDerivative1: {
      // Fritsch and Butland (1984): a weighted harmonic mean of the secants,
      // zero at a local extremum; one-sided three-point ends, limited.
      for (std::size_t k = 1; k + 1 < n; ++k) {
        double a = m[k - 1], b = m[k];
        if (a * b <= 0) continue;
        double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
        t[k] = (w1 + w2) / (w1 / a + w2 / b);
      }
      auto end = [&](double h0, double h1, double m0, double m1) {
        double d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
        if (sign_of(d) != sign_of(m0)) return 0.0;
        if (sign_of(m0) != sign_of(m1) && std::abs(d) > 3 * std::abs(m0)) return 3 * m0;
        return d;
      };
      t[0] = end(h[0], h[1], m[0], m[1]);
      t[n - 1] = end(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
      break;
    }
    case Smoothness::MonotoneContinuousDerivative2: {
      // Steffen (1990): the parabola through three points, limited so the
      // interpolant stays monotone.
      for (std::size_t k = 1; k + 1 < n; ++k) {
        double a = m[k - 1], b = m[k];
        double p = (a * h[k] + b * h[k - 1]) / (h[k - 1] + h[k]);
        t[k] = (sign_of(a) + sign_of(b)) * std::min({std::abs(a), std::abs(b), 0.5 * std::abs(p)});
      }
      auto end = [&](double h0, double h1, double m0, double m1) {
        double p = m0 * (1 + h0 / (h0 + h1)) - m1 * h0 / (h0 + h1);
        if (p * m0 <= 0) return 0.0;
        if (std::abs(p) > 2 * std::abs(m0)) return 2 * m0;
        return p;
      };
      t[0] = end(h[0], h[1], m[0], m[1]);
      t[n - 1] = end(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
      break;
    }
    default:
      break;  // linear and constant segments use no slopes
  }
  return t;
}

// Derivative `order` of the cubic Hermite polynomial on [x0, x0+h].
double hermite(double x0, double h, double y0, double y1, double m0, double m1, double u, int order) {
  double c0 = y0, c1 = h * m0, c2 = 3 * (y1 - y0) - 2 * h * m0 - h * m1,
         c3 = 2 * (y0 - y1) + h * m0 + h * m1;
  double t = (u - x0) / h;
  switch (order) {
    case 0: return c0 + t * (c1 + t * (c2 + t * c3));
    case 1: return (c1 + t * (2 * c2 + 3 * t * c3)) / h;
    case 2: return (2 * c2 + 6 * t * c3) / (h * h);
    case 3: return 6 * c3 / (h * h * h);
    default: return 0.0;
  }
}

bool is_smooth(Smoothness s) {
  return s != Smoothness::LinearSegments && s != Smoothness::ConstantSegments;
}

}  // namespace

Table1D::Table1D(std::vector<double> x, std::vector<double> y, Smoothness smoothness,
                 Extrapolation extrapolation, std::string name, TimeEvents time_events)
    : x_(std::move(x)), y_(std::move(y)), smoothness_(smoothness), extrapolation_(extrapolation),
      name_(std::move(name)), time_events_(time_events) {
  if (x_.empty()) throw ModelError("table '" + name_ + "' has no rows");
  if (x_.size() != y_.size()) internal_error("Table1D: abscissa and ordinate sizes differ");
  for (std::size_t k = 0; k < x_.size(); ++k) {
    if (!std::isfinite(x_[k]) || !std::isfinite(y_[k]))
      throw ModelError("table '" + name_ + "': row " + std::to_string(k + 1) + " is not a finite number");
    if (k == 0) continue;
    if (x_[k] < x_[k - 1])
      throw ModelError("table '" + name_ + "': the first column must be ascending, but row " +
                       std::to_string(k + 1) + " (" + std::to_string(x_[k]) + ") is below row " +
                       std::to_string(k) + " (" + std::to_string(x_[k - 1]) + ")");
    if (x_[k] == x_[k - 1] && k >= 2 && x_[k - 1] == x_[k - 2])
      throw ModelError("table '" + name_ + "': the abscissa " + std::to_string(x_[k]) +
                       " appears three times (twice is a jump)");
  }
  if (extrapolation_ == Extrapolation::Periodic && x_.size() > 1 && !(period() > 0))
    throw ModelError("table '" + name_ + "': periodic extrapolation needs at least two abscissas");
  slope_.assign(x_.size(), 0.0);
  if (!is_smooth(smoothness_)) return;
  // Each piece between jumps gets its own slopes.
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= x_.size(); ++k) {
    if (k < x_.size() && x_[k] != x_[k - 1]) continue;
    auto t = hermite_slopes(x_.data() + begin, y_.data() + begin, k - begin, smoothness_);
    std::copy(t.begin(), t.end(), slope_.begin() + static_cast<long>(begin));
    begin = k;
  }
}

double Table1D::segment(double u) const {
  const double n = static_cast<double>(x_.size());
  if (extrapolation_ == Extrapolation::Periodic && x_.size() > 1) {
    double p = std::floor((u - x_.front()) / period());
    double local = u - p * period();
    auto k = std::upper_bound(x_.begin(), x_.end(), local) - x_.begin() - 1;
    k = std::clamp<long>(k, 0, static_cast<long>(x_.size()) - 2);
    return static_cast<double>(k) + p * (n - 1);
  }
  auto k = std::upper_bound(x_.begin(), x_.end(), u) - x_.begin() - 1;
  return static_cast<double>(k);  // -1 left of the table, n-1 right of it
}

double Table1D::local_value(std::size_t k, double u, int order) const {
  double h = x_[k + 1] - x_[k];
  if (h == 0.0) return order == 0 ? y_[k + 1] : 0.0;  // the jump itself, held
  switch (smoothness_) {
    case Smoothness::ConstantSegments:
      return order == 0 ? y_[k] : 0.0;
    case Smoothness::LinearSegments: {
      double m = (y_[k + 1] - y_[k]) / h;
      if (order == 0) return y_[k] + m * (u - x_[k]);
      return order == 1 ? m : 0.0;
    }
    default:
      return hermite(x_[k], h, y_[k], y_[k + 1], slope_[k], slope_[k + 1], u, order);
  }
}

double Table1D::extrapolated(bool right, double u, int order) const {
  std::size_t end = right ? x_.size() - 1 : 0;
  switch (extrapolation_) {
    case Extrapolation::NoExtrapolation:  // the end point itself belongs to the table
      return u == x_[end] ? local_value(right ? end - 1 : 0, u, order) : kNaN;
    case Extrapolation::HoldLastPoint:
      return order == 0 ? y_[end] : 0.0;
    default: {  // LastTwoPoints: the line through the end with the end slope
      double m = 0.0;
      if (x_.size() > 1 && smoothness_ != Smoothness::ConstantSegments) {
        if (smoothness_ == Smoothness::LinearSegments) {
          std::size_t a = right ? end - 1 : 0;
          double h = x_[a + 1] - x_[a];
          m = h > 0 ? (y_[a + 1] - y_[a]) / h : 0.0;
        } else {
          m = slope_[end];
        }
      }
      if (order == 0) return y_[end] + m * (u - x_[end]);
      return order == 1 ? m : 0.0;
    }
  }
}

double Table1D::value(double u, double segment, int order) const {
  if (std::isnan(u)) return kNaN;
  if (x_.size() == 1) return order == 0 ? y_[0] : 0.0;
  if (segment == kSearch) segment = this->segment(u);
  const long last = static_cast<long>(x_.size()) - 1;
  if (extrapolation_ == Extrapolation::Periodic) {
    double p = std::floor(segment / static_cast<double>(last));
    long k = static_cast<long>(segment - p * static_cast<double>(last));
    return local_value(static_cast<std::size_t>(k), u - p * period(), order);
  }
  long k = static_cast<long>(segment);
  if (k < 0) return extrapolated(false, u, order);
  if (k >= last) return extrapolated(true, u, order);
  return local_value(static_cast<std::size_t>(k), u, order);
}

bool Table1D::is_discontinuity(std::size_t k) const {
  if (smoothness_ == Smoothness::ConstantSegments) return true;
  if (k > 0 && x_[k] == x_[k - 1]) return true;
  if (k + 1 < x_.size() && x_[k] == x_[k + 1]) return true;
  if (extrapolation_ == Extrapolation::Periodic && (k == 0 || k + 1 == x_.size()))
    return y_.front() != y_.back();
  return false;
}

double Table1D::next_breakpoint(double u, bool discontinuities_only) const {
  auto next_in = [&](double local) {
    for (auto it = std::upper_bound(x_.begin(), x_.end(), local); it != x_.end(); ++it) {
      std::size_t k = static_cast<std::size_t>(it - x_.begin());
      if (!discontinuities_only || is_discontinuity(k)) return *it;
    }
    return kInf;
  };
  if (extrapolation_ != Extrapolation::Periodic || x_.size() < 2) return next_in(u);
  double p = std::floor((u - x_.front()) / period());
  double local = next_in(u - p * period());
  if (std::isinf(local)) local = next_in(x_.front() - 1.0) + period();  // first point of the next period
  return std::isinf(local) ? kInf : local + p * period();
}

Table2D::Table2D(std::vector<double> u1, std::vector<double> u2, std::vector<double> values,
                 Smoothness smoothness, Extrapolation extrapolation, std::string name)
    : u1_(std::move(u1)), u2_(std::move(u2)), z_(std::move(values)), smoothness_(smoothness),
      extrapolation_(extrapolation), name_(std::move(name)) {
  if (u1_.empty() || u2_.empty()) throw ModelError("table '" + name_ + "' needs at least one row and one column of values");
  if (z_.size() != u1_.size() * u2_.size()) internal_error("Table2D: value count differs from the grid");
  if (smoothness_ != Smoothness::LinearSegments && smoothness_ != Smoothness::ConstantSegments)
    throw ModelError("table '" + name_ + "': two-dimensional tables offer LinearSegments and "
                     "ConstantSegments only");
  if (extrapolation_ == Extrapolation::Periodic)
    throw ModelError("table '" + name_ + "': two-dimensional tables offer HoldLastPoint, "
                     "LastTwoPoints and NoExtrapolation");
  auto ascending = [&](const std::vector<double>& v, const char* what) {
    for (std::size_t k = 1; k < v.size(); ++k)
      if (!(v[k] > v[k - 1]))
        throw ModelError("table '" + name_ + "': the " + what + " must be strictly ascending (entry " +
                         std::to_string(k + 1) + ")");
  };
  ascending(u1_, "first column (u1 grid)");
  ascending(u2_, "first row (u2 grid)");
}

double Table2D::value(double u1, double u2, int d1, int d2) const {
  if (std::isnan(u1) || std::isnan(u2)) return kNaN;
  if (d1 > 1 || d2 > 1) return 0.0;
  struct Axis {
    std::size_t cell = 0;  // left grid index of the cell
    double s = 0.0;        // position in the cell, 0..1 (beyond when extrapolating)
    double h = 1.0;        // cell width
    bool held = false;     // outside and held: no slope along this axis
  };
  bool outside = false;
  auto locate = [&](const std::vector<double>& g, double u) {
    Axis a;
    if (g.size() == 1) {
      a.held = true;
      return a;
    }
    long k = std::upper_bound(g.begin(), g.end(), u) - g.begin() - 1;
    bool beyond = u < g.front() || u > g.back();
    outside = outside || beyond;
    if (smoothness_ == Smoothness::ConstantSegments) {
      a.cell = static_cast<std::size_t>(std::clamp<long>(k, 0, static_cast<long>(g.size()) - 1));
      a.held = true;
      return a;
    }
    a.cell = static_cast<std::size_t>(std::clamp<long>(k, 0, static_cast<long>(g.size()) - 2));
    a.h = g[a.cell + 1] - g[a.cell];
    double clamped = u;
    if (beyond && extrapolation_ == Extrapolation::HoldLastPoint) {
      clamped = std::clamp(u, g.front(), g.back());
      a.held = true;
    }
    a.s = (clamped - g[a.cell]) / a.h;
    return a;
  };
  Axis a = locate(u1_, u1), b = locate(u2_, u2);
  if (outside && extrapolation_ == Extrapolation::NoExtrapolation) return kNaN;
  const std::size_t n2 = u2_.size();
  auto z = [&](std::size_t i, std::size_t j) { return z_[i * n2 + j]; };
  if (smoothness_ == Smoothness::ConstantSegments) return d1 || d2 ? 0.0 : z(a.cell, b.cell);
  if ((d1 && a.held) || (d2 && b.held)) return 0.0;
  std::size_t i1 = u1_.size() == 1 ? a.cell : a.cell + 1, j1 = n2 == 1 ? b.cell : b.cell + 1;
  double z00 = z(a.cell, b.cell), z10 = z(i1, b.cell), z01 = z(a.cell, j1), z11 = z(i1, j1);
  // z = z00 + (z10-z00) s + (z01-z00) r + (z00-z10-z01+z11) s r
  double cs = z10 - z00, cr = z01 - z00, csr = z00 - z10 - z01 + z11;
  double s = a.s, r = b.s;
  if (!d1 && !d2) return z00 + cs * s + cr * r + csr * s * r;
  if (d1 && !d2) return (cs + csr * r) / a.h;
  if (!d1 && d2) return (cr + csr * s) / b.h;
  return csr / (a.h * b.h);
}

namespace {
std::deque<Table1D>& tables_1d() {
  static auto* tables = new std::deque<Table1D>;
  return *tables;
}
std::deque<Table2D>& tables_2d() {
  static auto* tables = new std::deque<Table2D>;
  return *tables;
}
}  // namespace

int register_table(Table1D table) {
  tables_1d().push_back(std::move(table));
  return static_cast<int>(tables_1d().size() - 1);
}
int register_table(Table2D table) {
  tables_2d().push_back(std::move(table));
  return static_cast<int>(tables_2d().size() - 1);
}
const Table1D& table_1d(int id) { return tables_1d().at(static_cast<std::size_t>(id)); }
const Table2D& table_2d(int id) { return tables_2d().at(static_cast<std::size_t>(id)); }

double table_node_value(Op op, SymbolId table, double data, double a, double b) {
  if (op == Op::Table1D) return table_1d(static_cast<int>(table)).value(a, b, table_order(data));
  return table_2d(static_cast<int>(table)).value(a, b, table_order_1(data), table_order_2(data));
}

Expr table_lookup(int table, const Expr& u, const Expr& segment, int order) {
  if (u.is_constant() && segment.is_constant())
    return Expr(table_1d(table).value(u.value(), segment.value(), order));
  if (order > 3 && is_smooth(table_1d(table).smoothness())) return Expr(0.0);
  if (order > 1 && !is_smooth(table_1d(table).smoothness())) return Expr(0.0);
  Expr args[2] = {u, segment};
  return Node::intern(Op::Table1D, order, static_cast<SymbolId>(table), args);
}

Expr table_lookup_2d(int table, const Expr& u1, const Expr& u2, int d1, int d2) {
  if (d1 > 1 || d2 > 1) return Expr(0.0);
  if (u1.is_constant() && u2.is_constant()) return Expr(table_2d(table).value(u1.value(), u2.value(), d1, d2));
  Expr args[2] = {u1, u2};
  return Node::intern(Op::Table2D, d1 + 4 * d2, static_cast<SymbolId>(table), args);
}

}  // namespace causeway::symbolic
