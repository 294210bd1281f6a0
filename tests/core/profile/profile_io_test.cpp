// Malformed profile files give line-numbered errors, never a crash.
#include <gtest/gtest.h>

#include <string>

#include "core/base/error.h"
#include "core/profile/profile_io.h"
#include "core/profile/standard_profiles.h"
#include "profile_test_support.h"

namespace railflex::profile {
namespace {

using testing::writeTemp;

std::string messageOf(const std::string& path, ProfileSide side = ProfileSide::Rail) {
  try {
    readProfileFile(path, side);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string table(int n, double step = 5.0) {
  std::string s = "# y z\n";
  for (int i = 0; i < n; ++i) s += std::to_string(i * step) + " " + std::to_string(0.01 * i * i) + "\n";
  return s;
}

TEST(ProfileImport, TableReadsMillimetres) {
  const Profile p = readTableProfile(writeTemp("ok", ".txt", table(20)), ProfileSide::Rail);
  EXPECT_NEAR(p.yMax(), 0.095, 1e-12);
  EXPECT_NEAR(p.height(0.05), 1e-5 * 100, 1e-9);
}

TEST(ProfileImport, NaNIsReportedWithItsLine) {
  std::string t = table(10);
  t += "55 nan\n";
  const std::string msg = messageOf(writeTemp("nan", ".csv", t));
  EXPECT_NE(msg.find("line 12"), std::string::npos) << msg;
  EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
}

TEST(ProfileImport, NonMonotonicPointIsReportedWithItsLine) {
  std::string t = "0 0\n5 0.1\n10 0.2\n7 0.3\n15 0.4\n20 0.5\n";
  const std::string msg = messageOf(writeTemp("order", ".txt", t));
  EXPECT_NE(msg.find("line 4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("monoton"), std::string::npos) << msg;
}

TEST(ProfileImport, TooFewPointsAndWrongUnitsAreReported) {
  EXPECT_NE(messageOf(writeTemp("few", ".txt", "0 0\n1 1\n2 2\n")).find("at least 4"), std::string::npos);
  // A profile written in metres instead of mm is 1000 times too narrow.
  EXPECT_NE(messageOf(writeTemp("units", ".txt", "0 0\n0.01 0\n0.02 0.001\n0.03 0.002\n")).find("units"),
            std::string::npos);
}

TEST(ProfileImport, GarbageLineIsReportedWithItsLine) {
  std::string t = table(10);
  t += "12.0 abc\n";
  const std::string msg = messageOf(writeTemp("garbage", ".txt", t));
  EXPECT_NE(msg.find("line 12"), std::string::npos) << msg;
}

TEST(ProfileImport, SimpackErrorsNameLines) {
  const std::string header =
      "header.begin\n type = 1\nheader.end\nspline.begin\n units.len.f = 1000\n mirror.y = 2\n point.begin\n";
  const std::string msg =
      messageOf(writeTemp("simpack", ".prw", header + "1 2\n3\n4 5\n6 7\n8 9\npoint.end\nspline.end\n"));
  EXPECT_NE(msg.find("line 6"), std::string::npos) << msg;  // mirror.y = 2
  EXPECT_NE(msg.find("line 9"), std::string::npos) << msg;  // "3"
  const std::string truncated =
      messageOf(writeTemp("simpack_trunc", ".prw", header.substr(0, header.size() - 13) + "point.begin\n1 2\n3 4\n"));
  EXPECT_NE(truncated.find("point.end"), std::string::npos) << truncated;
  EXPECT_NE(messageOf(writeTemp("missing", ".prr", "")).find("point.begin"), std::string::npos);
  EXPECT_NE(messageOf("/nonexistent/profile.prr").find("cannot open"), std::string::npos);
}

TEST(ProfileImport, SimpackHeaderOptionsAreApplied) {
  // Units in metres (factor 1), mirror y, shift z by +0.001 before mirroring; z downward in the file.
  std::string text =
      "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1\n shift.z = 0.001\n"
      " mirror.y = 1\n point.begin\n";
  for (int i = 0; i < 10; ++i) text += std::to_string(-0.02 + 0.005 * i) + " " + std::to_string(0.0001 * i) + "\n";
  text += "point.end\nspline.end\n";
  const Profile p = readSimpackProfile(writeTemp("options", ".prr", text));
  // Point i: y_file = -0.02 + 0.005 i -> internal y = -y_file; z = -(0.0001 i + 0.001).
  EXPECT_NEAR(p.height(0.02), -0.001, 1e-9);              // i = 0
  EXPECT_NEAR(p.height(-0.02), -(0.0008 + 0.001), 1e-9);  // i = 8
  EXPECT_NEAR(p.file_map.toFile(0.02), -0.02, 1e-12);
}

// Bounds (active when min < max) drop points outside; inversion reverses the order (internally y still
// increases). File in mm, z downward.
TEST(ProfileImport, SimpackBoundsAndInversion) {
  std::string text =
      "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1000\n"
      " bound.y.min = -30\n bound.y.max = 30\n inversion = 1\n point.begin\n";
  for (int i = 0; i <= 20; ++i) text += std::to_string(-50.0 + 5.0 * i) + " " + std::to_string(0.01 * i) + "\n";
  text += "point.end\nspline.end\n";
  const Profile p = readSimpackProfile(writeTemp("bounds", ".prr", text));
  EXPECT_NEAR(p.yMin(), -0.030, 1e-12);
  EXPECT_NEAR(p.yMax(), 0.030, 1e-12);
  EXPECT_NEAR(p.height(-0.030), -0.04e-3, 1e-12);  // i = 4: z = -0.04 mm
}

TEST(ProfileImport, WriteAndReadBack) {
  const Profile s = s1002Wheel();
  const std::string path = writeTemp("roundtrip", ".txt", "");
  writeTableProfile(s, path);
  const Profile r = readTableProfile(path, ProfileSide::Wheel);
  EXPECT_NEAR(r.height(-0.04), s.height(-0.04), 1e-9);
}

// The lateral lookup agrees with the exact spline (max deviation well below the 0.01 mm profile tolerance).
TEST(ProfileSpline, LookupTableMatchesParametricSpline) {
  const Profile s = s1002Wheel();
  double worst = 0;
  for (double t = 0.001; t < s.parameterLength() - 0.001; t += 1.3e-4) {
    const ProfilePoint q = s.pointAt(t);
    ProfileSample smp;
    ASSERT_TRUE(s.sample(q.y, smp));
    if (std::abs(smp.dz) < 5) worst = std::max(worst, std::abs(smp.z - q.z));
  }
  EXPECT_LT(worst, 1e-7);
  // Tread curvature: section B at S = 0: F'' = 2 * 1.565681624e-3 /mm -> z'' = -3.131e-3 /mm = -3.131 /m.
  ProfileSample smp;
  ASSERT_TRUE(s.sample(0.0, smp));
  EXPECT_NEAR(smp.d2z, -2 * 1.565681624, 0.02);
  EXPECT_NEAR(smp.dz, 3.358537058e-2, 1e-4);
}

}  // namespace
}  // namespace railflex::profile

namespace railflex::profile {
namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

// issue 15 item 3: every profile format refuses NaN and infinities with the line they are on (strtod reads
// "nan" and "inf" as numbers).
TEST(ProfileImport, InfinitiesAndNanInEveryFormatNameTheirLine) {
  for (const std::string bad : {"inf", "-Infinity", "nan", "1e999", "abc"}) {
    std::string t = table(10);
    t += "55 " + bad + "\n";
    const std::string tab = messageOf(writeTemp("inf_table", ".txt", t));
    EXPECT_NE(tab.find("line 12"), std::string::npos) << bad << ": " << tab;

    std::string simpack = "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1000\n point.begin\n";
    for (int i = 0; i < 10; ++i) simpack += std::to_string(-20 + 5 * i) + (i == 4 ? " " + bad : " 0.1") + "\n";
    simpack += "point.end\nspline.end\n";
    const std::string spk = messageOf(writeTemp("inf_simpack", ".prr", simpack));
    EXPECT_NE(spk.find("line 11"), std::string::npos) << bad << ": " << spk;
    const std::string unit = messageOf(
        writeTemp("inf_simpack_units", ".prr", replaced(simpack, "units.len.f = 1000", "units.len.f = " + bad)));
    EXPECT_NE(unit.find("line 5"), std::string::npos) << bad << ": " << unit;

    std::string miniprof = "XOffset = " + bad + "\nXYPoints = 10\n\n";
    for (int i = 0; i < 10; ++i) miniprof += std::to_string(-20 + 5 * i) + " 0.1\n";
    const std::string ban = messageOf(writeTemp("inf_miniprof", ".ban", miniprof));
    EXPECT_NE(ban.find("line 1: 'xoffset' must be a finite number in mm, got '" + bad + "'"), std::string::npos)
        << bad << ": " << ban;
  }
}

}  // namespace
}  // namespace railflex::profile
