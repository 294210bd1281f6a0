// Unit tests of core/fe/wheelset_geometry.* and wheelset_mesh.*: schema validation with JSON pointers,
// profile points as nodes of every section, predecessors, exact volume of the revolved mesh.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/fe/assembly.h"
#include "core/fe/wheelset_mesh.h"

namespace railflex::fe {
namespace {

const std::string kCoarse = std::string(RAILFLEX_SOURCE_DIR) + "/tests/data/fe/wheelset_coarse.json";

TEST(FeWheelsetGeometry, ReadsTheFileAndConvertsMillimetres) {
  const auto g = readWheelsetFile(kCoarse);
  EXPECT_EQ(g.axle.size(), 7u);
  EXPECT_NEAR(g.axleLength(), 2.14, 1e-12);
  ASSERT_EQ(g.wheel.profile.size(), 15u);
  EXPECT_DOUBLE_EQ(g.wheel.profile.back().x(), 0.070);
  EXPECT_DOUBLE_EQ(g.wheel.profile.back().y(), 0.020);
}

TEST(FeWheelsetGeometry, ReportsEveryProblemWithItsJsonPointer) {
  auto j = railflex::readJsonFile(kCoarse);
  j["wheel"]["rim_inner_radius"] = 0.5;       // above the running surface
  j["axle"]["segments"][0]["radius"] = -1.0;  // not positive
  j["wheel"]["hub"]["colour"] = "red";        // unknown field
  try {
    wheelsetGeometryFromJson(j, "w.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    std::string all;
    for (const auto& i : e.issues()) all += i.location + ": " + i.message + "\n";
    EXPECT_NE(all.find("/axle/segments/0/radius"), std::string::npos) << all;
    EXPECT_NE(all.find("/wheel/hub/colour"), std::string::npos) << all;
  }
  j = railflex::readJsonFile(kCoarse);
  j["wheel"]["rim_inner_radius"] = 0.5;
  try {
    wheelsetGeometryFromJson(j, "w.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].location, "/wheel/rim_inner_radius");
    EXPECT_EQ(e.issues()[0].file, "w.json");
  }
}

// Volume of the polygonal revolution: every plane point at radius r sweeps chords, so the mesh volume is
// exactly N sin(d_alpha) * integral of r dA over the section (N sections).
double sectionFirstMoment(const std::vector<Eigen::Vector2d>& p) {
  double s = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    s += (a.y() + b.y()) * cross;
  }
  return s / 6.0;
}

TEST(FeWheelsetMesh, ProfilePointsAreNodesOfEverySectionAndTheVolumeIsExact) {
  const auto g = readWheelsetFile(kCoarse);
  const auto outline = wheelsetOutline(g);
  ASSERT_EQ(outline.profile_points.size(), 2u);
  const auto mesh = wheelsetMesh(g);
  const auto& rs = mesh.revolved;
  EXPECT_EQ(rs.section_count, 36);
  ASSERT_EQ(rs.profile_sizes.size(), 2u);
  // Every kept profile point (here all 15, spacing 4 mm < point distance) of the right wheel is a node.
  EXPECT_EQ(rs.profile_sizes[1], 15);
  std::printf("wheelset mesh: %d nodes, %d hex8, %d wedge6\n", mesh.nodeCount(), mesh.countOf(ElementType::Hex8),
              mesh.countOf(ElementType::Wedge6));
  const double volume = rs.section_count * std::sin(rs.d_alpha) * sectionFirstMoment(outline.points);
  const double mass = lumpedNodalMasses(mesh, 1.0).sum();
  EXPECT_NEAR(mass / volume, 1.0, 1e-9);
  // Nodes of section j at the right wheel's profile points: the point (y, R0 + z) turned by j d_alpha.
  int found = 0;
  for (int k = 0; k < mesh.nodeCount(); ++k) {
    if (rs.section[k] < 0) continue;
    const auto& p = mesh.nodes[k];
    const double r = std::hypot(p.x(), p.z());
    for (const auto& q : g.wheel.profile)
      if (std::abs(p.y() - (0.75 - q.x())) < 1e-9 && std::abs(r - (0.46 + q.y())) < 1e-9) ++found;
  }
  EXPECT_EQ(found, 15 * 36);
  EXPECT_FALSE(mesh.node_sets.at("journal_left").empty());
  EXPECT_FALSE(mesh.node_sets.at("journal_right").empty());
}

}  // namespace
}  // namespace railflex::fe
