// The nodal force rules of core/wheelrail/rim_loads.* on the rim of the coarse wheelset mesh
// (examples/elastic-wheelset-geometry.json, 15 deg sections): the nodal forces of a patch are statically
// equivalent to its force and moment (the paper's requirement of both algorithms), the shape functions
// reproduce the bilinear weights of the face, the two-stage inverse-distance split stays close to them,
// and the engine's path (frames, pitch, profile pose) puts the load on the face under the contact.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/fe/model_input.h"
#include "core/mbs/rigid_body.h"
#include "core/wheelrail/rim_loads.h"
#include "test_support.h"

using namespace railflex;
using wheelrail::RimLoadRule;

namespace {

struct CoarseRim {
  fe::Mesh mesh;
  mbs::ElasticBodyData body;
  std::unique_ptr<wheelrail::ElasticWheelsetRims> rims;
  explicit CoarseRim(int modes) {
    mesh = fe::loadMesh(railflex::testing::sourceDir() / "examples" / "elastic-wheelset-geometry.json", "wheelset");
    body.rho_body = mesh.nodes;
    body.node_mass = Eigen::VectorXd::Ones(mesh.nodeCount());
    body.H = Eigen::MatrixXd::Random(3 * mesh.nodeCount(), modes);
    rims = std::make_unique<wheelrail::ElasticWheelsetRims>(mesh, body);
  }
  Eigen::Vector3d node(int k) const { return mesh.nodes[static_cast<size_t>(k)]; }
};

// A point of face (i, j) at bilinear coordinates (u along the profile, v along the angle).
Eigen::Vector3d facePoint(const CoarseRim& c, const wheelrail::ElasticWheelRim& rim, int i, int j, double u, double v) {
  const int j1 = j + 1;
  return (1 - u) * (1 - v) * c.node(rim.nodes[j][i]) + u * (1 - v) * c.node(rim.nodes[j][i + 1]) +
         u * v * c.node(rim.nodes[j1][i + 1]) + (1 - u) * v * c.node(rim.nodes[j1][i]);
}

void expectEquivalent(const wheelrail::NodalLoads& loads, const CoarseRim& c, const Eigen::Vector3d& p,
                      const Eigen::Vector3d& F, const Eigen::Vector3d& M, double tolerance) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int a = 0; a < loads.count; ++a) {
    const auto& l = loads.loads[static_cast<size_t>(a)];
    sum += l.force_body;
    moment += (c.node(l.node) - p).cross(l.force_body);
  }
  EXPECT_LT((sum - F).norm(), 1e-12 * F.norm());
  EXPECT_LT((moment - M).norm(), tolerance) << moment.transpose() << " vs " << M.transpose();
}

}  // namespace

// The shape functions are exact: on the face the force's moment about its own point vanishes, and the
// couple is M. The two-stage inverse-distance split keeps the resultant but, on a face that is not a
// rectangle (these are trapezoids, most of all on the flange), shifts the force's line of action: the
// error stays below 5 % of the face's diagonal as a lever (measured up to 4.5 %, on the flange face).
TEST(RimLoads, EveryRuleIsStaticallyEquivalentToThePatchLoad) {
  const CoarseRim c(0);
  const auto& rim = c.rims->wheel(wheelrail::Side::Left);
  const Eigen::Vector3d F(3e3, -8e3, 7e4), M(0, 0, 40.0);  // a tread load with its spin moment
  for (auto rule : {RimLoadRule::ShapeFunctions, RimLoadRule::InverseDistance})
    for (auto [i, j, u, v] : {std::tuple{2, 3, 0.3, 0.6}, std::tuple{5, 11, 0.0, 0.9}, std::tuple{7, 20, 0.5, 0.5}}) {
      SCOPED_TRACE(::testing::Message() << "rule " << static_cast<int>(rule) << ", face " << i << ", " << j);
      const Eigen::Vector3d p = facePoint(c, rim, i, j, u, v);
      wheelrail::NodalLoads loads;
      wheelrail::patchNodalLoads(rule, rim, c.rims->dAlpha(), p, F, M, loads);
      const double diagonal = (c.node(rim.nodes[j][i]) - c.node(rim.nodes[j + 1][i + 1])).norm();
      expectEquivalent(loads, c, p, F, M,
                       rule == RimLoadRule::ShapeFunctions ? 1e-9 * F.norm() : 0.05 * diagonal * F.norm());
    }
}

TEST(RimLoads, ShapeFunctionsGiveTheFaceWeightsAndInverseDistanceStaysCloseToThem) {
  const CoarseRim c(0);
  const auto& rim = c.rims->wheel(wheelrail::Side::Right);
  const int i = 4, j = 6;
  const double u = 0.25, v = 0.7;
  const Eigen::Vector3d p = facePoint(c, rim, i, j, u, v), F(0, 0, 1e4);
  wheelrail::NodalLoads shape, inverse;
  wheelrail::patchNodalLoads(RimLoadRule::ShapeFunctions, rim, c.rims->dAlpha(), p, F, Eigen::Vector3d::Zero(), shape);
  wheelrail::patchNodalLoads(RimLoadRule::InverseDistance, rim, c.rims->dAlpha(), p, F, Eigen::Vector3d::Zero(),
                             inverse);
  auto forceOn = [](const wheelrail::NodalLoads& l, int node) {
    for (int a = 0; a < l.count; ++a)
      if (l.loads[static_cast<size_t>(a)].node == node) return l.loads[static_cast<size_t>(a)].force_body.z();
    return 0.0;
  };
  const std::array<std::pair<int, double>, 4> corners{{{rim.nodes[j][i], (1 - u) * (1 - v)},
                                                       {rim.nodes[j][i + 1], u * (1 - v)},
                                                       {rim.nodes[j + 1][i + 1], u * v},
                                                       {rim.nodes[j + 1][i], (1 - u) * v}}};
  double total = 0;
  for (auto [node, weight] : corners) {
    // The face is a flat trapezoid: its bilinear map is the element's, up to the element's slight warp.
    EXPECT_NEAR(forceOn(shape, node), weight * F.z(), 1e-3 * F.z());
    // Two stages of linear splits: exact on a rectangle, close on the trapezoid (radii 1.4 % apart).
    EXPECT_NEAR(forceOn(inverse, node), weight * F.z(), 0.02 * F.z());
    total += forceOn(shape, node);
  }
  EXPECT_NEAR(total, F.z(), 1e-9 * F.z());
}

// The engine's path: a contact patch at the bottom of the left wheel of a wheelset turned by `pitch`
// reaches the modes as H^T f of the nodal loads on the face under the bottom, at section angle pi - pitch.
TEST(RimLoads, TheEnginePathLoadsTheFaceUnderTheContact) {
  const CoarseRim c(3);
  const double pitch = 0.7;
  mbs::BodyKinematics k{};
  k.r_track = Eigen::Vector3d(10, 0, 0.46);
  k.angles = Eigen::Vector3d(0, 0, pitch);
  k.A_track_body = mbs::rotationFromAngles(k.angles);
  wheelrail::RailUnderWheel rail;  // local = inertial axes, origin at the track centre line
  rail.origin = Eigen::Vector3d(10, 0, 0);
  const auto& rim = c.rims->wheel(wheelrail::Side::Left);
  wheelrail::WheelContactState contact;
  contact.in_contact = true;
  contact.patch_count = 1;
  contact.patch_loads[0].point_track = Eigen::Vector3d(0, rim.y[6], 0.46 - rim.r[6]);
  contact.patch_loads[0].force_track = Eigen::Vector3d(1e3, 2e3, 5e4);
  wheelrail::WheelPose pose;
  pose.sections = c.rims->contactSections(pitch);
  for (auto rule : {RimLoadRule::ShapeFunctions, RimLoadRule::InverseDistance}) {
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(3);
    wheelrail::addRimContactLoads(rule, *c.rims, c.body.H, wheelrail::Side::Left, pose, contact, rail, k, Q);
    // The same loads by hand: the point and force in body axes.
    const Eigen::Vector3d p_body =
        k.A_track_body.transpose() * (contact.patch_loads[0].point_track + rail.origin - k.r_track);
    const Eigen::Vector3d F_body = k.A_track_body.transpose() * contact.patch_loads[0].force_track;
    wheelrail::NodalLoads loads;
    wheelrail::patchNodalLoads(rule, rim, c.rims->dAlpha(), p_body, F_body, Eigen::Vector3d::Zero(), loads);
    Eigen::VectorXd Q_hand = Eigen::VectorXd::Zero(3);
    for (int a = 0; a < loads.count; ++a) {
      const auto& l = loads.loads[static_cast<size_t>(a)];
      Q_hand += c.body.H.middleRows(3 * l.node, 3).transpose() * l.force_body;
      // Every loaded node lies within one section of the contact angle pi - pitch.
      if (l.force_body.norm() > 0) {
        double a_node = std::atan2(c.node(l.node).x(), c.node(l.node).z());
        EXPECT_LT(std::abs(std::remainder(a_node - (std::numbers::pi - pitch), 2 * std::numbers::pi)),
                  c.rims->dAlpha() + 1e-9);
      }
    }
    EXPECT_LT((Q - Q_hand).norm(), 1e-9 * Q_hand.norm());
    EXPECT_GT(Q_hand.norm(), 0);
  }
}
