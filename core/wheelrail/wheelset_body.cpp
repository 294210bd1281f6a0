#include "core/wheelrail/wheelset_body.h"

namespace railflex::wheelrail {

void RigidWheelsetBody::poseWheel(Side, const mbs::MultibodyWorkspace& ws, WheelPose&,
                                  mbs::BodyKinematics& posed) const {
  posed = ws.tree.bodies[body()];
}

mbs::Wrench& RigidWheelsetBody::contactWrench(mbs::MultibodyWorkspace& ws, mbs::Wrench&) const {
  return ws.wrenches[body()];
}

ElasticWheelsetBody::ElasticWheelsetBody(int body, int elastic, std::shared_ptr<const mbs::ElasticBodyModel> model,
                                         std::shared_ptr<const ElasticWheelsetRims> rims, RimLoadRule rule)
    : WheelsetBody(body),
      elastic_(elastic),
      modes_(model->modes()),
      model_(std::move(model)),
      rims_(std::move(rims)),
      rule_(rule) {}

void ElasticWheelsetBody::poseWheel(Side side, const mbs::MultibodyWorkspace& ws, WheelPose& pose,
                                    mbs::BodyKinematics& posed) const {
  const auto& ew = ws.tree.elastic[static_cast<size_t>(elastic_)];
  pose = wheelPose(*rims_, side, ew.q[5], ew.q.tail(modes_), ew.qdot.tail(modes_));
  posed = posedWheelKinematics(ws.tree.bodies[body()], rims_->wheel(side), pose);
}

mbs::Wrench& ElasticWheelsetBody::contactWrench(mbs::MultibodyWorkspace&, mbs::Wrench& scratch) const {
  scratch = mbs::Wrench{};
  return scratch;
}

void ElasticWheelsetBody::applyContact(Side side, const RailUnderWheel& rail, const WheelContactState& contact,
                                       const mbs::Wrench& on_posed, const mbs::BodyKinematics& posed,
                                       const WheelPose& pose, mbs::MultibodyWorkspace& ws) const {
  auto& ew = ws.tree.elastic[static_cast<size_t>(elastic_)];
  const auto& k = ws.tree.bodies[body()];
  // Rigid part: the wrench about the posed frame's origin, moved to the body frame origin.
  ws.wrenches[body()].force += on_posed.force;
  ws.wrenches[body()].moment += on_posed.moment + (posed.r_track - k.r_track).cross(on_posed.force);
  addRimContactLoads(rule_, *rims_, model_->data().H, side, pose, contact, rail, k, ew.Q_applied.tail(modes_));
}

}  // namespace railflex::wheelrail
