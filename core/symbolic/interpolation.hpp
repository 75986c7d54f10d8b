#pragma once
// Interpolation tables as operations of the symbolic kernel: a table lookup
// is one expression node (Op::Table1D, Op::Table2D) that names its table by
// id, so it is differentiated, compiled into tapes and folded like sin().
// The tables themselves are data fixed when the model is built (MSL's
// Blocks.Tables and Blocks.Sources.CombiTimeTable read them at translation
// too); they live for the process, like expression nodes.
//
//   int id = register_table(Table1D(x, y, Smoothness::LinearSegments,
//                                   Extrapolation::HoldLastPoint, "tab.table[:,2]"));
//   Expr y = table_lookup(id, u);          // y(u); d/du is table_lookup(id, u, seg, 1)
//
// Smoothness and extrapolation follow Modelica.Blocks.Types, numbered as there.
#include <string>
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::symbolic {

enum class Smoothness {
  LinearSegments = 1,
  ContinuousDerivative = 2,          // Akima
  ConstantSegments = 3,
  MonotoneContinuousDerivative1 = 4,  // Fritsch-Butland
  MonotoneContinuousDerivative2 = 5,  // Steffen
  ModifiedContinuousDerivative = 6,   // modified Akima
};
enum class Extrapolation { HoldLastPoint = 1, LastTwoPoints = 2, Periodic = 3, NoExtrapolation = 4 };
// For tables over time: which breakpoints are time events (the segment is
// then held between events, events/partition.cpp).
enum class TimeEvents { Always = 1, AtDiscontinuities = 2, NoTimeEvents = 3 };

// y(u) through the points (x[k], y[k]); x ascending, a repeated abscissa is a
// jump (the later row holds from that abscissa on).
class Table1D {
 public:
  Table1D(std::vector<double> x, std::vector<double> y, Smoothness smoothness,
          Extrapolation extrapolation, std::string name,
          TimeEvents time_events = TimeEvents::NoTimeEvents);

  // Segment k covers [x[k], x[k+1]); -1 lies left of x[0] and size()-1 right
  // of the last point. With Periodic extrapolation the segment also counts
  // periods: k + p*(size()-1) for the p-th repetition.
  double segment(double u) const;
  // The derivative of order `order` (0: the value) of y at u, on `segment`:
  // a held segment extrapolates its own polynomial beyond its ends, as a
  // relation keeps its value between events; kSearch looks u's segment up.
  // NaN outside the table with NoExtrapolation.
  double value(double u, double segment, int order) const;
  // The smallest abscissa (with periods) greater than u, +inf when none;
  // `discontinuities_only` skips points where y and y' are continuous.
  double next_breakpoint(double u, bool discontinuities_only) const;

  std::size_t size() const { return x_.size(); }
  const std::string& name() const { return name_; }
  void rename(std::string name) { name_ = std::move(name); }
  Smoothness smoothness() const { return smoothness_; }
  Extrapolation extrapolation() const { return extrapolation_; }
  TimeEvents time_events() const { return time_events_; }

  // The segment argument meaning "search for u's segment".
  static constexpr double kSearch = -2.0;

 private:
  double period() const { return x_.back() - x_.front(); }
  double local_value(std::size_t k, double u, int order) const;  // on segment k (0..n-2)
  double extrapolated(bool right, double u, int order) const;
  bool is_discontinuity(std::size_t k) const;

  std::vector<double> x_, y_, slope_;  // slope_: Hermite slopes at the points
  Smoothness smoothness_;
  Extrapolation extrapolation_;
  std::string name_;
  TimeEvents time_events_;
};

// z(u1, u2) on a grid: u1 along rows, u2 along columns (MSL CombiTable2Ds).
class Table2D {
 public:
  Table2D(std::vector<double> u1, std::vector<double> u2, std::vector<double> values_row_major,
          Smoothness smoothness, Extrapolation extrapolation, std::string name);
  // Derivative orders d1, d2 (0 or 1 each; higher orders are zero).
  double value(double u1, double u2, int d1, int d2) const;
  const std::string& name() const { return name_; }
  void rename(std::string name) { name_ = std::move(name); }

 private:
  std::vector<double> u1_, u2_, z_;
  Smoothness smoothness_;
  Extrapolation extrapolation_;
  std::string name_;
};

// The process-wide registry: ids are dense from 0.
int register_table(Table1D table);
int register_table(Table2D table);
const Table1D& table_1d(int id);
const Table2D& table_2d(int id);

// Lookup nodes. `segment` is kSearch or a symbol holding a segment
// (events/partition.cpp holds the segment of tables over time between events).
Expr table_lookup(int table, const Expr& u, const Expr& segment = Expr(Table1D::kSearch), int order = 0);
Expr table_lookup_2d(int table, const Expr& u1, const Expr& u2, int d1 = 0, int d2 = 0);

// The value of a table node on already-evaluated arguments (a, b: the
// node's two arguments), for folding, the evaluator and tapes alike.
double table_node_value(Op op, SymbolId table, double data, double a, double b);
// The derivative order(s) a node carries in its value field.
inline int table_order(double data) { return static_cast<int>(data); }
inline int table_order_1(double data) { return static_cast<int>(data) % 4; }
inline int table_order_2(double data) { return static_cast<int>(data) / 4; }

}  // namespace causeway::symbolic
