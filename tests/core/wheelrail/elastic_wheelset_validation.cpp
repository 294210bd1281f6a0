// Validation of the elastic wheelset in the engine (core/wheelrail/elastic_rim.*, wheelset_body.*,
// core/mbs/multibody_tree.*,
// vehicle_builder.cpp; method: docs/methods/elastic-body.md, DESIGN.md section 6). The wheelset is the
// coarse Craig-Bampton model of elastic_wheelset_fixture.h (6933 nodes, 15 deg sections, 18 modes from
// 76 Hz to 4.3 kHz, journals as interfaces).
#include <cmath>
#include <fstream>
#include <map>

#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/CholmodSupport>

#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/fe/assembly.h"
#include "core/fe/craig_bampton.h"
#include "core/mbs/elastic_interface.h"
#include "core/wheelrail/elastic_rim.h"
#include "elastic_wheelset_fixture.h"

using namespace railflex;
using railflex::testing::coarseWheelsetModal;

namespace {

struct RunValues {
  std::shared_ptr<const engine::Model> model;
  Eigen::VectorXd values;
  double channel(const std::string& path) const {
    const int i = engine::findChannel(model->channels(), path);
    EXPECT_GE(i, 0) << path;
    return i >= 0 ? values[i] : NAN;
  }
};

// Runs a scenario to `end` and returns the channels at every `every` seconds.
std::vector<RunValues> runScenario(const std::filesystem::path& file, double end, double every) {
  const auto model = engine::Model::load(file);
  engine::State state = engine::initialState(*model);
  Monitor monitor;
  std::vector<RunValues> out;
  for (double t = every; t <= end + 1e-9; t += every) {
    engine::advance(*model, state, t, monitor);
    RunValues r{model, Eigen::VectorXd(static_cast<Eigen::Index>(model->channels().size()))};
    model->evaluateChannels(state.t, state.x, r.values);
    out.push_back(std::move(r));
  }
  return out;
}

// The channels at the start (the run's initial state: its static equilibrium unless the scenario says
// "given").
RunValues atStart(const std::filesystem::path& file) {
  const auto model = engine::Model::load(file);
  const engine::State state = engine::initialState(*model);
  RunValues r{model, Eigen::VectorXd(static_cast<Eigen::Index>(model->channels().size()))};
  model->evaluateChannels(state.t, state.x, r.values, state.track.get());
  return r;
}

// The scenario started from its own given state: (1) and (1b) compare the elastic wheelset with the rigid
// one from the same start, both undeformed at the same pose.
nlohmann::json fromGiven(nlohmann::json scenario) {
  scenario["simulation"]["initial_state"] = "given";
  return scenario;
}

std::filesystem::path withModal(const std::filesystem::path& dir) {
  std::filesystem::copy_file(coarseWheelsetModal(), dir / "ws.rfmodal");
  return dir;
}

// Mass and principal inertia of the elastic wheelset as the builder takes them from the .rfmodal.
std::pair<double, Eigen::Vector3d> meshInertia(const std::filesystem::path& file) {
  const auto modal = engine::Model::load(file);
  const auto& b = modal->system().tree().bodies()[0];
  return {b.mass, b.inertia};
}

// The wheelset at rest (creeping at 1 cm/s) carrying two axle boxes on its journals, 30 % modal damping.
nlohmann::json staticScenario(const std::string& rule, double box_mass, double y_journal) {
  nlohmann::json s = railflex::testing::singleWheelsetScenario(
      {{"type", "elastic"},
       {"initial", {{"y", 0.0}}},
       {"elastic",
        {{"modal", "ws.rfmodal"},
         {"contact_forces", rule},
         {"damping_ratio", 0.3},
         {"control_nodes", {{{"name", "axle_mid_bottom"}, {"point", {0.0, 0.0, -0.085}}}}}}}},
      1.0);
  s["simulation"]["speed"] = 0.01;  // > 0 (the scenario requires it); the wheel turns 1.2 deg in 1 s
  for (int side : {1, -1}) {
    const std::string name = side > 0 ? "box_left" : "box_right";
    s["vehicle"]["bodies"].push_back({{"name", name}, {"mass", box_mass}, {"inertia", {20.0, 20.0, 20.0}}});
    s["vehicle"]["joints"].push_back({{"name", name + "_bearing"},
                                      {"type", "revolute"},
                                      {"parent", "ws"},
                                      {"child", name},
                                      {"axis", "y"},
                                      {"position_parent", {0.0, side * y_journal, 0.0}}});
  }
  return s;
}

}  // namespace

// (1) With no modes the elastic wheelset is a rigid body of the mesh's mass and inertia: its run must
// reproduce the rigid wheelset's (same mass, inertia) channel by channel. Reference: the rigid wheelset
// model (conical_contact.h, validated against Klingel in klingel_validation.cpp). Tolerance: the
// two differ only in the path of the same equations (node sums of the mesh's invariants vs the principal
// moments; rounding and integrator error at rtol 1e-6): 1e-6 m in y, 1e-3 N/N in the contact force
// (measured 3.8e-10 m and 1e-5). Then with the 18 modes: the Klingel motion (0.5 s) must stay within 2 %
// of the rigid one, as the wheelset's elasticity barely changes the tread kinematics (measured 0.55 %;
// the normal force differs by 0.7 % through the contact's elastic vibration). Both start from the same
// given state (undeformed, the same pose); from their own static equilibria (the elastic one deformed under
// its loads at the held 3 mm) they differ by 2.2 % of y over the 0.5 s.
TEST(ElasticWheelsetValidation, RigidLimitReproducesTheRigidWheelset) {
  const auto dir = withModal(railflex::testing::scratchDir());
  using railflex::testing::singleWheelsetScenario;
  using railflex::testing::writeScenario;
  const auto zero =
      writeScenario(dir, "zero.json",
                    fromGiven(singleWheelsetScenario(
                        {{"type", "elastic"}, {"elastic", {{"modal", "ws.rfmodal"}, {"max_modes", 0}}}}, 0.5)));
  const auto [mass, inertia] = meshInertia(zero);
  const auto rigid = writeScenario(
      dir, "rigid.json",
      fromGiven(singleWheelsetScenario({{"mass", mass}, {"inertia", {inertia.x(), inertia.y(), inertia.z()}}}, 0.5)));
  const auto elastic = writeScenario(
      dir, "elastic.json",
      fromGiven(singleWheelsetScenario({{"type", "elastic"}, {"elastic", {{"modal", "ws.rfmodal"}}}}, 0.5)));
  const auto a = runScenario(rigid, 0.5, 0.05), b = runScenario(zero, 0.5, 0.05), c = runScenario(elastic, 0.5, 0.05);
  double dy0 = 0, dfn0 = 0, dy_el = 0, y_max = 0, dfn_el = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double y = a[i].channel("/ws/y");
    y_max = std::max(y_max, std::abs(y));
    dy0 = std::max(dy0, std::abs(b[i].channel("/ws/y") - y));
    dy_el = std::max(dy_el, std::abs(c[i].channel("/ws/y") - y));
    const double fn = a[i].channel("/ws/contact/left/fn");
    dfn0 = std::max(dfn0, std::abs(b[i].channel("/ws/contact/left/fn") - fn) / fn);
    dfn_el = std::max(dfn_el, std::abs(c[i].channel("/ws/contact/left/fn") - fn) / fn);
  }
  std::printf(
      "rigid limit: max |dy| %.2e m, max |dfn|/fn %.2e; with 18 modes: max |dy| %.2e m (of %.2e), |dfn|/fn %.2e\n", dy0,
      dfn0, dy_el, y_max, dfn_el);
  EXPECT_LT(dy0, 1e-6);
  EXPECT_LT(dfn0, 1e-3);
  EXPECT_LT(dy_el, 0.02 * y_max);
}

// (1b) The same on real profiles (S1002 on 60E1 1:40, Kik-Piotrowski + FASTSIM): with no modes the
// elastic wheelset is the rigid one (reference: the rigid wheelset on the profile contact,
// profile_contact_validation.cpp; tolerance as in (1)). With the 18 modes and each nodal force rule the
// lateral motion stays within 2 % of the rigid one and the wheel never loses contact; the normal force
// follows the rigid one with the rim's elastic vibration on top: in RMS after the start-up ringing
// (50 ms) within 2 % (measured 1.2 %). Its largest deviation (9 %) comes where the S1002 contact point jumps on the
// profile and both models take a small impact, each with its own stiffness. This failed before the profile
// contact took the roll rate into the contact point's velocity: the posed profile's elastic roll then fed
// a lateral creepage of the wrong lever, and the 87 and 134 Hz modes fluttered (normal force 0 to 90 kN
// from t = 5 ms). Measured: rigid limit 6e-10 m; 18 modes 1.2e-5 m of 3e-3 m, see the printed values.
// The wheelset is meshed with S1002 (the rim check refuses the polyline tread of the fixture's mesh). As in
// (1), both start from the same given state (from their own equilibria: 2.4 % of y).
TEST(ElasticWheelsetValidation, OnRealProfilesTheRigidLimitAndEveryForceRuleFollowTheRigidWheelset) {
  const auto dir = railflex::testing::scratchDir();
  // The coarse wheelset meshed with the S1002 profile the contact uses (its rim must be the profile's),
  // reduced as the fixture's (12 fixed-interface modes + the journals: 18 modes), on demand.
  const nlohmann::json s1002 = {
      {"geometry", (railflex::testing::sourceDir() / "examples" / "elastic-wheelset-s1002-geometry.json").string()},
      {"reduction", {{"fixed_interface_modes", 12}, {"static_correction", "none"}}}};
  auto elastic = [&](nlohmann::json extra) {
    nlohmann::json e = s1002;
    e.update(extra);
    return e;
  };
  using railflex::testing::singleWheelsetScenario;
  using railflex::testing::writeScenario;
  const nlohmann::json profile = {{"model", "profile"}};
  const auto zero =
      writeScenario(dir, "zero.json",
                    fromGiven(singleWheelsetScenario(
                        {{"type", "elastic"}, {"contact", profile}, {"elastic", elastic({{"max_modes", 0}})}}, 0.5)));
  const auto [mass, inertia] = meshInertia(zero);
  const auto rigid = writeScenario(
      dir, "rigid.json",
      fromGiven(singleWheelsetScenario(
          {{"mass", mass}, {"inertia", {inertia.x(), inertia.y(), inertia.z()}}, {"contact", profile}}, 0.5)));
  const auto a = runScenario(rigid, 0.5, 0.01), b = runScenario(zero, 0.5, 0.01);
  double dy = 0, dfn = 0, fn_min = 0, fn_rms = 0;
  auto compare = [&](const std::vector<RunValues>& c) {
    dy = dfn = fn_rms = 0, fn_min = 1e30;
    int count = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      dy = std::max(dy, std::abs(c[i].channel("/ws/y") - a[i].channel("/ws/y")));
      for (const char* side : {"left", "right"}) {
        const std::string path = fmt::format("/ws/contact/{}/fn", side);
        const double fn = a[i].channel(path), e = (c[i].channel(path) - fn) / fn;
        dfn = std::max(dfn, std::abs(e));
        fn_min = std::min(fn_min, c[i].channel(path));
        if (i >= 5) fn_rms += e * e, ++count;
      }
    }
    fn_rms = std::sqrt(fn_rms / count);
  };
  compare(b);
  std::printf("profile contact, rigid limit: max |dy| %.2e m, max |dfn|/fn %.2e\n", dy, dfn);
  EXPECT_LT(dy, 1e-6);
  EXPECT_LT(dfn, 1e-3);
  for (const char* rule : {"shape_functions", "inverse_distance", "pose_transpose"}) {
    const auto file = writeScenario(
        dir, fmt::format("{}.json", rule),
        fromGiven(singleWheelsetScenario(
            {{"type", "elastic"}, {"contact", profile}, {"elastic", elastic({{"contact_forces", rule}})}}, 0.5)));
    compare(runScenario(file, 0.5, 0.01));
    std::printf(
        "profile contact, 18 modes, %s: max |dy| %.2e m, |dfn|/fn max %.2e, RMS after 50 ms %.2e, min fn %.0f N\n",
        rule, dy, dfn, fn_rms, fn_min);
    EXPECT_LT(dy, 0.02 * 3e-3) << rule;
    EXPECT_LT(fn_rms, 0.02) << rule;
    EXPECT_GT(fn_min, 0.8 * 4800) << rule;
  }
}

namespace {

// Journal drop below the tread (journal interface translation minus the fitted profile shift at the contact
// section; left, right and their mean) and von Mises stress at the axle mid-section bottom.
struct StaticMeasures {
  double drop_side[2] = {0, 0};  // left, right [m]
  double von_mises = 0;          // [Pa]
  double drop() const { return 0.5 * (drop_side[0] + drop_side[1]); }
};

// The static load case of (2) on the reduced wheelset `dir / "ws.rfmodal"`, measured the same way in
//  - the engine at rest;
//  - the static solution of the engine's own modes, w = Omega^-2 H^T f;
//  - the full FE model (free, the reference);
//  - the full FE model with the reduction's rigid journal ties (fe::interfaceTies), what the reduction
//    approximates: the difference between the last two is the ties' stiffening of the journals, which
//    no choice of modes removes.
// With `flange` > 0 also the same loads plus a lateral force of that size on the left wheel's flange (the
// rail pushes it towards the track centre, -y) at the middle of the flank's face at the contact section,
// by the face's shape functions (the engine's default rule): modes and both full FE models.
struct StaticComparison {
  int modes = 0;
  StaticMeasures engine, modal, fe, tied;               // the engine's static load case
  StaticMeasures flange_modal, flange_fe, flange_tied;  // with the flange force
  double vertical = 0, weight = 0;                      // contact forces' vertical sum, total weight [N]
};

// How the engine's static state is reached: from the given state, settling for 1 s with 30 % modal damping
// (a dynamic check independent of the static solve), or the start in equilibrium itself, at t = 0 with the
// body's own 1 % damping.
enum class StaticState { Settled, Equilibrium };

StaticComparison staticComparison(const std::filesystem::path& dir, double flange,
                                  StaticState how = StaticState::Settled) {
  StaticComparison out;
  const double box_mass = 2000, y_journal = 0.97, g = 9.81;
  // The rule whose nodal loads the FE reference rebuilds below.
  nlohmann::json s = staticScenario("pose_transpose", box_mass, y_journal);
  if (how == StaticState::Settled) {
    s["simulation"]["initial_state"] = "given";
  } else {
    s["vehicle"]["wheelsets"][0]["elastic"]["damping_ratio"] = -1;
  }
  const auto file = railflex::testing::writeScenario(dir, "static.json", s);
  const RunValues r = how == StaticState::Settled ? runScenario(file, 1.0, 0.5).back() : atStart(file);
  const auto& sys = r.model->system();
  const auto& eb = sys.tree().elasticBodies()[0];
  const auto& rims = dynamic_cast<const wheelrail::ElasticWheelsetBody&>(*sys.wheelsets()[0].wheelset).rims();

  // Engine: journal drop below the tread per side (left = +y).
  auto interfaceNear = [&](double y) {
    const mbs::ElasticInterface* best = nullptr;
    for (const auto& f : eb.interfaces)
      if (!best || std::abs(f.point_body.y() - y) < std::abs(best->point_body.y() - y)) best = &f;
    return best;
  };
  for (int side : {1, -1}) {
    const char* wheel = side > 0 ? "left" : "right";
    out.engine.drop_side[side > 0 ? 0 : 1] =
        r.channel(fmt::format("/ws/elastic/{}/dz", wheel)) -
        r.channel(fmt::format("/ws/elastic/{}/uz", interfaceNear(side * y_journal)->name));
  }
  out.engine.von_mises = r.channel("/ws/elastic/axle_mid_bottom/von_mises");
  const double cone = std::atan(0.1);
  for (const char* side : {"left", "right"}) {
    // The contact plane is inclined by the cone angle: fn cos(cone) +- fy sin(cone) (vehicle_validation.cpp).
    const double sign = std::string(side) == "left" ? 1.0 : -1.0;
    out.vertical += r.channel(fmt::format("/ws/contact/{}/fn", side)) * std::cos(cone) +
                    sign * r.channel(fmt::format("/ws/contact/{}/fy", side)) * std::sin(cone);
  }
  out.weight = (eb.model->invariants().mass + 2 * box_mass) * g;

  // Full FE static solution.
  const auto modal = fe::readRfmodal(dir / "ws.rfmodal");
  out.modes = static_cast<int>(modal.H.cols());
  const auto material =
      fe::readWheelsetFile(railflex::testing::sourceDir() / "examples" / "elastic-wheelset-geometry.json").material;
  fe::AssemblyOptions options;
  options.mass = fe::MassType::Lumped;
  const auto matrices = fe::assemble(modal.mesh, material, options);
  const int n = modal.mesh.nodeCount();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
  for (int k = 0; k < n; ++k) f[3 * k + 2] -= modal.lumped_mass[k] * g;
  for (int side : {1, -1}) {
    const auto* journal = interfaceNear(side * y_journal);
    const auto& set = *fe::findNodeSet(modal.mesh, journal->name);
    double m = 0;
    for (int k : set) m += modal.lumped_mass[k];
    for (int k : set) f[3 * k + 2] -= box_mass * g * modal.lumped_mass[k] / m;
  }
  // The contact forces as the engine found them (lateral from the cone angle and creep, vertical), at
  // the contact section (interpolated between the two sections around angle pi - pitch), applied by the
  // engine's least-squares weights D (D^T D)^-1 g, g = (F_y, F_z, moment about the profile centroid).
  const auto sections = rims.contactSections(r.channel("/ws/pitch"));
  const auto& L = rims.wheel(wheelrail::Side::Left);
  const auto& R = rims.wheel(wheelrail::Side::Right);
  auto contactLoad = [&](const char* side, const wheelrail::ElasticWheelRim& rim) {
    const double Fy = -r.channel(fmt::format("/ws/rail/{}/fy", side)),
                 Fz = -r.channel(fmt::format("/ws/rail/{}/fz", side));
    const double py = r.channel(fmt::format("/ws/contact/{}/y", side)) - r.channel("/ws/y"), pz = -r.channel("/ws/z");
    return Eigen::Vector3d(Fy, Fz, (py - rim.centroid.x()) * Fz - (pz - rim.centroid.y()) * Fy);
  };
  for (auto [rim, g_contact] : {std::pair{&L, contactLoad("left", L)}, std::pair{&R, contactLoad("right", R)}}) {
    const int count = static_cast<int>(rim->y.size());
    // (The pose's tangential row carries F_x, zero at rest; it decouples from these three.)
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(2 * count, 3);
    for (int i = 0; i < count; ++i) {
      D.row(2 * i) << 1, 0, rim->r[i] + rim->centroid.y();
      D.row(2 * i + 1) << 0, 1, rim->y[i] - rim->centroid.x();
    }
    const Eigen::VectorXd nodal = D * (D.transpose() * D).inverse() * g_contact;
    for (auto [j, share] : {std::pair{sections.j0, 1 - sections.t}, std::pair{sections.j1, sections.t}}) {
      // Section j's profile nodes at angle j d_alpha: the in-plane force (axial, normal to the tread).
      const double a = j * rims.dAlpha();
      for (int i = 0; i < count; ++i) {
        const int k = rim->nodes[static_cast<size_t>(j)][static_cast<size_t>(i)];
        f[3 * k + 0] -= share * nodal[2 * i + 1] * std::sin(a);  // up = -e_r at the bottom
        f[3 * k + 1] += share * nodal[2 * i];
        f[3 * k + 2] -= share * nodal[2 * i + 1] * std::cos(a);
      }
    }
  }
  // Free body, inertia relief (the unbalanced rest of f, from the tread force's 15 deg spread over two
  // sections, accelerates the body rigidly): f_bal = f - M R (R^T M R)^-1 R^T f, then
  // (K + sigma M) u = f_bal with sigma = (2 pi 1 Hz)^2 (changes the elastic response by
  // sigma / omega_1^2 ~ 2e-4), and the rigid part of u removed as the modes have it removed.
  const Eigen::MatrixXd Rm = fe::rigidBodyModes(modal.mesh);
  const Eigen::MatrixXd MR = matrices.M * Rm;
  const Eigen::MatrixXd RMR = Rm.transpose() * MR;
  const fe::SparseMatrix A = matrices.K + std::pow(2 * std::numbers::pi, 2) * matrices.M;
  Eigen::CholmodSupernodalLLT<fe::SparseMatrix> llt(A);
  EXPECT_EQ(llt.info(), Eigen::Success);
  // The same with the journals tied rigidly to their interface points as in the reduction: u = T q.
  const auto ties = fe::interfaceTies(modal.mesh, modal.interface_sets);
  const fe::SparseMatrix Tt = ties.T.transpose();
  Eigen::CholmodSupernodalLLT<fe::SparseMatrix> llt_tied(fe::SparseMatrix(Tt * A * ties.T));
  EXPECT_EQ(llt_tied.info(), Eigen::Success);
  // The same measures of u as of the engine's modes: u as a one-column "mode".
  auto measures = [&](const Eigen::VectorXd& field, const Eigen::Matrix<double, 1, 6>* stress) {
    mbs::ElasticBodyData one;
    one.rho_body = modal.mesh.nodes;
    one.node_mass = modal.lumped_mass;
    one.H = field;
    const wheelrail::ElasticWheelsetRims rims_u(modal.mesh, one);
    StaticMeasures m;
    for (int side : {1, -1}) {
      const auto* journal = interfaceNear(side * y_journal);
      const auto fit = mbs::fitInterface(one, *fe::findNodeSet(modal.mesh, journal->name), journal->name);
      const auto& rim = rims_u.wheel(side > 0 ? wheelrail::Side::Left : wheelrail::Side::Right);
      const double dz = (1 - sections.t) * rim.pose_modes[static_cast<size_t>(sections.j0)](1, 0) +
                        sections.t * rim.pose_modes[static_cast<size_t>(sections.j1)](1, 0);
      m.drop_side[side > 0 ? 0 : 1] = dz - fit.H_t(2, 0);
    }
    const int mid = sys.wheelsets()[0].control_nodes[0].node;
    m.von_mises = stress ? fe::vonMises(*stress)
                         : fe::vonMises(fe::nodalStress(modal.mesh, material, options.formulation, field).row(mid));
    return m;
  };
  // Modal, full and tied solutions of one load vector.
  auto solve = [&](const Eigen::VectorXd& load, StaticMeasures& m_modal, StaticMeasures& m_fe, StaticMeasures& m_tied) {
    const Eigen::VectorXd f_bal = load - MR * RMR.ldlt().solve(Rm.transpose() * load);
    auto rigidFree = [&](Eigen::VectorXd u) {
      u -= Rm * RMR.ldlt().solve(MR.transpose() * u);
      return u;
    };
    m_fe = measures(rigidFree(llt.solve(f_bal)), nullptr);
    m_tied = measures(rigidFree(ties.T * llt_tied.solve(Tt * f_bal)), nullptr);
    // The same static loads on the engine's modes alone: w = Omega^-2 H^T f (H^T M H = I).
    const Eigen::VectorXd w_static =
        (modal.H.transpose() * f_bal)
            .cwiseQuotient((2 * std::numbers::pi * modal.frequencies_hz).array().square().matrix());
    const int mid = sys.wheelsets()[0].control_nodes[0].node;
    Eigen::Matrix<double, 1, 6> stress_modal = Eigen::Matrix<double, 1, 6>::Zero();
    for (int i = 0; i < w_static.size(); ++i)
      stress_modal += w_static[i] * modal.stress_modes[static_cast<size_t>(i)].row(mid);
    m_modal = measures(modal.H * w_static, &stress_modal);
  };
  solve(f, out.modal, out.fe, out.tied);
  if (flange > 0) {
    // The flank: the steepest segment of the left running surface (field side to flange order).
    int flank = 0;
    double steepest = -1;
    for (int i = 0; i + 1 < static_cast<int>(L.y.size()); ++i) {
      const double slope = std::abs(L.r[i + 1] - L.r[i]) / std::hypot(L.r[i + 1] - L.r[i], L.y[i + 1] - L.y[i]);
      if (slope > steepest) steepest = slope, flank = i;
    }
    Eigen::VectorXd f_flange = f;
    for (auto [j, share] : {std::pair{sections.j0, 1 - sections.t}, std::pair{sections.j1, sections.t}})
      for (int i : {flank, flank + 1})
        f_flange[3 * L.nodes[static_cast<size_t>(j)][static_cast<size_t>(i)] + 1] -= 0.5 * share * flange;
    solve(f_flange, out.flange_modal, out.flange_fe, out.flange_tied);
  }
  return out;
}

void printComparison(const char* what, const StaticComparison& c) {
  auto pct = [](double a, double b) { return 100 * (a / b - 1); };
  std::printf(
      "%s, %d modes: journal drop below the tread engine %.4e m, modes %.4e m, full FE %.4e m (engine %+.2f %%, "
      "modes %+.2f %%), tied full FE %.4e m (modes %+.2f %% of it); von Mises at the axle mid bottom engine "
      "%.3f MPa, modes %.3f MPa, full FE %.3f MPa (engine %+.2f %%, modes %+.2f %%); contact load / weight "
      "%.5f\n",
      what, c.modes, c.engine.drop(), c.modal.drop(), c.fe.drop(), pct(c.engine.drop(), c.fe.drop()),
      pct(c.modal.drop(), c.fe.drop()), c.tied.drop(), pct(c.modal.drop(), c.tied.drop()), c.engine.von_mises / 1e6,
      c.modal.von_mises / 1e6, c.fe.von_mises / 1e6, pct(c.engine.von_mises, c.fe.von_mises),
      pct(c.modal.von_mises, c.fe.von_mises), c.vertical / c.weight);
  if (c.flange_fe.von_mises > 0)
    std::printf(
        "%s, %d modes, with the flange force: drop left / right modes %+.2f / %+.2f %% of the full FE "
        "(%.4e / %.4e m), %+.2f / %+.2f %% of the tied one; von Mises modes %+.2f %% of the full FE (%.3f "
        "MPa)\n",
        what, c.modes, pct(c.flange_modal.drop_side[0], c.flange_fe.drop_side[0]),
        pct(c.flange_modal.drop_side[1], c.flange_fe.drop_side[1]), c.flange_fe.drop_side[0], c.flange_fe.drop_side[1],
        pct(c.flange_modal.drop_side[0], c.flange_tied.drop_side[0]),
        pct(c.flange_modal.drop_side[1], c.flange_tied.drop_side[1]),
        pct(c.flange_modal.von_mises, c.flange_fe.von_mises), c.flange_fe.von_mises / 1e6);
}

}  // namespace

// (2) Static: the wheelset stands (creeps at 1 cm/s) on rigid rails carrying two 2 t axle boxes on
// revolute joints at its journals, under gravity; from the given state (the wheelset undeformed), modal
// damping 30 %, 1 s to settle on its contacts (vertically: the lateral spread of the wheels under the spin
// creep settles in ~10 s at this speed, see (2d)).
// Reference: the full FE model (all 20799 DOFs, the same mesh, material and lumped masses) under the same
// loads: gravity on every node, each axle box's weight spread over its journal's nodes in proportion to
// their mass, and the engine's contact forces applied as the engine applies them (least-squares weights of
// the contact section's profile nodes); free body, inertia relief. Compared, frame-independently: the
// journal's drop below the tread (journal interface translation minus the fitted profile shift at the
// contact section, mean of left and right) and the von Mises stress at the axle mid-section bottom
// (staticComparison above).
//  a) The engine at rest must equal the static solution of its own modes, w = Omega^-2 H^T f (this checks
//     the coupling of joints, contact and modes): 1 % (measured 0.1 %).
//  b) Against the full FE the difference is the modal truncation of the reduced model, not integrator
//     error. Measured with 12 / 30 / 60 fixed-interface modes (18 / 36 / 66 modes): drop -20 / -14 / -11 %,
//     von Mises +24 / -8 / +2.5 %. The default-run model has 18 modes: bounds 25 % and 30 %; the
//     convergence with the mode count is the evidence that the method itself is right. (2c) adds the
//     static correction, which closes the gap in the stress, not in the drop.
// The contact forces must carry the total weight (Newton, 0.5 %; measured 1e-5).
TEST(ElasticWheelsetValidation, StaticJournalLoadsBendTheAxleAsTheFullFeModel) {
  const auto dir = withModal(railflex::testing::scratchDir());
  const auto c = staticComparison(dir, 0);
  printComparison("static", c);
  EXPECT_NEAR(c.vertical / c.weight, 1.0, 5e-3);
  EXPECT_GT(c.fe.drop(), 0);
  EXPECT_NEAR(c.engine.drop() / c.modal.drop(), 1.0, 0.01);
  EXPECT_NEAR(c.engine.von_mises / c.modal.von_mises, 1.0, 0.01);
  EXPECT_NEAR(c.engine.drop() / c.fe.drop(), 1.0, 0.25);
  EXPECT_NEAR(c.engine.von_mises / c.fe.von_mises, 1.0, 0.30);
}

// (2d) The start in equilibrium (core/engine/equilibrium.h) of the static case of (2), measured at t = 0,
// right after the static solve, with the body's own 1 % modal damping (no settling). Reference: the static
// solution of the engine's modes under the same loads, w = Omega^-2 H^T f (staticComparison's "modes", as in
// (2a)). The equilibrium holds what (2)'s second of settling has not reached: at 1 cm/s the lateral creep
// acts as a damper of some 1e9 N s/m, so the wheels' lateral spread under the spin creep's lateral forces
// (+-2 kN, the profile shifted 0.13 mm and rolled 0.27 mrad) settles in ~10 s; after (2)'s 1 s it is a tenth
// of it (axle stress 5.0 MPa against the equilibrium's 8.76 MPa, which the run then keeps). Bounds as in
// (2a): 1 % (measured 0.07 %), the contact forces carry the weight to 1e-4 (measured 1e-5). Against the full
// FE the equilibrium's drop is -13 %, its stress +12 % (the 18 modes' truncation, as in (2b)). Then the run
// from it must not ring: over 0.2 s (1 ms samples) the axle stress and
// the journal drop stay within 0.5 % of their t = 0 values (the contact moves 0.25 deg round the rim), where
// the same run from the given state (the wheelset resting undeformed) swings by more than 50 % at 1 %
// damping.
TEST(ElasticWheelsetValidation, EquilibriumStartIsTheStaticSolutionOfTheModesAndDoesNotRing) {
  const auto dir = withModal(railflex::testing::scratchDir());
  const auto c = staticComparison(dir, 0, StaticState::Equilibrium);
  printComparison("equilibrium at t = 0", c);
  EXPECT_NEAR(c.vertical / c.weight, 1.0, 1e-4);
  EXPECT_NEAR(c.engine.drop() / c.modal.drop(), 1.0, 0.01);
  EXPECT_NEAR(c.engine.von_mises / c.modal.von_mises, 1.0, 0.01);
  auto drop = [](const RunValues& r) {
    double d = 0;
    for (const char* side : {"left", "right"})
      d += 0.5 * (r.channel(fmt::format("/ws/elastic/{}/dz", side)) -
                  r.channel(fmt::format("/ws/elastic/journal_{}/uz", side)));
    return d;
  };
  auto scenario = [&](const std::string& initial_state) {
    nlohmann::json s = staticScenario("shape_functions", 2000, 0.97);
    s["vehicle"]["wheelsets"][0]["elastic"]["damping_ratio"] = -1;
    s["simulation"]["initial_state"] = initial_state;
    return railflex::testing::writeScenario(dir, initial_state + ".json", s);
  };
  // Both runs against the start in equilibrium (the given start is undeformed).
  const RunValues start = atStart(scenario("equilibrium"));
  const double vm0 = start.channel("/ws/elastic/axle_mid_bottom/von_mises"), drop0 = drop(start);
  auto swing = [&](const std::string& initial_state) {
    std::pair<double, double> worst{0, 0};
    for (const auto& r : runScenario(scenario(initial_state), 0.2, 0.001)) {
      worst.first = std::max(worst.first, std::abs(r.channel("/ws/elastic/axle_mid_bottom/von_mises") / vm0 - 1));
      worst.second = std::max(worst.second, std::abs(drop(r) / drop0 - 1));
    }
    return worst;
  };
  const auto from_equilibrium = swing("equilibrium"), from_given = swing("given");
  std::printf(
      "over 0.2 s at 1 %% damping, largest change of the axle von Mises / journal drop: from the equilibrium "
      "%.2e / %.2e, from the given state %.2e / %.2e\n",
      from_equilibrium.first, from_equilibrium.second, from_given.first, from_given.second);
  EXPECT_LT(from_equilibrium.first, 5e-3);
  EXPECT_LT(from_equilibrium.second, 5e-3);
  EXPECT_GT(from_given.first, 0.5);
}

namespace {

// The coarse wheelset of the fixture reduced with `fixed_modes` fixed-interface modes and the given static
// correction, written once per build tree (and renamed into place) like the fixture's own reduction.
std::filesystem::path coarseWheelsetModalWith(int fixed_modes, fe::StaticCorrection correction) {
  const auto input = railflex::testing::sourceDir() / "examples" / "elastic-wheelset-geometry.json";
  fe::ReductionInputs in;
  in.mesh = fe::loadMesh(input, "wheelset");
  in.material = fe::readWheelsetFile(input).material;
  in.assembly.mass = fe::MassType::Lumped;
  in.cb.interface_sets = {"journal_left", "journal_right"};
  in.cb.fixed_interface_modes = fixed_modes;
  in.cb.static_correction = correction;
  in.cb.damping_ratio = 0.01;
  in.source = input.string();
  in.source_hash = fe::hashFile(input);
  const auto dir = railflex::testing::binaryDir() / "test-scratch" / "elastic-wheelset";
  std::filesystem::create_directories(dir);
  const auto out = dir / fmt::format("coarse-{}-{}.rfmodal", fe::toString(correction), fixed_modes);
  if (fe::rfmodalInputHash(out) == fe::reductionHash(in)) return out;
  const auto own = dir / fmt::format("coarse-{}-{}-{}.rfmodal", fe::toString(correction), fixed_modes,
                                     static_cast<long>(::getpid()));
  fe::ModalBody body;
  fe::reduceOrReuse(in, own, body, true);
  std::filesystem::rename(own, out);
  return out;
}

}  // namespace

// (2c) The static correction (docs/fe.md "Static correction"): the load case of (2) on a basis of 35 modes,
// 17 fixed-interface modes + 6 interface modes + the 12 residual attachment vectors of the "tread" set,
// against the plain Craig-Bampton basis of the same size (29 fixed-interface modes), and with a lateral
// flange force of 20 kN on the left wheel on top (modes and full FE only; staticComparison). Reference:
// the full FE static solution of the same mesh under the same loads (free, inertia relief), as in (2).
//  a) engine = static solution of its own modes: 1 % (as (2a); measured 0.1 %).
//  b) von Mises at the axle mid-section bottom within 3 % of the full FE, vertical and flange case
//     (measured +0.04 % and +0.16 %; without the correction -7.7 % and -2.4 %).
//  c) the journal drop below the tread does not reach 3 %: measured -13.6 % (vertical; -14.0 % without
//     the correction) and -5.0 / -6.2 % left / right (flange; -5.6 / -6.4 % without). Two causes the
//     correction cannot remove: the reduction's rigid journal ties alone make the drop 5.4 % short (the
//     full FE model with the same ties: the best any basis can do), and the contact load's higher
//     circumferential harmonics n >= 2, which only fixed-interface modes carry, deform the rim locally
//     at the contact (against the tied model: -8.6 % vertical, -3.0 / -3.8 % flange). Bounds: the
//     measured values, rounded up.
TEST(ElasticWheelsetValidation, StaticCorrectionBringsTheAxleStressToTheFullFeModel) {
  const double flange = 20e3;
  const auto dir = railflex::testing::scratchDir();
  const auto plain_dir = dir / "plain", tread_dir = dir / "tread";
  std::filesystem::create_directories(plain_dir);
  std::filesystem::create_directories(tread_dir);
  std::filesystem::copy_file(coarseWheelsetModalWith(29, fe::StaticCorrection::None), plain_dir / "ws.rfmodal");
  std::filesystem::copy_file(coarseWheelsetModalWith(17, fe::StaticCorrection::Tread), tread_dir / "ws.rfmodal");
  const auto body = fe::readRfmodal(tread_dir / "ws.rfmodal");
  EXPECT_EQ(body.static_correction, "tread");
  EXPECT_EQ(body.correction_vectors, 12);
  const auto plain = staticComparison(plain_dir, flange);
  const auto tread = staticComparison(tread_dir, flange);
  printComparison("no correction", plain);
  printComparison("tread correction", tread);
  ASSERT_EQ(plain.modes, 35);
  ASSERT_EQ(tread.modes, 35);
  EXPECT_NEAR(tread.vertical / tread.weight, 1.0, 5e-3);
  // a)
  EXPECT_NEAR(tread.engine.drop() / tread.modal.drop(), 1.0, 0.01);
  EXPECT_NEAR(tread.engine.von_mises / tread.modal.von_mises, 1.0, 0.01);
  // b)
  EXPECT_NEAR(tread.engine.von_mises / tread.fe.von_mises, 1.0, 0.03);
  EXPECT_NEAR(tread.flange_modal.von_mises / tread.flange_fe.von_mises, 1.0, 0.03);
  EXPECT_GT(std::abs(plain.engine.von_mises / plain.fe.von_mises - 1), 0.03);
  // c)
  EXPECT_NEAR(tread.engine.drop() / tread.fe.drop(), 1.0, 0.15);
  EXPECT_NEAR(tread.modal.drop() / tread.tied.drop(), 1.0, 0.10);
  EXPECT_LE(std::abs(tread.engine.drop() / tread.fe.drop() - 1), std::abs(plain.engine.drop() / plain.fe.drop() - 1));
  for (int side : {0, 1}) {
    EXPECT_NEAR(tread.flange_modal.drop_side[side] / tread.flange_fe.drop_side[side], 1.0, 0.08) << side;
    EXPECT_NEAR(tread.flange_modal.drop_side[side] / tread.flange_tied.drop_side[side], 1.0, 0.05) << side;
  }
}

// (2b) The three nodal force rules put the same static wheel loads on the rim by different local
// distributions: by Saint-Venant's principle the far field must not depend on the rule. Compared: the
// journal drop below the tread and the axle mid-section stress of (2) at rest, each rule against the
// shape functions (the paper's algorithm): 1 % (measured: see the printed values).
TEST(ElasticWheelsetValidation, TheFarFieldOfTheStaticLoadDoesNotDependOnTheForceRule) {
  const auto dir = withModal(railflex::testing::scratchDir());
  std::map<std::string, std::pair<double, double>> measured;  // rule -> (journal drop, von Mises)
  for (const char* rule : {"shape_functions", "inverse_distance", "pose_transpose"}) {
    const auto file =
        railflex::testing::writeScenario(dir, fmt::format("{}.json", rule), staticScenario(rule, 2000, 0.97));
    const RunValues r = runScenario(file, 1.0, 1.0).back();
    double drop = 0;
    for (const char* side : {"left", "right"})
      drop += 0.5 * (r.channel(fmt::format("/ws/elastic/{}/dz", side)) -
                     r.channel(fmt::format("/ws/elastic/journal_{}/uz", side)));
    measured[rule] = {drop, r.channel("/ws/elastic/axle_mid_bottom/von_mises")};
    std::printf("static, %s: journal drop %.4e m, axle von Mises %.3f MPa\n", rule, drop, measured[rule].second / 1e6);
  }
  const auto& reference = measured["shape_functions"];
  EXPECT_GT(reference.first, 0);
  for (const auto& [rule, values] : measured) {
    EXPECT_NEAR(values.first / reference.first, 1.0, 0.01) << rule;
    EXPECT_NEAR(values.second / reference.second, 1.0, 0.01) << rule;
  }
}

// (3) Bad input: a missing file, a file that is not an .rfmodal, and a reduced body that is not a
// revolved wheelset give an InputError naming the field (and the file).
TEST(ElasticWheelsetValidation, BadModalFilesAreInputErrorsNamingTheField) {
  const auto dir = railflex::testing::scratchDir();
  auto expectError = [&](const std::string& modal, const std::string& needle) {
    const auto file = railflex::testing::writeScenario(
        dir, "bad.json",
        railflex::testing::singleWheelsetScenario({{"type", "elastic"}, {"elastic", {{"modal", modal}}}}, 0.1));
    try {
      engine::Model::load(file);
      ADD_FAILURE() << "no error for " << modal;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("/vehicle/wheelsets/0/elastic/modal"), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  expectError("", "needs its .rfmodal file");
  expectError("missing.rfmodal", "file not found");
  std::ofstream(dir / "text.rfmodal") << "not hdf5";
  expectError("text.rfmodal", "text.rfmodal");
  // A reduced bar (no revolved sections): the elastic body is valid, the wheelset structure is not.
  fe::ModalBody bar;
  bar.mesh.nodes = {{0, -1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
  bar.lumped_mass = Eigen::VectorXd::Constant(4, 10.0);
  bar.H = Eigen::MatrixXd::Zero(12, 0);
  bar.frequencies_hz.resize(0);
  bar.damping_ratio.resize(0);
  fe::computeInvariants(bar);
  fe::writeRfmodal(dir / "bar.rfmodal", bar);
  expectError("bar.rfmodal", "revolved");
}

// examples/elastic-wheelset.json (the bogie with its front wheelset elastic) runs as it is: its wheelset
// geometry is reduced on demand (into the test cache) to the fixture's coarse model; 0.2 s, the bogie's
// weight on the rails, and the journal deflection and axle stress channels are there and finite.
TEST(ElasticWheelsetValidation, ExampleBogieWithAnElasticWheelsetRuns) {
  const auto runs = runScenario(railflex::testing::sourceDir() / "examples" / "elastic-wheelset.json", 0.2, 0.2);
  const auto& r = runs.back();
  const double vm = r.channel("/wheelset1/elastic/axle_mid_bottom/von_mises");
  const double rim = r.channel("/wheelset1/elastic/rim_left/uz");
  std::printf("example at 0.2 s: axle mid von Mises %.2f MPa, rim node uz %.2e m, left fn %.0f N\n", vm / 1e6, rim,
              r.channel("/wheelset1/contact/left/fn"));
  EXPECT_TRUE(std::isfinite(vm) && vm > 0);
  EXPECT_TRUE(std::isfinite(rim));
  EXPECT_GT(r.channel("/wheelset1/contact/left/fn"), 1000);
}

// The scenario's wheel profile is checked against the elastic wheelset's rim: the coarse example mesh has
// a 1:20 polyline tread, not S1002, so S1002 contact on it is an error at the wheel profile naming the
// offset; the same wheelset meshed with the S1002 standard profile (examples/elastic-wheelset-s1002-
// geometry.json) agrees to micrometres and loads. A wrong nominal radius in the scenario's contact
// (through the flange back distance moving the taping line) is caught too.
TEST(ElasticWheelsetValidation, TheWheelProfileMustBeTheRimsProfile) {
  const auto dir = railflex::testing::scratchDir();
  const auto examples = railflex::testing::sourceDir() / "examples";
  auto scenario = [&](const std::string& geometry, double flange_back) {
    return railflex::testing::singleWheelsetScenario(
        {{"type", "elastic"},
         {"contact", {{"model", "profile"}, {"flange_back", flange_back}}},
         {"elastic",
          {{"geometry", (examples / geometry).string()},
           {"reduction", {{"fixed_interface_modes", 4}, {"static_correction", "none"}}}}}},
        0.01);
  };
  auto problem = [&](const nlohmann::json& s) -> std::string {
    try {
      engine::Model::load(railflex::testing::writeScenario(dir, "case.json", s));
      return "";
    } catch (const InputError& e) {
      return e.what();
    }
  };
  const std::string coarse = problem(scenario("elastic-wheelset-geometry.json", 1.360));
  EXPECT_NE(coarse.find("/vehicle/wheelsets/0/contact/wheel_profile"), std::string::npos) << coarse;
  EXPECT_NE(coarse.find("is not the elastic wheelset's rim"), std::string::npos) << coarse;
  EXPECT_EQ(problem(scenario("elastic-wheelset-s1002-geometry.json", 1.360)), "");
  const std::string shifted = problem(scenario("elastic-wheelset-s1002-geometry.json", 1.380));
  EXPECT_NE(shifted.find("contact/wheel_profile"), std::string::npos) << shifted;
}

namespace {

std::string loadProblem(const std::filesystem::path& dir, const nlohmann::json& elastic) {
  try {
    engine::Model::load(railflex::testing::writeScenario(
        dir, "case.json",
        railflex::testing::singleWheelsetScenario({{"type", "elastic"}, {"elastic", elastic}}, 0.01)));
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

}  // namespace

// Bad wheelset geometries for the reduction on demand: each an InputError at the field, naming the file
// or the set.
TEST(ElasticWheelsetValidation, BadWheelsetGeometriesAreErrorsAtTheirField) {
  const auto dir = railflex::testing::scratchDir();
  const std::string geometry =
      (railflex::testing::sourceDir() / "examples" / "elastic-wheelset-geometry.json").string();
  const std::string missing = loadProblem(dir, {{"geometry", "nowhere.json"}});
  EXPECT_NE(missing.find("/vehicle/wheelsets/0/elastic/geometry"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.json: file not found"), std::string::npos) << missing;
  const std::string both = loadProblem(dir, {{"geometry", geometry}, {"modal", "ws.rfmodal"}});
  EXPECT_NE(both.find("either elastic.modal or elastic.geometry"), std::string::npos) << both;
  const std::string set =
      loadProblem(dir, {{"geometry", geometry}, {"reduction", {{"interfaces", "journal_left,hub"}}}});
  EXPECT_NE(set.find("/vehicle/wheelsets/0/elastic/geometry"), std::string::npos) << set;
  EXPECT_NE(set.find("no node set \"hub\""), std::string::npos) << set;
  std::ofstream(dir / "broken.json") << "{\"format\": \"railflex-wheelset\", ";
  const std::string broken = loadProblem(dir, {{"geometry", (dir / "broken.json").string()}});
  EXPECT_NE(broken.find("broken.json"), std::string::npos) << broken;
}
