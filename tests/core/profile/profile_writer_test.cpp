// Profile writers: every supported format reads back to the same points and the same file coordinate
// (file_map), for the shared benchmark files and the generators; edits keep the metadata consistent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/error.h"
#include "core/profile/profile_edit.h"
#include "core/profile/profile_io.h"
#include "core/profile/standard_profiles.h"
#include "profile_test_support.h"

namespace railflex::profile {
namespace {

using testing::sharedProfile;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("railflex_writer_" + name)).string();
}

// Same points (1e-9 m: the writers print 12 significant digits in mm) and the same file coordinate.
void expectSameProfile(const Profile& a, const Profile& b) {
  ASSERT_EQ(a.points().size(), b.points().size());
  EXPECT_EQ(a.side(), b.side());
  double worst = 0;
  for (size_t i = 0; i < a.points().size(); ++i) {
    worst = std::max(worst, std::abs(a.points()[i].y - b.points()[i].y));
    worst = std::max(worst, std::abs(a.points()[i].z - b.points()[i].z));
    EXPECT_NEAR(a.file_map.toFile(a.points()[i].y), b.file_map.toFile(b.points()[i].y), 1e-9) << "point " << i;
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(ProfileWriter, SimpackWheelFileRoundTrip) {
  const Profile original = readSimpackProfile(sharedProfile("MBench_S1002_v3.prw"));
  ASSERT_LT(original.file_map.sign, 0);  // the benchmark file is mirrored: a real test of the map
  const std::string path = tempPath("s1002.prw");
  writeSimpackProfile(original, path);
  const Profile back = readSimpackProfile(path);
  EXPECT_TRUE(back.warnings.empty());
  expectSameProfile(original, back);
}

TEST(ProfileWriter, SimpackRailRoundTripKeepsShiftInFileCoordinate) {
  const Profile moved = shifted(readSimpackProfile(sharedProfile("MBench_UIC60_v3.prr")), 0.002, -0.001);
  const std::string path = tempPath("uic60.prr");
  writeProfileFile(moved, path);
  const Profile back = readProfileFile(path, ProfileSide::Wheel);  // the header's type wins: rail
  expectSameProfile(moved, back);
}

TEST(ProfileWriter, MiniProfRoundTrip) {
  const Profile original = readMiniProfProfile(sharedProfile("MBench_UIC60_v3.ban"));
  const std::string path = tempPath("uic60.ban");
  writeMiniProfProfile(shifted(original, -0.0015, 0.0), path);
  const Profile back = readMiniProfProfile(path);
  EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();  // XYPoints agrees
  expectSameProfile(shifted(original, -0.0015, 0.0), back);
}

TEST(ProfileWriter, TableRoundTripInMillimetresAndMetres) {
  const Profile original = s1002Wheel(0.46);
  const std::string mm = tempPath("s1002_mm.csv"), m = tempPath("s1002_m.txt");
  writeProfileFile(original, mm);
  writeProfileFile(original, m, 1.0);
  expectSameProfile(original, readTableProfile(mm, ProfileSide::Wheel));
  TableOptions metres;
  metres.units_per_metre = 1.0;
  expectSameProfile(original, readTableProfile(m, ProfileSide::Wheel, metres));
  // Read in the wrong units (metres as mm), the width check refuses it with a units hint.
  try {
    readTableProfile(m, ProfileSide::Wheel);
    FAIL() << "metres read as mm were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("units"), std::string::npos) << e.what();
  }
}

TEST(ProfileWriter, MirroredRailWrittenAsMiniProfKeepsItsPoints) {
  // A mirrored profile has file_map.sign = +1 for a MiniProf source: not MiniProf-oriented, XOffset = 0.
  const Profile m = mirrored(mirrored(rail60E1(RailInclination::OneIn40)));
  const std::string path = tempPath("mirror.ban");
  writeMiniProfProfile(m, path);
  const Profile back = readMiniProfProfile(path);
  ASSERT_EQ(back.points().size(), m.points().size());
  for (size_t i = 0; i < m.points().size(); i += 37) {
    EXPECT_NEAR(back.points()[i].y, m.points()[i].y, 1e-9);
    EXPECT_NEAR(back.points()[i].z, m.points()[i].z, 1e-9);
  }
}

TEST(ProfileWriter, UnwritableFolderIsASystemError) {
  EXPECT_THROW(writeProfileFile(s1002Wheel(), "/nonexistent-folder/x.prw"), SystemError);
  EXPECT_THROW(writeProfileFile(s1002Wheel(), "/nonexistent-folder/x.ban"), SystemError);
  EXPECT_THROW(writeProfileFile(s1002Wheel(), "/nonexistent-folder/x.txt"), SystemError);
}

TEST(ProfileEdit, ShiftMovesPointsAndKeepsFileCoordinates) {
  const Profile s = s1002Wheel(0.46);
  const Profile m = shifted(s, 0.003, -0.0005);
  ASSERT_EQ(m.points().size(), s.points().size());
  EXPECT_NEAR(m.height(0.003), s.height(0.0) - 0.0005, 1e-12);
  ASSERT_TRUE(m.back_face_y.has_value());
  EXPECT_NEAR(*m.back_face_y, *s.back_face_y + 0.003, 1e-15);
  EXPECT_NEAR(m.file_map.toFile(m.points()[10].y), s.file_map.toFile(s.points()[10].y), 1e-15);
  EXPECT_EQ(m.nominal_radius, s.nominal_radius);
}

TEST(ProfileEdit, ScaleFixesWrongUnits) {
  const Profile s = s1002Wheel(0.46);
  const Profile big = scaled(s, 10.0);  // (x1000 works the same, but its lookup table is 1000 times longer)
  const Profile fixed = scaled(big, 0.1);
  EXPECT_LT(largestPointMove(s, fixed), 1e-15);
  EXPECT_NEAR(big.height(0.3), 10.0 * s.height(0.03), 1e-9);
  EXPECT_THROW(scaled(s, 0.0), std::invalid_argument);
}

TEST(ProfileEdit, SmoothingRemovesNoiseAndKeepsEnds) {
  const Profile s = s1002Wheel(0.46, 5e-4);
  std::vector<ProfilePoint> noisy = s.points();
  for (size_t i = 1; i + 1 < noisy.size(); ++i) noisy[i].z += (i % 2 ? 1 : -1) * 20e-6;  // +-0.02 mm zigzag
  const Profile rough = withPoints(s, noisy);
  const Profile smooth = smoothed(rough, 1e-10);
  // Away from the flange (smooth region) the zigzag is mostly gone: the smoothed tread is closer to the truth.
  double err_rough = 0, err_smooth = 0;
  for (size_t i = 0; i < s.points().size(); ++i) {
    if (s.points()[i].y < 0.0 || s.points()[i].y > 0.05) continue;
    err_rough = std::max(err_rough, std::abs(rough.points()[i].z - s.points()[i].z));
    err_smooth = std::max(err_smooth, std::abs(smooth.points()[i].z - s.points()[i].z));
  }
  EXPECT_NEAR(err_rough, 20e-6, 1e-9);
  EXPECT_LT(err_smooth, 0.25 * err_rough);
  EXPECT_DOUBLE_EQ(smooth.points().front().y, rough.points().front().y);
  EXPECT_DOUBLE_EQ(smooth.points().back().z, rough.points().back().z);
  EXPECT_LT(largestPointMove(rough, smoothed(rough, 0.0)), 1e-12);  // lambda = 0 interpolates
}

}  // namespace
}  // namespace railflex::profile
