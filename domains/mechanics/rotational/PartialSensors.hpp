#pragma once
// Mechanics.Rotational.Interfaces: bases of the ideal sensors (MSL 4.0).
//   PartialAbsoluteSensor   flange (Flange_a);  0 = flange.tau
//   PartialRelativeSensor   flange_a (Flange_a), flange_b (Flange_b);
//                           0 = flange_a.tau + flange_b.tau
#include "core/model/component.hpp"
#include "domains/mechanics/rotational/Flange.hpp"

namespace causeway::domains::rotational {

class PartialAbsoluteSensor : public model::Component {
 public:
  PartialAbsoluteSensor() : flange(connector<Flange_a>("flange")) {}
  void equations(model::Equations& eq) const override { eq.add(0.0 == flange.tau); }

 protected:
  Flange_a& flange;
};

class PartialRelativeSensor : public model::Component {
 public:
  PartialRelativeSensor()
      : flange_a(connector<Flange_a>("flange_a")), flange_b(connector<Flange_b>("flange_b")) {}
  void equations(model::Equations& eq) const override {
    eq.add(0.0 == flange_a.tau + flange_b.tau);
  }

 protected:
  Flange_a& flange_a;
  Flange_b& flange_b;
};

}  // namespace causeway::domains::rotational
