#pragma once
// Small components for the flatten tests, built on the domain interfaces
// (Pin, OnePort, RealInput/RealOutput) without the component library.
#include <memory>
#include <string>

#include "core/model/component.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"
#include "domains/electrical/OnePort.hpp"

namespace causeway::flatten::testing {

using domains::electrical::OnePort;
using domains::electrical::Pin;
using model::Component;
using model::Expr;

// v = R*i
class TestResistor : public OnePort {
 public:
  TestResistor() { R = parameter("R", "Ohm", 1.0, "Resistance"); }
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(v == R * i);
  }
  Expr R;
};

// v = V
class TestSource : public OnePort {
 public:
  TestSource() { V = parameter("V", "V", 10.0, "Voltage"); }
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(v == V);
  }
  Expr V;
};

class TestGround : public Component {
 public:
  TestGround() : p(connector<Pin>("p")) {}
  void equations(model::Equations& eq) const override { eq.add(p.v == 0.0); }
  Pin& p;
};

// y = k*u
class TestGain : public Component {
 public:
  TestGain()
      : u(connector<domains::blocks::RealInput>("u").value),
        y(connector<domains::blocks::RealOutput>("y").value) {
    k = parameter("k", "", 2.0, "Gain");
  }
  void equations(model::Equations& eq) const override { eq.add(y == k * u); }
  Expr u, y, k;
};

class TestSignalSource : public Component {
 public:
  TestSignalSource() : y(connector<domains::blocks::RealOutput>("y").value) {}
  void equations(model::Equations& eq) const override { eq.add(y == 1.0); }
  Expr y;
};

template <class C>
C& add(Component& parent, const std::string& name) {
  return static_cast<C&>(parent.add_child(name, std::make_unique<C>()));
}

inline Component& child(Component& parent, const std::string& path) {
  Component* c = &parent;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    std::size_t end = path.find('.', begin);
    if (end == std::string::npos) end = path.size();
    c = c->find_child(path.substr(begin, end - begin));
    if (!c) throw std::logic_error("no component " + path);
    begin = end + 1;
  }
  return *c;
}

inline void connect(Component& scope, std::initializer_list<const char*> paths) {
  model::Connection connection;
  for (const char* p : paths) connection.connectors.push_back(&child(scope, p));
  scope.add_connection(std::move(connection));
}

}  // namespace causeway::flatten::testing
