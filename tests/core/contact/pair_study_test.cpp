// The profile window's logic without a GUI (core/contact/pair_study.h): a pair set up from two profiles,
// the wheelset pressed by its wheel loads at a shift, the contact-geometry functions and the conicity.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/contact/pair_study.h"
#include "core/profile/standard_profiles.h"

namespace railflex::contact {
namespace {

PairSetup setupOneIn40() {
  PairSetup s;
  s.rail_inclination = profile::inclinationAngle(profile::RailInclination::OneIn40);
  return s;
}

TEST(PairStudy, PressesEachWheelWithItsLoad) {
  PairStudy study;
  EXPECT_FALSE(study.ready());
  EXPECT_THROW(study.evaluate(0, 0, 5e4), std::logic_error);
  study.setUp(profile::s1002Wheel(), profile::rail60E1(), setupOneIn40());
  ASSERT_TRUE(study.ready());
  const auto& r = study.evaluate(0.002, 0.0, 5e4);
  ASSERT_GE(r.left.count, 1);
  ASSERT_GE(r.right.count, 1);
  // evaluateLoaded solves each wheel's approach for its vertical force.
  EXPECT_NEAR(r.left.force_track.z(), 5e4, 50.0);
  EXPECT_NEAR(r.right.force_track.z(), 5e4, 50.0);
}

TEST(PairStudy, ConicityIsTheOneOfItsFunctions) {
  PairStudy study;
  study.setUp(profile::s1002Wheel(), profile::rail60E1(), setupOneIn40());
  EXPECT_EQ(study.equivalentConicity(0.003), 0.0);  // no functions yet
  study.setFunctions(PairStudy::functionsOf(*study.pair()));
  EXPECT_EQ(study.functions().points.size(), 201u);  // +-10 mm every 0.1 mm
  const double direct = equivalentConicity(contactGeometryFunctions(*study.pair(), 0.010, 1e-4), 0.003);
  EXPECT_EQ(study.equivalentConicity(0.003), direct);
  EXPECT_GT(direct, 0.1);
  EXPECT_TRUE(std::isnan(study.equivalentConicity(0.05)));  // beyond the functions' range
}

TEST(PairStudy, AMirroredWheelIsRefusedAndLeavesNoPair) {
  PairStudy study;
  study.setUp(profile::s1002Wheel(), profile::rail60E1(), setupOneIn40());
  auto wheel = profile::s1002Wheel();
  wheel.back_face_y = 0.2;  // far from the profile's inner end, as for a mirrored profile
  EXPECT_THROW(study.setUp(wheel, profile::rail60E1(), setupOneIn40()), std::invalid_argument);
  EXPECT_FALSE(study.ready());
  EXPECT_TRUE(study.functions().points.empty());
}

}  // namespace
}  // namespace railflex::contact
