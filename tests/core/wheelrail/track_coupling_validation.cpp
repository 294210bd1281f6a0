// Validation of the wheelset-track coupling (core/wheelrail, core/engine/vehicle_builder): a rigid
// wheelset on the route of the scenario's track (curves with cant, irregularities) and on the massless and
// inertial rail models.
#include <cmath>
#include <fstream>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/base/json_file.h"
#include "core/base/monitor.h"
#include "core/engine/model.h"
#include "core/engine/simulation.h"
#include "core/engine/state.h"
#include "core/model/scenario.h"
#include "core/wheelrail/conical_contact.h"
#include "test_support.h"

using namespace railflex;
using nlohmann::json;

namespace {

constexpr double kMass = 1500, kRadius = 0.46, kContactDistance = 1.5, kGravity = 9.81;

json scenarioWith(const json& track, double speed, double conicity, double position, double y0 = 0.0) {
  return {{"format", "railflex-scenario"},
          {"version", 1},
          {"vehicle",
           {{"wheelsets",
             {{{"name", "ws"},
               {"mass", kMass},
               {"inertia", {800, 120, 800}},
               {"radius", kRadius},
               {"conicity", conicity},
               {"contact_distance", kContactDistance},
               {"position", position},
               {"initial", {{"y", y0}}}}}}}},
          {"track", track},
          {"simulation", {{"speed", speed}, {"end_time", 10.0}, {"gravity", kGravity}, {"rtol", 1e-7}}}};
}

struct Probe {
  std::shared_ptr<const engine::Model> model;
  engine::State state;
  Eigen::VectorXd values;
  Monitor monitor;

  explicit Probe(const json& scenario, const std::string& file = "case.json")
      : model(engine::Model::finalize(model::scenarioFromJson(scenario, file))), state(engine::initialState(*model)) {
    values.resize(static_cast<Eigen::Index>(model->channels().size()));
  }
  void advanceTo(double t) {
    engine::advance(*model, state, t, monitor);
    model->evaluateChannels(state.t, state.x, values);
  }
  double operator[](const std::string& path) const {
    const int i = engine::findChannel(model->channels(), path);
    EXPECT_GE(i, 0) << path;
    return i >= 0 ? values[i] : NAN;
  }
  // Lateral force of the rails on the wheelset in the track plane (the rail channels hold the reaction).
  double lateralForce() const { return -((*this)["/ws/rail/left/fy"] + (*this)["/ws/rail/right/fy"]); }
};

// Means of a few channels over [t0, t1], sampled every dt.
std::vector<double> means(Probe& p, double t0, double t1, double dt,
                          const std::vector<std::function<double(const Probe&)>>& quantities) {
  std::vector<double> sum(quantities.size(), 0.0);
  int n = 0;
  for (double t = t0; t <= t1 + 1e-12; t += dt, ++n) {
    p.advanceTo(t);
    for (size_t i = 0; i < quantities.size(); ++i) sum[i] += quantities[i](p);
  }
  for (auto& s : sum) s /= n;
  return sum;
}

// Steady curving of the two-axle bogie example on a circular left curve with cant (the right rail is the
// outer one, lifted by `cant`). Quasi-static equilibrium of the whole vehicle (Newton's second law on the
// circular path; e.g. S. Iwnicki (ed.), "Handbook of Railway Vehicle Dynamics" (2006) ch. 9, or A.H.
// Wickens, "Fundamentals of Rail Vehicle Dynamics" (2003) section 5.2): in the track plane the rails
// supply F_y = M (v^2/R cos(phi) - g sin(phi)), sin(phi) = cant / b (b the rail distance), i.e. to first
// order M (v^2/R - g cant / b); with balanced cant (cant deficiency 0) F_y = 0;
// the load normal to the track plane is M (g cos(phi) + v^2/R sin(phi)). The bogie's lateral kinematic mode (period
// about 1.8 s at 20 m/s) decays by about 0.4 per period; the mean is taken over one period after 8 s.
// Tolerances: 0.2 % of M v^2/R (balanced), 0.5 % of the force (deficiency); measured: 0.1 N and 0.2 N.
struct CurveResult {
  double lateral_force = 0, reference_force = 0, centrifugal = 0, speed = 0;
  double load_left = 0, load_right = 0, y_front = 0, y_rear = 0;
  double reference_normal = 0;  // M (g cos(phi) + v^2/R sin(phi)), normal to the track plane
};

double sumOverWheels(const Probe& p, const char* quantity) {
  double sum = 0;
  for (const char* w : {"wheelset1", "wheelset2"})
    for (const char* side : {"left", "right"}) sum += p[fmt::format("/{}/rail/{}/{}", w, side, quantity)];
  return sum;
}

CurveResult steadyBogieCurve(double radius, double cant, double speed) {
  json doc = railflex::readJsonFile(railflex::testing::sourceDir() / "examples" / "bogie.json");
  doc["track"] = {
      {"route",
       {{"elements",
         {{{"type", "curve"}, {"length", 2000}, {"radius", radius}, {"direction", "left"}, {"cant", cant}}}},
        {"rail_distance", 1.5}}}};
  doc["simulation"]["speed"] = speed;
  doc["simulation"]["end_time"] = 12.0;
  // Start 20 m into the curve.
  for (auto& w : doc["vehicle"]["wheelsets"]) w["position"] = w["position"].get<double>() + 20;
  for (auto& b : doc["vehicle"]["bodies"])
    if (b.contains("position")) b["position"][0] = b["position"][0].get<double>() + 20;
  Probe p(doc);
  double total_mass = 0;
  for (const auto& w : p.model->scenario().wheelsets) total_mass += w.mass;
  for (const auto& b : p.model->scenario().bodies) total_mass += b.mass;
  const double period = 1.8, t0 = 8.0;
  const auto m =
      means(p, t0, t0 + period, 0.005,
            {[](const Probe& q) { return -sumOverWheels(q, "fy"); }, [](const Probe& q) { return q["/wheelset1/vx"]; },
             [](const Probe& q) { return -(q["/wheelset1/rail/left/fz"] + q["/wheelset2/rail/left/fz"]); },
             [](const Probe& q) { return -(q["/wheelset1/rail/right/fz"] + q["/wheelset2/rail/right/fz"]); },
             [](const Probe& q) { return q["/wheelset1/y"]; }, [](const Probe& q) { return q["/wheelset2/y"]; }});
  CurveResult r;
  const double v = m[1], phi = std::asin(cant / 1.5);
  r.lateral_force = m[0];
  r.speed = v;
  r.centrifugal = total_mass * v * v / radius;
  r.reference_force = total_mass * (v * v / radius * std::cos(phi) - kGravity * std::sin(phi));
  r.reference_normal = total_mass * (kGravity * std::cos(phi) + v * v / radius * std::sin(phi));
  r.load_left = m[2], r.load_right = m[3], r.y_front = m[4], r.y_rear = m[5];
  return r;
}

}  // namespace

TEST(TrackCouplingValidation, BogieInACurveWithBalancedCantNeedsNoLateralForce) {
  const double radius = 500, speed = 20;
  const double cant = 1.5 * std::sin(std::atan(speed * speed / (radius * kGravity)));  // deficiency 0
  const auto r = steadyBogieCurve(radius, cant, speed);
  // Balanced cant: the lateral rail force vanishes to within 0.2 % of M v^2 / R (measured: 0.1 N of 4.5 kN).
  EXPECT_NEAR(r.lateral_force, r.reference_force, 0.002 * r.centrifugal)
      << "F_y " << r.lateral_force << " N, reference " << r.reference_force << " N, M v^2/R " << r.centrifugal;
  EXPECT_NEAR((r.load_left + r.load_right) / r.reference_normal, 1.0, 0.005);
  std::printf(
      "balanced: F_y %.1f N, reference %.1f N (M v^2/R %.0f N), loads %.0f / %.0f N, normal ratio %.5f, y %.2f / "
      "%.2f mm\n",
      r.lateral_force, r.reference_force, r.centrifugal, r.load_left, r.load_right,
      (r.load_left + r.load_right) / r.reference_normal, 1e3 * r.y_front, 1e3 * r.y_rear);
}

TEST(TrackCouplingValidation, BogieInACurveWithCantDeficiencyBalancesTheQuasiStaticForce) {
  const double radius = 500, speed = 20, cant = 0.06;  // about half the balancing cant
  const auto r = steadyBogieCurve(radius, cant, speed);
  EXPECT_GT(r.reference_force, 0.3 * r.centrifugal);  // the case has a real deficiency
  EXPECT_NEAR(r.lateral_force / r.reference_force, 1.0, 0.005)
      << "F_y " << r.lateral_force << " N, M (v^2/R cos phi - g sin phi) " << r.reference_force << " N";
  EXPECT_NEAR((r.load_left + r.load_right) / r.reference_normal, 1.0, 0.005);
  std::printf("deficiency: F_y %.1f N, reference %.1f N, loads %.0f / %.0f N, normal ratio %.5f, y %.2f / %.2f mm\n",
              r.lateral_force, r.reference_force, r.load_left, r.load_right,
              (r.load_left + r.load_right) / r.reference_normal, 1e3 * r.y_front, 1e3 * r.y_rear);
}

// A single cosine dip of depth a and length L in both rails (measured-irregularity CSV), run over at low
// speed. Quasi-static analysis: the excitation frequency v / L = 1 Hz is far below the wheel-on-contact
// vertical natural frequency (about 100 Hz), so the wheelset centre follows the rail,
// z(s) = z0 - a/2 (1 - cos(2 pi (s - s1) / L)), to within the dynamic term (m/2) v^2 z'' / k_contact,
// below 1e-3 a here. Tolerance: 1 % of a for the depth, 0.1 % of a for the path (measured: 3e-5 a).
TEST(TrackCouplingValidation, WheelsetFollowsACosineDipQuasiStatically) {
  const auto dir = railflex::testing::scratchDir();
  const double depth = 1e-3, length = 2.0, s1 = 5.0, speed = 2.0;
  auto dip = [&](double s) {
    return s < s1 || s > s1 + length ? 0.0 : -0.5 * depth * (1 - std::cos(2 * std::numbers::pi * (s - s1) / length));
  };
  {
    std::ofstream csv(dir / "dip.csv");
    csv << "s,vertical\n";
    for (int i = 0; i <= 2000; ++i) csv << fmt::format("{},{:.12g}\n", 0.01 * i, dip(0.01 * i));
  }
  const json track = {{"length", 50.0}, {"irregularities", {{"source", "measured"}, {"file", "dip.csv"}}}};
  Probe p(scenarioWith(track, speed, 0.05, 2.0), (dir / "case.json").string());
  p.advanceTo(1.0);
  const double z0 = p["/ws/z"];
  double worst = 0, deepest = 0;
  for (double t = 1.0; t <= 5.0; t += 0.005) {
    p.advanceTo(t);
    const double s = p["/ws/x"], z = p["/ws/z"];
    worst = std::max(worst, std::abs(z - z0 - dip(s)));
    deepest = std::min(deepest, z - z0);
  }
  EXPECT_GT(p["/ws/x"], s1 + length + 0.5);  // it has passed the dip
  EXPECT_NEAR(deepest / -depth, 1.0, 0.01) << deepest;
  EXPECT_LT(worst, 1e-3 * depth) << "largest deviation from the quasi-static path " << worst << " m";
  std::printf("dip: deepest %.4g m (depth %.4g m), largest deviation %.3g m\n", deepest, depth, worst);
}

namespace {
json lumpedTrack(const std::string& type, const json& parameters) {
  return {{"model", {{"type", type}, {type, parameters}}}};
}
}  // namespace

// Massless rail (spring k and damper c per wheel under the contact): the static rail deflection under a
// wheel is its load over the stiffness, u = W / k (Hooke). The run starts with undeflected rails and must
// settle to it; the wheelset sinks by the same u relative to a rigid track. Tolerance 0.1 %.
TEST(TrackCouplingValidation, MasslessRailDeflectsByLoadOverStiffness) {
  const double k = 1.0e8;
  const json parameters = {
      {"vertical_stiffness", k}, {"vertical_damping", 1.0e5}, {"lateral_stiffness", 5.0e7}, {"lateral_damping", 5.0e4}};
  Probe p(scenarioWith(lumpedTrack("massless", parameters), 5.0, 0.05, 2.0));
  const int offset = p.model->system().trackStateOffset();
  for (int dof = 0; dof < p.model->system().track().model->dofs(); ++dof) p.state.x[offset + dof] = 0.0;
  p.advanceTo(0.5);
  const double W = 0.5 * kMass * kGravity;
  for (const char* side : {"left", "right"}) {
    const double z = p[fmt::format("/ws/rail/{}/z", side)], load = -p[fmt::format("/ws/rail/{}/fz", side)];
    EXPECT_NEAR(-z * k / load, 1.0, 1e-3) << side << ": u " << z << " m, load " << load << " N";
    EXPECT_NEAR(-z * k / W, 1.0, 1e-3) << side << ": u " << z << " m, m g / 2 = " << W << " N";
  }
  Probe rigid(scenarioWith(json::object(), 5.0, 0.05, 2.0));
  rigid.advanceTo(0.5);
  EXPECT_NEAR((rigid["/ws/z"] - p["/ws/z"]) / (W / k), 1.0, 5e-3);
  std::printf("massless: u %.6g m, W/k %.6g m, sink vs rigid %.6g m\n", p["/ws/rail/left/z"], W / k,
              rigid["/ws/z"] - p["/ws/z"]);
}

// Inertial rail: a rigid rail body (mass m_r) per wheelset on springs k_r and dampers c_r per wheel, the
// wheelset (mass m_w) on it through the two Hertz contacts, linearized at the static load:
// k_n = 3/2 N / delta (Hertz, N ~ delta^1.5) and the contact's normal damping c_n, both along the contact
// normal inclined by the cone angle gamma (vertically: times cos^2 gamma). The two-mass model
//   m_w z_w'' = -2 k_c (z_w - z_r) - 2 c_c (z_w' - z_r'),
//   m_r z_r'' =  2 k_c (z_w - z_r) + 2 c_c (z_w' - z_r') - 2 k_r z_r - 2 c_r z_r'
// (the wheel / rail-mass model of e.g. K. Knothe, S.L. Grassie, "Modelling of railway track and
// vehicle/track interaction at high frequencies", Vehicle System Dynamics 22 (1993) 209-262) has two
// damped modes. The run starts displaced along the lower mode; its damped frequency from the zero
// crossings of the wheelset's vertical velocity must match within 0.2 % (measured: 0.01 %).
TEST(TrackCouplingValidation, InertialRailWheelBounceMatchesTheTwoMassModel) {
  const double m_r = 200, k_r = 1.0e8, c_r = 2.0e3, conicity = 0.05;
  const json parameters = {{"per", "wheelset"},          {"mass", m_r},
                           {"vertical_stiffness", k_r},  {"vertical_damping", c_r},
                           {"lateral_stiffness", 5.0e7}, {"lateral_damping", 5.0e4}};
  Probe p(scenarioWith(lumpedTrack("inertial", parameters), 5.0, conicity, 2.0));
  const auto& system = p.model->system();
  const double gamma = std::atan(conicity), W = 0.5 * kMass * kGravity;
  const auto& conical = dynamic_cast<const wheelrail::ConicalContactModel&>(*system.wheelsets()[0].contact);
  const double delta = wheelrail::staticApproach(conical.geometry(), conical.material(), W);
  const double k_c = 1.5 * (W / std::cos(gamma)) / delta * std::cos(gamma) * std::cos(gamma);
  const double c_c = conical.material().normal_damping * std::cos(gamma) * std::cos(gamma);
  Eigen::Matrix2d M, K, C;
  M << kMass, 0, 0, m_r;
  K << 2 * k_c, -2 * k_c, -2 * k_c, 2 * k_c + 2 * k_r;
  C << 2 * c_c, -2 * c_c, -2 * c_c, 2 * c_c + 2 * c_r;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A.topRightCorner(2, 2).setIdentity();
  A.bottomLeftCorner(2, 2) = -M.inverse() * K;
  A.bottomRightCorner(2, 2) = -M.inverse() * C;
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  double f_low = 1e30;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i)
    if (eigenvalues[i].imag() > 0) f_low = std::min(f_low, eigenvalues[i].imag() / (2 * std::numbers::pi));
  // Undamped lower mode shape for the initial displacement.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(K, M);
  const Eigen::Vector2d shape = modes.eigenvectors().col(0) / modes.eigenvectors()(0, 0);
  const double amplitude = 5e-6;
  const int z_w = system.tree().coordinateIndex(system.wheelsets()[0].body, mbs::kTz);
  p.state.x[z_w] += amplitude;
  p.state.x[system.trackStateOffset() + 1] += amplitude * shape[1];  // rail body z (DOFs y, z, roll)

  std::vector<double> crossings;
  const double dt = 2e-5;
  double t_prev = 0, v_prev = 0;
  for (double t = dt; t < 12.0 / f_low; t += dt) {
    p.advanceTo(t);
    const double v = p["/ws/vz"];
    if (t > 2.0 / f_low && (v_prev > 0) != (v > 0)) crossings.push_back(t_prev + dt * v_prev / (v_prev - v));
    t_prev = t, v_prev = v;
  }
  ASSERT_GE(crossings.size(), 10u);
  const double measured = 0.5 * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  EXPECT_NEAR(measured / f_low, 1.0, 2e-3) << "measured " << measured << " Hz, two-mass model " << f_low << " Hz";
  std::printf("inertial: bounce %.3f Hz, two-mass model %.3f Hz (k_c %.4g N/m per wheel)\n", measured, f_low, k_c);
}
