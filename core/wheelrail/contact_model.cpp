#include "core/wheelrail/contact_model.h"

#include "core/wheelrail/profile_contact.h"

namespace railflex::wheelrail {

namespace {
struct ProfileScratch final : ContactScratch {
  explicit ProfileScratch(const contact::WheelsetContact& c) : workspace(c) {}
  contact::ContactWorkspace workspace;
};
}  // namespace

WheelContactState ConicalContactModel::evaluate(Side side, const mbs::BodyKinematics& wheel, const RailUnderWheel& rail,
                                                ContactScratch*, mbs::Wrench& wrench) const {
  return evaluateConicalContact(geometry_, material_, side, wheel, rail, wrench);
}

std::unique_ptr<ContactScratch> ProfileContactModel::makeScratch() const {
  return std::make_unique<ProfileScratch>(*contact_);
}

WheelContactState ProfileContactModel::evaluate(Side side, const mbs::BodyKinematics& wheel, const RailUnderWheel& rail,
                                                ContactScratch* scratch, mbs::Wrench& wrench) const {
  return evaluateProfileContact(*contact_, material_, side, wheel, rail,
                                static_cast<ProfileScratch*>(scratch)->workspace, wrench);
}

}  // namespace railflex::wheelrail
