// Validation of the Euler (non-rotating mesh) approach of an elastic wheelset (core/wheelrail/euler_remap.*,
// the methods paper as DESIGN.md section 6 restates it; docs/methods/elastic-body.md section 10). The
// wheelsets are the coarse Craig-Bampton models of elastic_wheelset_fixture.h (15 deg sections, 18 modes).
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/engine/vehicle_builder.h"
#include "core/fe/rfmodal.h"
#include "core/mbs/elastic_body.h"
#include "core/wheelrail/modal_rotation.h"
#include "elastic_wheelset_fixture.h"

using namespace railflex;
using railflex::testing::coarseWheelsetModal;
using railflex::testing::singleWheelsetScenario;
using railflex::testing::writeScenario;

namespace {

// The coarse wheelset on two axle boxes (bearings on the journals), Euler or Lagrange, on Park's method.
nlohmann::json boxedScenario(const nlohmann::json& elastic, const nlohmann::json& contact, double end) {
  nlohmann::json w = {{"type", "elastic"}, {"elastic", elastic}};
  if (!contact.is_null()) w["contact"] = contact;
  nlohmann::json s = singleWheelsetScenario(w, end);
  s["simulation"]["integrator"] = "park";
  for (int side : {1, -1}) {
    const std::string name = side > 0 ? "box_left" : "box_right";
    s["vehicle"]["bodies"].push_back({{"name", name}, {"mass", 150.0}, {"inertia", {5.0, 5.0, 5.0}}});
    s["vehicle"]["joints"].push_back({{"name", name + "_bearing"},
                                      {"type", "revolute"},
                                      {"parent", "ws"},
                                      {"child", name},
                                      {"axis", "y"},
                                      {"position_parent", {0.0, side * 1.0, 0.0}},
                                      {"initial_velocity", {0, 0, 0, 0, 0, -5.0 / 0.46}}});
  }
  return s;
}

nlohmann::json coarseElastic(const std::string& approach, const std::string& remap = "interpolation") {
  return {{"modal", coarseWheelsetModal().string()}, {"approach", approach}, {"euler_remap", remap}};
}

struct NodeState {
  std::vector<Eigen::Vector3d> position, velocity;  // every node, track axes
  std::vector<Eigen::Matrix3d> box_orientation;
};

NodeState evaluateNodes(const engine::Model& model, const Eigen::VectorXd& x) {
  const auto& system = model.system();
  auto ws = system.makeWorkspace();
  Eigen::VectorXd xdot(x.size());
  system.derivative(0.0, x, xdot, ws);
  const auto& ew = ws.mbs.tree.elastic[0];
  const auto& body = *system.tree().elasticBodies()[0].model;
  NodeState s;
  for (int k = 0; k < body.nodes(); ++k) {
    const auto n = mbs::nodeKinematics(body, ew.q, ew.qdot, k);
    s.position.push_back(n.position_track);
    s.velocity.push_back(n.velocity_track);
  }
  for (int b = 1; b < system.tree().bodyCount(); ++b) s.box_orientation.push_back(ws.mbs.tree.bodies[b].A_track_body);
  return s;
}

}  // namespace

// A whole-section turn is exact: after the frame is turned back by d_alpha and the field carried over by X_p,
// node k stands where its predecessor p(k) stood, with its velocity, and the axle boxes have not moved
// (reference: the rigid geometry of the revolved mesh, DESIGN.md section 6: p(k) takes k's place after a turn
// of d_alpha). This pins the signs of the whole chain (pitch, bearings, X_p's predecessor and rotation). The
// tolerance is the modes' closure under the turn: X_p is orthogonal only when every n-diameter pair of modes is
// kept whole. Measured on the fixture's 18 modes: X_p^T X_p = I to 5e-13, nodes in place to 4e-16 m of 8e-6 m
// elastic displacement, velocities to 6e-15 m/s.
TEST(EulerApproachValidation, AWholeSectionTurnLeavesEveryNodeWhereItWas) {
  const auto dir = railflex::testing::scratchDir();
  const auto model =
      engine::Model::load(writeScenario(dir, "euler.json", boxedScenario(coarseElastic("euler"), {}, 0.1)));
  const auto& system = model->system();
  ASSERT_EQ(system.eulerRemap().wheelsets().size(), 1u);
  const auto& ew = system.eulerRemap().wheelsets()[0];
  const auto modal = fe::readRfmodal(coarseWheelsetModal());
  const auto& predecessor = modal.mesh.revolved.predecessor;
  const Eigen::Index nm = ew.X_p.rows();

  const Eigen::MatrixXd closure = ew.X_p.transpose() * ew.X_p - Eigen::MatrixXd::Identity(nm, nm);
  std::printf("X_p^T X_p - I: max |entry| %.2e (%ld modes)\n", closure.cwiseAbs().maxCoeff(), static_cast<long>(nm));
  // On a closed set X_p turns each n-nodal-diameter pair by n d_alpha: its eigenvalues are exp(+-i n d_alpha).
  // (Their interpolation (1 - eps) + eps exp(i n d_alpha) is what damps that content per carry-over.)
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(ew.X_p).eigenvalues();
  std::string diameters;
  for (Eigen::Index m = 0; m < nm; ++m) {
    const double n = std::abs(std::arg(lambda[m])) / ew.d_alpha;
    EXPECT_NEAR(std::abs(lambda[m]), 1.0, 1e-9);
    EXPECT_NEAR(n, std::round(n), 1e-6);
    diameters += fmt::format(" {:.0f}", n);
  }
  std::printf("nodal diameters of the modes (from X_p):%s\n", diameters.c_str());

  Eigen::VectorXd x = system.initialState();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1, 1);
  x[ew.pitch] = 0.3;
  for (Eigen::Index m = 0; m < nm; ++m) x[ew.modal + m] = 2e-5 * u(random), x[ew.modal_rate + m] = 1e-3 * u(random);
  for (int b : ew.bearings) x[b] = 0.7 * u(random);
  const NodeState before = evaluateNodes(*model, x);

  auto remap = system.eulerRemap().makeWorkspace();
  remap.turns[0] = wheelrail::EulerRemap::split(ew.d_alpha, ew.d_alpha);
  ASSERT_EQ(remap.turns[0].sections, 1);
  Eigen::VectorXd turned = x;
  system.eulerRemap().apply(turned, false, remap);
  const NodeState after = evaluateNodes(*model, turned);
  EXPECT_NEAR(turned[ew.turn], ew.d_alpha, 1e-15);

  double max_u = 0, dr = 0, dv = 0, v_max = 0;
  for (size_t k = 0; k < before.position.size(); ++k) {
    const size_t p = static_cast<size_t>(predecessor[k]);
    dr = std::max(dr, (after.position[k] - before.position[p]).norm());
    dv = std::max(dv, (after.velocity[k] - before.velocity[p]).norm());
    v_max = std::max(v_max, before.velocity[p].norm());
  }
  for (Eigen::Index r = 0; r < modal.H.rows() / 3; ++r)
    max_u = std::max(max_u, (modal.H.middleRows(3 * r, 3).leftCols(nm) * x.segment(ew.modal, nm)).norm());
  double box = 0;
  for (size_t b = 0; b < before.box_orientation.size(); ++b)
    box = std::max(box, (after.box_orientation[b] - before.box_orientation[b]).cwiseAbs().maxCoeff());
  std::printf(
      "one section turned back: node positions %.2e m (elastic displacement up to %.2e m), velocities "
      "%.2e m/s (of %.2e), box orientations %.2e\n",
      dr, max_u, dv, v_max, box);
  EXPECT_LT(dr, 1e-6 * max_u);
  EXPECT_LT(dv, 1e-9 * v_max);
  EXPECT_LT(box, 1e-12);

  // Backwards (X_p^T): node p(k) stands where k stood.
  Eigen::VectorXd back = x;
  remap.turns[0] = wheelrail::EulerRemap::split(-ew.d_alpha, ew.d_alpha);
  ASSERT_EQ(remap.turns[0].sections, -1);
  system.eulerRemap().apply(back, false, remap);
  const NodeState behind = evaluateNodes(*model, back);
  double dr_back = 0;
  for (size_t k = 0; k < before.position.size(); ++k)
    dr_back = std::max(dr_back, (behind.position[static_cast<size_t>(predecessor[k])] - before.position[k]).norm());
  EXPECT_LT(dr_back, 1e-6 * max_u);

  // A whole revolution of section turns gives the field back (X_p^sections = I on a closed set of modes).
  Eigen::VectorXd w = x.segment(ew.modal, nm), scratch(nm);
  const long sections = std::lround(2 * std::numbers::pi / ew.d_alpha);
  for (long j = 0; j < sections; ++j)
    wheelrail::EulerRemap::turnField(ew, wheelrail::EulerRemap::split(ew.d_alpha, ew.d_alpha), w, scratch);
  EXPECT_LT((w - x.segment(ew.modal, nm)).norm(), 1e-8 * w.norm());

  // The exact turn (modal_rotation.h): by one section it is X_p; turns add up; it keeps the field's size.
  const wheelrail::ModalRotation rotation(ew.X_p);
  const Eigen::VectorXd w0 = x.segment(ew.modal, nm);
  Eigen::VectorXd one = w0, parts = w0;
  rotation.turn(1.0, one, scratch);
  rotation.turn(0.3, parts, scratch);
  rotation.turn(0.7, parts, scratch);
  std::printf("rotation: one section vs X_p %.2e, 0.3 + 0.7 vs 1 %.2e, size change %.2e (closure defect %.2e)\n",
              (one - ew.X_p * w0).norm() / w0.norm(), (parts - one).norm() / w0.norm(),
              std::abs(parts.norm() / w0.norm() - 1), rotation.closureDefect());
  EXPECT_LT((one - ew.X_p * w0).norm(), 1e-9 * w0.norm());
  EXPECT_LT((parts - one).norm(), 1e-12 * w0.norm());
  EXPECT_LT(std::abs(parts.norm() / w0.norm() - 1), 1e-12);
}

namespace {

struct Trace {
  std::vector<double> y, fn_left, fn_right, fx_left, dz_left, pitch;
  long steps = 0;
  double seconds = 0;
};

Trace runTrace(const std::filesystem::path& file, double end, double every) {
  const auto model = engine::Model::load(file);
  engine::State state = engine::initialState(*model);
  Monitor monitor;
  Trace trace;
  Eigen::VectorXd values(static_cast<Eigen::Index>(model->channels().size()));
  auto at = [&](const char* path) { return values[engine::findChannel(model->channels(), path)]; };
  const auto start = std::chrono::steady_clock::now();
  for (long i = 1; i * every <= end + 1e-9; ++i) {
    engine::advance(*model, state, static_cast<double>(i) * every, monitor);
    model->evaluateChannels(state.t, state.x, values);
    trace.y.push_back(at("/ws/y"));
    trace.fn_left.push_back(at("/ws/contact/left/fn"));
    trace.fn_right.push_back(at("/ws/contact/right/fn"));
    trace.fx_left.push_back(at("/ws/contact/left/fx"));
    trace.dz_left.push_back(at("/ws/elastic/left/dz"));
    trace.pitch.push_back(at("/ws/pitch"));
  }
  trace.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  trace.steps = state.stats.steps;
  return trace;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b, size_t from = 0) {
  double d = 0;
  for (size_t i = from; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

double rmsDifference(const std::vector<double>& a, const std::vector<double>& b, size_t from) {
  double s = 0;
  for (size_t i = from; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size() - from));
}

double rms(const std::vector<double>& a, size_t from) {
  double s = 0;
  for (size_t i = from; i < a.size(); ++i) s += a[i] * a[i];
  return std::sqrt(s / static_cast<double>(a.size() - from));
}

}  // namespace

// Euler against Lagrange on the same run: the S1002-meshed coarse wheelset on S1002/60E1 (Kik-Piotrowski +
// FASTSIM), two axle boxes, 5 m/s, starting 3 mm off centre (the Klingel motion). Both approaches solve the
// same equations; they differ in where the contact sits on the mesh (Lagrange: it travels round the rim, the
// section interpolation of the pose and the shape functions ripple at the section-passing frequency; Euler: it
// stays inside one section pair) and, for the paper's carry-over before every step, by its interpolation's
// damping of the n-diameter content (euler_remap.h). Reference: the Lagrange run (validated in
// elastic_wheelset_validation.cpp); the paper (DESIGN.md section 6) finds both give practically the same
// displacements and stresses. Carrying over by whole sections (no interpolation) is an exact relabelling of
// the same discrete model, so it must reproduce Lagrange to rounding: measured 3e-12 m in y, 2e-3 N in fn
// (bounds 1e-9 m, 0.1 N). The paper's carry-over before every step: measured over 0.5 s max |dy| 4.5e-6 m of
// the 3 mm motion, normal force RMS difference 0.66 % (bounds 2e-5 m, 1.5 %), the difference growing with time
// as the two Klingel motions drift apart in phase (0.06 % over 0.3 s, next test). The exact turn of the modal
// field before every step (modal_rotation.h), with no damping: max |dy| 4.5e-7 m, fn RMS 0.17 % (bounds 2e-6 m,
// 0.5 %): what is left is where the contact sits on the mesh.
TEST(EulerApproachValidation, EulerFollowsLagrangeOnRealProfiles) {
  const auto dir = railflex::testing::scratchDir();
  const nlohmann::json s1002 = {
      {"geometry", (railflex::testing::sourceDir() / "examples" / "elastic-wheelset-s1002-geometry.json").string()},
      {"reduction", {{"fixed_interface_modes", 12}, {"static_correction", "none"}}}};
  auto scenario = [&](const std::string& approach, const std::string& remap) {
    nlohmann::json e = s1002;
    e["approach"] = approach;
    e["euler_remap"] = remap;
    nlohmann::json s = boxedScenario(e, {{"model", "profile"}}, 0.5);
    s["vehicle"]["wheelsets"][0]["initial"]["y"] = 0.003;
    return writeScenario(dir, fmt::format("{}-{}.json", approach, remap), s);
  };
  const double every = 0.002;
  const Trace lagrange = runTrace(scenario("lagrange", "rotation"), 0.5, every);
  const size_t settled = static_cast<size_t>(0.05 / every);
  const double fn = rms(lagrange.fn_left, settled);
  for (const char* remap : {"interpolation", "rotation", "whole_sections"}) {
    const Trace euler = runTrace(scenario("euler", remap), 0.5, every);
    const double dy = maxDifference(euler.y, lagrange.y), dfn = rmsDifference(euler.fn_left, lagrange.fn_left, settled);
    const double ddz = rmsDifference(euler.dz_left, lagrange.dz_left, settled), dz = rms(lagrange.dz_left, settled);
    const double dpitch = maxDifference(euler.pitch, lagrange.pitch);
    std::printf(
        "Euler (%s) vs Lagrange: max |dy| %.2e m (of 3e-3), fn RMS diff %.3g N of %.3g N (%.2f %%), pose dz "
        "RMS diff %.2e of %.2e m, max |dpitch| %.2e rad; steps %ld vs %ld, %.2f s vs %.2f s\n",
        remap, dy, dfn, fn, 100 * dfn / fn, ddz, dz, dpitch, euler.steps, lagrange.steps, euler.seconds,
        lagrange.seconds);
    EXPECT_LT(dpitch, 1e-4) << remap;  // the wheel's angle is pitch + turn
    if (std::string(remap) == "whole_sections") {
      EXPECT_LT(dy, 1e-9);
      EXPECT_LT(dfn, 0.1);
    } else if (std::string(remap) == "rotation") {
      EXPECT_LT(dy, 2e-6);
      EXPECT_LT(dfn, 0.005 * fn);
    } else {
      EXPECT_LT(dy, 2e-5);
      EXPECT_LT(dfn, 0.015 * fn);
      EXPECT_LT(ddz, 0.15 * dz);
    }
  }
}

// How the Euler approach's difference from Lagrange shrinks with the angle step: the S1002-meshed wheelset
// with 15 and 7.5 deg sections (the reduction's modes as in the test above). The paper's carry-over
// interpolates linearly between neighbouring sections, so its error is first order in d_alpha: the
// numerical damping of an n-diameter component is (Omega / d_alpha)(1 - eps)(1 - cos n d_alpha) per second,
// about Omega n^2 d_alpha / 2, whatever the step (euler_remap.h). Measured over 0.3 s: normal force RMS
// difference 0.059 % and 0.016 % (ratio 3.8), max |dy| 3.4e-6 and 1.8e-6 m (ratio 1.9): the lateral motion
// converges at first order, the normal force faster. Bound: both must shrink by at least 1.5 when the step halves.
TEST(EulerApproachValidation, TheEulerDifferenceShrinksWithTheAngleStep) {
  const auto dir = railflex::testing::scratchDir();
  const auto source = railflex::testing::sourceDir() / "examples" / "elastic-wheelset-s1002-geometry.json";
  nlohmann::json fine = nlohmann::json::parse(std::ifstream(source));
  fine["mesh"]["d_alpha"] = std::numbers::pi / 24;
  std::ofstream(dir / "fine-geometry.json") << fine.dump(2);
  auto scenario = [&](const std::filesystem::path& geometry, const std::string& approach) {
    const nlohmann::json e = {{"geometry", geometry.string()},
                              {"reduction", {{"fixed_interface_modes", 12}, {"static_correction", "none"}}},
                              {"approach", approach},
                              {"euler_remap", "interpolation"}};
    nlohmann::json s = boxedScenario(e, {{"model", "profile"}}, 0.3);
    s["vehicle"]["wheelsets"][0]["initial"]["y"] = 0.003;
    return writeScenario(dir, fmt::format("{}-{}.json", geometry.stem().string(), approach), s);
  };
  const double every = 0.002;
  const size_t settled = static_cast<size_t>(0.05 / every);
  double difference[2] = {0, 0}, dy[2] = {0, 0};
  int i = 0;
  for (const auto& geometry : {source, dir / "fine-geometry.json"}) {
    const Trace lagrange = runTrace(scenario(geometry, "lagrange"), 0.3, every);
    const Trace euler = runTrace(scenario(geometry, "euler"), 0.3, every);
    difference[i] = rmsDifference(euler.fn_left, lagrange.fn_left, settled) / rms(lagrange.fn_left, settled);
    dy[i] = maxDifference(euler.y, lagrange.y);
    std::printf("%s: fn RMS difference Euler - Lagrange %.3f %%, max |dy| %.2e m; steps %ld vs %ld\n",
                i == 0 ? "15 deg" : "7.5 deg", 100 * difference[i], dy[i], euler.steps, lagrange.steps);
    ++i;
  }
  std::printf("ratio 15 deg / 7.5 deg: fn %.2f, y %.2f (first order: 2)\n", difference[0] / difference[1],
              dy[0] / dy[1]);
  EXPECT_GT(difference[0], 1.5 * difference[1]);
  EXPECT_GT(dy[0], 1.5 * dy[1]);
  EXPECT_LT(difference[0], 0.005);
}

// What the Euler approach cannot take is refused at the field, with the reason.
TEST(EulerApproachValidation, WhatTheEulerApproachCannotTakeIsAnErrorAtItsField) {
  const auto dir = railflex::testing::scratchDir();
  auto problems = [&](const nlohmann::json& s) {
    std::string all;
    for (const auto& issue : engine::checkScenarioDocument(s, (dir / "s.json").string()))
      all += issue.location + ": " + issue.message + "\n";
    return all;
  };
  nlohmann::json cvode = boxedScenario(coarseElastic("euler"), {}, 0.1);
  cvode["simulation"]["integrator"] = "cvode_bdf";
  EXPECT_NE(problems(cvode).find("/vehicle/wheelsets/0/elastic/approach: the Euler approach"), std::string::npos)
      << problems(cvode);
  nlohmann::json fixed = boxedScenario(coarseElastic("euler"), {}, 0.1);
  fixed["vehicle"]["joints"][0]["type"] = "fixed";
  EXPECT_NE(problems(fixed).find("/vehicle/joints/0/type: a joint on the Euler wheelset"), std::string::npos)
      << problems(fixed);
  nlohmann::json off = boxedScenario(coarseElastic("euler"), {}, 0.1);
  off["vehicle"]["joints"][1]["position_parent"] = {0.0, -1.0, 0.1};
  EXPECT_NE(problems(off).find("/vehicle/joints/1/position_parent: a joint on the Euler wheelset"), std::string::npos)
      << problems(off);
  // The same joints on a Lagrange wheelset are fine.
  fixed["vehicle"]["wheelsets"][0]["elastic"]["approach"] = "lagrange";
  EXPECT_EQ(problems(fixed), "");
}
