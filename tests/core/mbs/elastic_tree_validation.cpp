// Validation of elastic bodies inside the multibody tree (core/mbs/multibody_tree.cpp, the tree path,
// not the standalone FreeElasticBodyOde): a free-free elastic beam (elastic_test_bodies.h) on a free
// joint, with and without a rigid body hung on a revolute joint at its end interface.
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/mbs/elastic_interface.h"
#include "core/mbs/force_elements/point_to_point.h"
#include "core/mbs/multibody_system.h"
#include "core/mbs/multibody_tree.h"
#include "core/solver/integrator.h"
#include "elastic_test_bodies.h"

using namespace railflex;
using namespace railflex::mbs;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

struct TreeRun {
  const MultibodyTree& tree;
  TreeWorkspace ws = tree.makeWorkspace();
  std::vector<Wrench> wrenches = std::vector<Wrench>(tree.bodyCount());

  void rhs(double t, const Eigen::Ref<const VectorXd>& x, Eigen::Ref<VectorXd> xd) {
    const int n = tree.coordinateCount();
    tree.kinematics(t, x.head(n), x.tail(n), ws);
    xd.head(n) = x.tail(n);
    tree.accelerations(wrenches, ws, xd.tail(n));
  }
  struct Invariants {
    double energy;
    Vector3d p, h;
  };
  Invariants invariants(const VectorXd& x, const ElasticBodyModel& model) {
    VectorXd xd(x.size());
    rhs(0, x, xd);  // fills the elastic mass matrix
    VectorXd q_model(model.dofs());
    for (int i = 0; i < model.dofs(); ++i) q_model[i] = x[ws.elastic[0].coordinates[i]];
    return {tree.kineticEnergy(ws) + model.strainEnergy(q_model), tree.linearMomentum(ws), tree.angularMomentum(ws)};
  }
  std::unique_ptr<solver::Integrator> start(const VectorXd& x0, double end, double rtol) {
    solver::IntegratorSettings s;
    s.method = "cvode_bdf";
    s.rtol = rtol, s.atol = 1e-2 * rtol, s.max_step = 1e-3, s.end_time = end;
    return solver::makeIntegrator(
        static_cast<int>(x0.size()),
        [this](double t, const Eigen::Ref<const VectorXd>& x, Eigen::Ref<VectorXd> xd) { rhs(t, x, xd); }, s, 0.0, x0);
  }
};

mbs::testing::RingBeamSpec beamSpec() {
  mbs::testing::RingBeamSpec spec;
  spec.stations = 9;
  spec.length = 2.0;
  spec.ring_masses = 4;
  spec.ring_radius = 0.1;
  spec.station_mass = 10;
  spec.EI = 2e5;
  spec.GJ = 1e5;
  spec.EA = 1e8;
  spec.modes = 6;
  spec.origin_offset = Vector3d(0, -1.0, 0);  // frame origin at the beam's middle
  return spec;
}

struct Drift {
  double energy = 0, linear = 0, angular = 0;
};

Drift runDrift(TreeRun& run, const ElasticBodyModel& model, const VectorXd& x0, double end, double rtol) {
  const auto i0 = run.invariants(x0, model);
  auto integrator = run.start(x0, end, rtol);
  Drift d;
  VectorXd x;
  while (integrator->time() < end) {
    const double t = integrator->step();
    integrator->interpolate(t, x);
    const auto i = run.invariants(x, model);
    d.energy = std::max(d.energy, std::abs(i.energy - i0.energy) / i0.energy);
    d.linear = std::max(d.linear, (i.p - i0.p).norm() / i0.p.norm());
    d.angular = std::max(d.angular, (i.h - i0.h).norm() / i0.h.norm());
  }
  return d;
}

}  // namespace

// A free elastic body without damping conserves its energy, linear and angular momentum (Lagrange's
// equations of a closed conservative system; Shabana, Dynamics of Multibody Systems, 3rd ed., ch. 5),
// here through the tree (its coordinates appended to the joint coordinates), spinning at 10 rad/s about
// its axis with all modes excited, and again with a 5 kg rigid body hung 0.1 m off the beam's end
// interface on a revolute joint (the child moves with the interface's translation and rotation; the
// joint's reaction bends the beam). Tolerance: the drift is the integrator's and shrinks with its
// tolerance (50x from rtol 1e-8 to 1e-10); at rtol 1e-10 over 1 s measured: energy 1.4e-6 (alone) and
// 1.2e-6 (with the child), linear momentum 2e-9, angular momentum 3e-10; bounds 5e-6 and 1e-7.
TEST(ElasticTreeValidation, FreeElasticBodyInTheTreeConservesEnergyAndMomenta) {
  const auto beam = mbs::testing::makeRingBeam(beamSpec());
  auto model = std::make_shared<const ElasticBodyModel>(beam.data);
  for (bool child : {false, true}) {
    std::vector<RigidBodyParams> bodies = {{"beam", 1, {1, 1, 1}}};
    std::vector<Joint> joints = {Joint::free(0)};
    ElasticTreeBody eb{0, model, {}};
    if (child) {
      std::vector<int> end_nodes;
      for (int j = 0; j < 4; ++j) end_nodes.push_back(8 * 4 + j);  // ring of the last station
      eb.interfaces.push_back(fitInterface(model->data(), end_nodes, "end"));
      bodies.push_back({"box", 5, {0.02, 0.03, 0.04}});
      Joint j = Joint::revolute(1, 0, kRy);
      j.name = "bearing";
      j.p_parent = eb.interfaces[0].point_body;
      j.p_child = Vector3d(0.1, 0, 0.05);
      j.initial_velocity[kRy] = 3.0;
      joints.push_back(j);
    }
    const MultibodyTree tree(bodies, joints, std::vector<ElasticTreeBody>{eb});
    TreeRun run{tree};
    const int n = tree.coordinateCount();
    VectorXd x0 = VectorXd::Zero(2 * n);
    tree.initialState(x0.head(n), x0.tail(n));
    x0.segment<3>(n) = Vector3d(0.3, -0.2, 0.1);
    x0.segment<3>(n + 3) = Vector3d(0.3, 0.2, 10.0);  // yaw, roll, pitch (spin) rates
    const int offset = tree.modalOffset(0);
    for (int i = 0; i < model->modes(); ++i) {
      x0[offset + i] = 0.01 * std::cos(i);
      x0[n + offset + i] = 0.3 * std::sin(2.0 * i + 1);
    }
    const Drift coarse = runDrift(run, *model, x0, 1.0, 1e-8), fine = runDrift(run, *model, x0, 1.0, 1e-10);
    std::printf("tree, %s: drift at rtol 1e-8 / 1e-10: energy %.2e / %.2e, linear %.2e / %.2e, angular %.2e / %.2e\n",
                child ? "with a child on the end interface" : "alone", coarse.energy, fine.energy, coarse.linear,
                fine.linear, coarse.angular, fine.angular);
    EXPECT_LT(fine.energy, 5e-6);
    EXPECT_LT(fine.linear, 1e-7);
    EXPECT_LT(fine.angular, 1e-7);
    EXPECT_LT(fine.energy, 0.2 * coarse.energy);
  }
}

// The first bending frequency of the free-free beam shows in the tree's response: the relative
// deflection of the beam's middle against its ends, sampled for 2 s after an initial modal velocity of
// every mode, has its spectral peak at the analytic Euler-Bernoulli free-free frequency
// f1 = (4.7300)^2 / (2 pi L^2) sqrt(EI / mu) (Blevins, Formulas for Natural Frequency and Mode Shape,
// 1979, table 8-1) of the beam the lumped stations represent: each of the 9 stations carries the mass of
// one element length Le = 0.25 m, so L = 9 Le = 2.25 m and mu = station mass / Le. Tolerance 2 %: the
// 9-station model with ring rotary inertia is 0.6 % low (its own eigenvalue, printed), the peak is read
// to better than 0.1 % (parabolic interpolation of the 8x zero-padded spectrum) and must equal the
// model's eigenvalue to 0.5 %.
TEST(ElasticTreeValidation, FirstBendingFrequencyShowsInTheResponse) {
  const auto spec = beamSpec();
  const auto beam = mbs::testing::makeRingBeam(spec);
  auto model = std::make_shared<const ElasticBodyModel>(beam.data);
  const MultibodyTree tree({{"beam", 1, {1, 1, 1}}}, {Joint::free(0)},
                           std::vector<ElasticTreeBody>{ElasticTreeBody{0, model, {}}});
  TreeRun run{tree};
  const int n = tree.coordinateCount(), offset = tree.modalOffset(0);
  VectorXd x0 = VectorXd::Zero(2 * n);
  for (int i = 0; i < model->modes(); ++i) x0[n + offset + i] = 0.05;  // every mode, the lowest dominates below
  const double dt = 2.5e-4, end = 2.0;
  auto integrator = run.start(x0, end, 1e-9);
  std::vector<double> signal;
  VectorXd x;
  const int mid = 4 * 4, end0 = 0;  // first ring node of the middle and of the first station
  for (double t = dt; t <= end + 1e-12; t += dt) {
    while (integrator->time() < t) integrator->step();
    integrator->interpolate(t, x);
    const VectorXd w = x.segment(offset, model->modes());
    const Vector3d u_mid = model->data().H.middleRows(3 * mid, 3) * w;
    const Vector3d u_end = model->data().H.middleRows(3 * end0, 3) * w;
    signal.push_back((u_mid - u_end).x() + (u_mid - u_end).z());
  }
  // Spectrum by a zero-padded DFT (8x), Hann window; peak below 100 Hz by parabolic interpolation.
  const int N = static_cast<int>(signal.size()), pad = 8 * N;
  const double df = 1.0 / (pad * dt);
  std::vector<double> power(static_cast<size_t>(100.0 / df));
  for (size_t k = 1; k < power.size(); ++k) {
    std::complex<double> s = 0;
    for (int i = 0; i < N; ++i) {
      const double hann = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / (N - 1));
      s += hann * signal[static_cast<size_t>(i)] *
           std::polar(1.0, -2 * std::numbers::pi * static_cast<double>(k) * i / pad);
    }
    power[k] = std::norm(s);
  }
  size_t peak = 1;
  for (size_t k = 2; k + 1 < power.size(); ++k)
    if (power[k] > power[peak]) peak = k;
  const double a = power[peak - 1], b = power[peak], c = power[peak + 1];
  const double f_peak = (static_cast<double>(peak) + 0.5 * (a - c) / (a - 2 * b + c)) * df;
  const double Le = spec.length / (spec.stations - 1), L = spec.stations * Le, mu = spec.station_mass / Le;
  const double f_analytic = 4.7300 * 4.7300 / (2 * std::numbers::pi * L * L) * std::sqrt(spec.EI / mu);
  const double f_model = model->data().omega[0] / (2 * std::numbers::pi);
  std::printf("first bending: response peak %.3f Hz, model eigenvalue %.3f Hz, Euler-Bernoulli %.3f Hz (%.2f %%)\n",
              f_peak, f_model, f_analytic, 100 * (f_peak / f_analytic - 1));
  EXPECT_NEAR(f_peak / f_analytic, 1.0, 0.02);
  EXPECT_NEAR(f_peak / f_model, 1.0, 0.005);
}

// Force elements on an elastic body act at the node nearest to their attachment point (System,
// docs/methods/elastic-body.md 9.2): two linear springs from the ground to points 2 cm off the beam's
// end nodes, no damping, no gravity. The system is conservative, so kinetic + strain + spring energy is
// constant to integrator accuracy (Lagrange, conservative forces). The rule is consistent only if the
// spring sees the node's elastic motion and its force enters the modal equations at that node (force at
// the node, the moment of the 2 cm offset on the frame). Tolerance: integrator accuracy; measured over
// 0.5 s: 3.1e-7 at rtol 1e-8, 6.9e-9 at rtol 1e-10; bound 1e-7 and 5x below the coarse drift.
TEST(ElasticTreeValidation, SpringsOnAnElasticBodyConserveEnergy) {
  const auto beam = mbs::testing::makeRingBeam(beamSpec());
  auto model = std::make_shared<const ElasticBodyModel>(beam.data);
  const double k = 2e5;
  std::vector<ForceElementSlot> slots;
  for (int node : {0, 8 * 4 + 2}) {
    PointToPointParams p;
    p.name = "spring" + std::to_string(node);
    p.a.body = "beam";
    p.a.point_body = model->data().rho_body[static_cast<size_t>(node)] + Vector3d(0.02, 0.0, -0.02);
    p.b.body = kGroundBody;
    p.b.point_body = p.a.point_body + Vector3d(0.1, 0.0, -0.5);
    p.free_length = 0.45;  // preloaded: the springs pull at the start
    p.spring.gradient = k;
    slots.push_back({std::make_shared<const PointToPointElement>(p), 0, -1, 0});
  }
  const MultibodySystem system(MultibodyTree({{"beam", 1, {1, 1, 1}}}, {Joint::free(0)},
                                             std::vector<ElasticTreeBody>{ElasticTreeBody{0, model, {}}}),
                               std::move(slots), 0.0);
  const int n = system.tree().coordinateCount(), offset = system.tree().modalOffset(0);
  Eigen::VectorXd x0 = system.initialState();
  x0.segment<3>(n) = Vector3d(0.05, 0.0, 0.1);
  x0.segment<3>(n + 3) = Vector3d(0.1, 0.2, 2.0);
  for (int i = 0; i < model->modes(); ++i) x0[n + offset + i] = 0.1 * std::cos(i);
  auto ws = system.makeWorkspace();
  auto energy = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd xd(x.size());
    system.derivative(0, x, xd, ws);
    double e = system.tree().kineticEnergy(ws.tree) + model->strainEnergy(ws.tree.elastic[0].q);
    for (const auto& r : ws.elements) e += 0.5 * k * std::pow(r.outputs[PointToPointElement::kElongation], 2);
    return e;
  };
  auto drift = [&](double rtol) {
    solver::IntegratorSettings s;
    s.method = "cvode_bdf";
    s.rtol = rtol, s.atol = 1e-2 * rtol, s.max_step = 1e-3, s.end_time = 0.5;
    auto rhs_ws = system.makeWorkspace();
    auto integrator = solver::makeIntegrator(
        static_cast<int>(x0.size()),
        [&](double t, const Eigen::Ref<const VectorXd>& x, Eigen::Ref<VectorXd> xd) {
          system.derivative(t, x, xd, rhs_ws);
        },
        s, 0.0, x0);
    const double e0 = energy(x0);
    double d = 0;
    VectorXd x;
    while (integrator->time() < 0.5) {
      const double t = integrator->step();
      integrator->interpolate(t, x);
      d = std::max(d, std::abs(energy(x) - e0) / e0);
    }
    return d;
  };
  const double coarse = drift(1e-8), fine = drift(1e-10);
  std::printf("springs on the elastic beam: energy drift %.2e (rtol 1e-8), %.2e (rtol 1e-10)\n", coarse, fine);
  EXPECT_LT(fine, 1e-7);
  EXPECT_LT(fine, 0.2 * coarse);
}
