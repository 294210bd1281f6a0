#include "core/contact/pair_study.h"

#include <cmath>
#include <stdexcept>

namespace railflex::contact {

void PairStudy::setUp(const profile::Profile& wheel, const profile::Profile& rail, const PairSetup& setup) {
  clear();
  TrackSection track;
  track.gauge = setup.gauge;
  track.gauge_height = setup.gauge_height;
  track.rail_inclination = setup.rail_inclination;
  WheelsetDimensions dims;
  dims.flange_back = setup.flange_back;
  dims.nominal_radius = setup.nominal_radius;
  dims.back_face_y = wheel.back_face_y ? *wheel.back_face_y : -0.070;
  if (dims.back_face_y > wheel.yMin() + 0.030 || dims.back_face_y < wheel.yMin() - 0.030)
    throw std::invalid_argument(
        "the wheel's back face (70 mm from the taping line toward the flange) is far "
        "from the profile's inner end: is the wheel profile mirrored?");
  pair_ = std::make_shared<const WheelsetContact>(wheel, rail, dims, track, ContactSettings{});
  workspace_ = std::make_unique<ContactWorkspace>(*pair_);
  setup_ = setup;
}

void PairStudy::clear() {
  pair_.reset();
  workspace_.reset();
  result_ = {};
  functions_ = {};
}

const WheelsetResult& PairStudy::evaluate(double y, double yaw, double load) {
  if (!pair_) throw std::logic_error("no wheel / rail pair set up");
  WheelsetMotion motion;
  motion.speed = kRollingSpeed;
  motion.omega = motion.speed / setup_.nominal_radius;
  try {
    const WheelsetPose pose = pair_->rigidPose(y, yaw, *workspace_);
    pair_->evaluateLoaded(pose, load, motion, *workspace_, result_);
  } catch (...) {
    result_ = {};
    throw;
  }
  return result_;
}

ContactGeometryFunctions PairStudy::functionsOf(const WheelsetContact& pair) {
  return contactGeometryFunctions(pair, kFunctionRange, kFunctionStep);
}

double PairStudy::equivalentConicity(double amplitude) const {
  if (functions_.points.empty()) return 0.0;
  try {
    return contact::equivalentConicity(functions_, amplitude);
  } catch (const std::exception&) {
    return std::nan("");
  }
}

}  // namespace railflex::contact
