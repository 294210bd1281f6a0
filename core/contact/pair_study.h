#pragma once
// One wheel / rail profile pair studied the way the profile window shows it, without any GUI (so it is
// tested and reused headless): the pair set up from the two profiles and the track section, the wheelset
// at a lateral shift and yaw with each wheel pressed by a load, the contact-geometry functions over the
// shift range and the equivalent conicity from them (EN 15302).
#include <memory>

#include "core/contact/conicity.h"
#include "core/contact/wheelset_contact.h"
#include "core/profile/profile.h"

namespace railflex::contact {

struct PairSetup {
  double nominal_radius = 0.46;  // [m]
  double gauge = 1.435;          // [m]
  double gauge_height = 0.014;   // below the top of rail [m]
  double rail_inclination = 0;   // [rad]
  double flange_back = 1.360;    // [m]
};

class PairStudy {
 public:
  // The shift range and step of the contact-geometry functions [m].
  static constexpr double kFunctionRange = 0.010;
  static constexpr double kFunctionStep = 1e-4;
  static constexpr double kRollingSpeed = 20.0;  // of the creepages shown [m/s]

  // A new pair; throws std::invalid_argument (what is wrong) when the profiles do not make one. The
  // functions of the previous pair are dropped.
  void setUp(const profile::Profile& wheel, const profile::Profile& rail, const PairSetup& setup);
  void clear();
  bool ready() const { return static_cast<bool>(pair_); }
  // Shared and immutable: a worker may compute the functions from it (functionsOf) while the study goes on.
  const std::shared_ptr<const WheelsetContact>& pair() const { return pair_; }
  const PairSetup& setup() const { return setup_; }

  // The wheelset at lateral shift y [m] and yaw [rad], each wheel pressed with `load` [N], rolling at
  // kRollingSpeed. Throws std::exception when there is no contact solution there (the result is then empty).
  const WheelsetResult& evaluate(double y, double yaw, double load);
  const WheelsetResult& result() const { return result_; }

  static ContactGeometryFunctions functionsOf(const WheelsetContact& pair);
  void setFunctions(ContactGeometryFunctions functions) { functions_ = std::move(functions); }
  const ContactGeometryFunctions& functions() const { return functions_; }
  // At the amplitude [m] from the functions; NaN when it cannot be found, 0 without functions.
  double equivalentConicity(double amplitude) const;

 private:
  PairSetup setup_;
  std::shared_ptr<const WheelsetContact> pair_;
  std::unique_ptr<ContactWorkspace> workspace_;
  WheelsetResult result_;
  ContactGeometryFunctions functions_;
};

}  // namespace railflex::contact
