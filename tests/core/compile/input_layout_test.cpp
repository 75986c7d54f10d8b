// Tests of core/compile/input_layout.cpp: where y, y', parameters, time,
// initial() and cj live in tape memory.
#include "core/compile/input_layout.hpp"

#include <gtest/gtest.h>

namespace causeway::compile {
namespace {

analysis::DaeForm two_slots_one_state() {
  analysis::DaeForm form;
  analysis::Slot state;
  state.symbol = symbolic::new_symbol("x");
  state.differential = true;
  state.derivative = symbolic::new_symbol("der(x)");
  analysis::Slot algebraic;
  algebraic.symbol = symbolic::new_symbol("z");
  algebraic.derivative = symbolic::new_symbol("unused");
  form.slots = {state, algebraic};
  for (double value : {2.0, -3.5}) {
    flatten::FlatParameter p;
    p.symbol = symbolic::new_symbol("p");
    p.value = value;
    form.parameters.push_back(p);
  }
  return form;
}

TEST(InputLayout, MemoryOrderIsYThenDerivativesThenParametersThenTime) {
  analysis::DaeForm form = two_slots_one_state();
  InputLayout layout(form);
  EXPECT_EQ(layout.y(1), 1u);
  EXPECT_EQ(layout.yp(0), 2u);
  EXPECT_EQ(layout.parameter(1), 5u);
  EXPECT_EQ(layout.time(), 6u);
  EXPECT_EQ(layout.initial_flag(), 7u);
  EXPECT_EQ(layout.cj(), 8u);
  EXPECT_EQ(layout.count(), 9u);
  auto at = [&](symbolic::SymbolId s) {
    const std::uint32_t* k = layout.index.find(s);
    return k ? static_cast<long>(*k) : -1L;
  };
  EXPECT_EQ(at(form.slots[0].symbol), 0);
  EXPECT_EQ(at(form.slots[1].symbol), 1);
  EXPECT_EQ(at(form.slots[0].derivative), 2);
  EXPECT_EQ(at(form.slots[1].derivative), -1);  // algebraic: no y' input
  EXPECT_EQ(at(form.parameters[1].symbol), 5);
}

TEST(InputLayout, WritesParameterValues) {
  analysis::DaeForm form = two_slots_one_state();
  InputLayout layout(form);
  std::vector<double> memory(layout.count(), 0.0);
  layout.write_parameters(form, memory.data());
  EXPECT_EQ(memory[4], 2.0);
  EXPECT_EQ(memory[5], -3.5);
  EXPECT_EQ(memory[6], 0.0);
}

}  // namespace
}  // namespace causeway::compile
