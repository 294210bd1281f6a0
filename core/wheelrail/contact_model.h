#pragma once
// A wheel-rail contact model: how one wheel of a wheelset touches its rail. The model sees the wheel as a
// posed frame (the wheelset frame of a rigid wheelset, or the frame carrying an elastic wheel's profile at
// the contact, wheelset_body.h) and the rail under it (track_under_wheels.h), so every contact model
// composes with every wheelset model and every track model. Immutable; per-run scratch comes from
// makeScratch() and holds only what can be recomputed.
#include <memory>

#include "core/contact/wheelset_contact.h"
#include "core/mbs/rigid_body.h"
#include "core/wheelrail/conical_contact.h"
#include "core/wheelrail/wheel_rail.h"

namespace railflex::wheelrail {

// Scratch of one wheelset's contact evaluations (recomputed every evaluation; nothing carries over).
class ContactScratch {
 public:
  virtual ~ContactScratch() = default;
};

class WheelRailContactModel {
 public:
  virtual ~WheelRailContactModel() = default;
  virtual std::unique_ptr<ContactScratch> makeScratch() const { return nullptr; }
  // The contact of wheel `side` of the wheelset frame moving as `wheel` (inertial) on `rail`; adds its
  // wrench (inertial axes, about wheel's origin) to `wrench`.
  virtual WheelContactState evaluate(Side side, const mbs::BodyKinematics& wheel, const RailUnderWheel& rail,
                                     ContactScratch* scratch, mbs::Wrench& wrench) const = 0;
};

// Conical treads on knife-edge rails (conical_contact.h).
class ConicalContactModel final : public WheelRailContactModel {
 public:
  ConicalContactModel(const ConicalWheelsetGeometry& geometry, const WheelRailMaterial& material)
      : geometry_(geometry), material_(material) {}
  const ConicalWheelsetGeometry& geometry() const { return geometry_; }
  const WheelRailMaterial& material() const { return material_; }
  WheelContactState evaluate(Side side, const mbs::BodyKinematics& wheel, const RailUnderWheel& rail,
                             ContactScratch* scratch, mbs::Wrench& wrench) const override;

 private:
  ConicalWheelsetGeometry geometry_;
  WheelRailMaterial material_;
};

// Real wheel and rail profiles, multipoint contact (profile_contact.h).
class ProfileContactModel final : public WheelRailContactModel {
 public:
  ProfileContactModel(std::shared_ptr<const contact::WheelsetContact> contact, const WheelRailMaterial& material)
      : contact_(std::move(contact)), material_(material) {}
  const contact::WheelsetContact& contact() const { return *contact_; }
  std::unique_ptr<ContactScratch> makeScratch() const override;
  WheelContactState evaluate(Side side, const mbs::BodyKinematics& wheel, const RailUnderWheel& rail,
                             ContactScratch* scratch, mbs::Wrench& wrench) const override;

 private:
  std::shared_ptr<const contact::WheelsetContact> contact_;
  WheelRailMaterial material_;
};

}  // namespace railflex::wheelrail
