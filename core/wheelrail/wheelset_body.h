#pragma once
// How the wheel-rail contact sees a wheelset body and where its loads go: the wheel frame a contact model
// evaluates (rigid: the wheelset frame; elastic: the frame carrying the wheel profile posed by the fit to the
// rim's elastic displacements at the contact, elastic_rim.h) and the return of the contact wrench (rigid:
// onto the body; elastic: the rigid part onto the frame, the rest onto the rim's modal coordinates).
// So an elastic rim is just another way to pose the wheel, and every contact model runs on it.
#include <memory>

#include "core/mbs/elastic_body.h"
#include "core/mbs/multibody_system.h"
#include "core/wheelrail/elastic_rim.h"
#include "core/wheelrail/rim_loads.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

class WheelsetBody {
 public:
  explicit WheelsetBody(int body) : body_(body) {}
  virtual ~WheelsetBody() = default;
  int body() const { return body_; }

  // Writes the frame that carries wheel `side` (`posed`) and, for an elastic wheel, its profile pose.
  virtual void poseWheel(Side side, const mbs::MultibodyWorkspace& ws, WheelPose& pose,
                         mbs::BodyKinematics& posed) const = 0;
  // The wrench a contact model adds its wrench to: the body's own (rigid), or `scratch` (elastic, handed on
  // by applyContact).
  virtual mbs::Wrench& contactWrench(mbs::MultibodyWorkspace& ws, mbs::Wrench& scratch) const = 0;
  // After the contact of wheel `side` (its wrench in `scratch` when contactWrench gave that).
  virtual void applyContact(Side side, const RailUnderWheel& rail, const WheelContactState& contact,
                            const mbs::Wrench& scratch, const mbs::BodyKinematics& posed, const WheelPose& pose,
                            mbs::MultibodyWorkspace& ws) const = 0;

 private:
  int body_;
};

class RigidWheelsetBody final : public WheelsetBody {
 public:
  using WheelsetBody::WheelsetBody;
  void poseWheel(Side side, const mbs::MultibodyWorkspace& ws, WheelPose& pose,
                 mbs::BodyKinematics& posed) const override;
  mbs::Wrench& contactWrench(mbs::MultibodyWorkspace& ws, mbs::Wrench& scratch) const override;
  void applyContact(Side, const RailUnderWheel&, const WheelContactState&, const mbs::Wrench&,
                    const mbs::BodyKinematics&, const WheelPose&, mbs::MultibodyWorkspace&) const override {}
};

// A floating-frame elastic wheelset. The mesh turns with the wheel during a step; with the Euler approach the
// system turns it back between steps (euler_remap.h), which this class does not need to know.
class ElasticWheelsetBody final : public WheelsetBody {
 public:
  // `elastic`: the body's index among the tree's elastic bodies, `model` its reduced body; `rule`: how the
  // contact forces reach the mesh (rim_loads.h).
  ElasticWheelsetBody(int body, int elastic, std::shared_ptr<const mbs::ElasticBodyModel> model,
                      std::shared_ptr<const ElasticWheelsetRims> rims, RimLoadRule rule);
  const ElasticWheelsetRims& rims() const { return *rims_; }
  RimLoadRule rimLoadRule() const { return rule_; }
  void poseWheel(Side side, const mbs::MultibodyWorkspace& ws, WheelPose& pose,
                 mbs::BodyKinematics& posed) const override;
  mbs::Wrench& contactWrench(mbs::MultibodyWorkspace& ws, mbs::Wrench& scratch) const override;
  void applyContact(Side side, const RailUnderWheel& rail, const WheelContactState& contact, const mbs::Wrench& scratch,
                    const mbs::BodyKinematics& posed, const WheelPose& pose,
                    mbs::MultibodyWorkspace& ws) const override;

 private:
  int elastic_, modes_;
  std::shared_ptr<const mbs::ElasticBodyModel> model_;
  std::shared_ptr<const ElasticWheelsetRims> rims_;
  RimLoadRule rule_;
};

}  // namespace railflex::wheelrail
