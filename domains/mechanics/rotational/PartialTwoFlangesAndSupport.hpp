#pragma once
// Mechanics.Rotational.Interfaces: bases of ideal transmissions (MSL 4.0), in
// their useSupport = false form (the housing is fixed; no support connectors).
//   PartialElementaryTwoFlangesAndSupport2        flange_a (Flange_a), flange_b (Flange_b)
//   PartialElementaryRotationalToTranslational    flangeR (rotational Flange_a),
//                                                 flangeT (translational Flange_b)
#include "core/model/component.hpp"
#include "domains/mechanics/rotational/Flange.hpp"
#include "domains/mechanics/translational/Flange.hpp"

namespace causeway::domains::rotational {

class PartialElementaryTwoFlangesAndSupport2 : public model::Component {
 public:
  PartialElementaryTwoFlangesAndSupport2()
      : flange_a(connector<Flange_a>("flange_a")), flange_b(connector<Flange_b>("flange_b")) {}

 protected:
  Flange_a& flange_a;
  Flange_b& flange_b;
};

class PartialElementaryRotationalToTranslational : public model::Component {
 public:
  PartialElementaryRotationalToTranslational()
      : flangeR(connector<Flange_a>("flangeR")),
        flangeT(connector<translational::Flange_b>("flangeT")) {}

 protected:
  Flange_a& flangeR;
  translational::Flange_b& flangeT;
};

}  // namespace causeway::domains::rotational
