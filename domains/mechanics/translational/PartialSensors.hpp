#pragma once
// Mechanics.Translational.Interfaces: bases of the ideal sensors (MSL 4.0).
//   PartialAbsoluteSensor   flange (Flange_a);  0 = flange.f
//   PartialRelativeSensor   flange_a (Flange_a), flange_b (Flange_b);
//                           0 = flange_a.f + flange_b.f
#include "core/model/component.hpp"
#include "domains/mechanics/translational/Flange.hpp"

namespace causeway::domains::translational {

class PartialAbsoluteSensor : public model::Component {
 public:
  PartialAbsoluteSensor() : flange(connector<Flange_a>("flange")) {}
  void equations(model::Equations& eq) const override { eq.add(0.0 == flange.f); }

 protected:
  Flange_a& flange;
};

class PartialRelativeSensor : public model::Component {
 public:
  PartialRelativeSensor()
      : flange_a(connector<Flange_a>("flange_a")), flange_b(connector<Flange_b>("flange_b")) {}
  void equations(model::Equations& eq) const override { eq.add(0.0 == flange_a.f + flange_b.f); }

 protected:
  Flange_a& flange_a;
  Flange_b& flange_b;
};

}  // namespace causeway::domains::translational
