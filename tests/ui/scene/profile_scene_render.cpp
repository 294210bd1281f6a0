// Render tests of the profile view's scene: the S1002 / 60E1 (1:40) wheelset in track position, centred
// (tread contact, both wheels) and shifted 7 mm to the left (flange contact of the left wheel), with the
// patches' pressure fields; compared with the baselines in tests/baselines/ (run under xvfb-run).
#include <gtest/gtest.h>

#include "core/contact/wheelset_contact.h"
#include "core/profile/standard_profiles.h"
#include "ui/image_compare.h"
#include "ui/scene/profile_scene.h"
#include "ui/scene/snapshot.h"

namespace railflex {
namespace {

constexpr double kRadius = 0.46, kLoad = 50e3;

contact::WheelsetContact standardPair() {
  contact::TrackSection track;
  track.rail_inclination = profile::inclinationAngle(profile::RailInclination::OneIn40);
  contact::WheelsetDimensions dims;
  dims.nominal_radius = kRadius;
  return contact::WheelsetContact(profile::s1002Wheel(kRadius), profile::rail60E1(), dims, track, {});
}

contact::WheelsetResult evaluateAt(const contact::WheelsetContact& pair, double y) {
  contact::ContactWorkspace ws(pair);
  contact::WheelsetMotion motion;
  motion.speed = 20;
  motion.omega = motion.speed / kRadius;
  contact::WheelsetResult r;
  pair.evaluateLoaded(pair.rigidPose(y, 0.0, ws), kLoad, motion, ws, r);
  return r;
}

TEST(ProfileSceneRender, CentredWheelsetTreadContactMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto pair = standardPair();
  const auto r = evaluateAt(pair, 0.0);
  ASSERT_GE(r.left.count, 1);
  ASSERT_EQ(r.left.count, r.right.count);  // symmetric
  scene::ProfileScene view;
  view.update(pair, kRadius, r);
  EXPECT_EQ(view.drawnPatchCount(), r.left.count + r.right.count);
  for (const auto& p : scene::scenePatches(r)) {
    EXPECT_LE(p.patch->normal.p_max, view.pressureRange());
    EXPECT_EQ(scene::patchLabel(p).find("flange"), std::string::npos);
  }
  auto image = view.renderImage(1000, 620);
  const std::string problem = test::checkAgainstBaseline(image, "profile_s1002_60e1_centred");
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(ProfileSceneRender, FlangeContactAtSevenMillimetresMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto pair = standardPair();
  const auto r = evaluateAt(pair, 0.007);
  scene::ProfileScene view;
  view.update(pair, kRadius, r);
  bool flange = false;
  for (const auto& p : scene::scenePatches(r)) flange |= scene::patchLabel(p) == "L1 flange";
  EXPECT_TRUE(flange) << "no flange contact on the left wheel at y = 7 mm";
  EXPECT_EQ(view.drawnPatchCount(), r.left.count + r.right.count);
  auto image = view.renderImage(1000, 620);
  const std::string problem = test::checkAgainstBaseline(image, "profile_s1002_60e1_flange");
  EXPECT_TRUE(problem.empty()) << problem;
}

}  // namespace
}  // namespace railflex
