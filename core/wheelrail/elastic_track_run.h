#pragma once
// The elastic track (track::ElasticTrack, ~10^3-10^4 DOF) coupled to the multibody system (docs/track.md
// section 9.5). The track is not part of the ODE state: it is advanced by TrackNewmark at a fixed step h in
// lockstep with the vehicle integrator (Park's method at the same fixed step). Per step t_n -> t_{n+1}:
//   1. beginStep: the contact points' section positions x_c at t_{n+1}, their shapes N_c (rows y, z), the
//      free prediction q* = S^-1 rhs(q_n, v_n, a_n, f_pad) (no contact load), the columns X = S^-1 N^T and the
//      rail flexibility G = N S^-1 N^T (2m x 2m for m contact points); the right wheel's columns are the
//      mirror images of the left wheel's, so a wheelset costs 2 solves, the step 1 + m;
//   2. the vehicle step: at every evaluation the rail under the contacts is u = N q* + G F, q' by Newmark's
//      velocity rule, and the contact forces F on the rails solve F = Phi(u(F), u'(F)) by Newton
//      (solveElasticContacts): the wheel-track coupling is implicit, stable at Hertz contact stiffness;
//   3. finishStep: with the converged F at t_{n+1}: q_{n+1} = q* + X F, Newmark's v, a; the moving section
//      follows the foremost contact; the deformation output is sampled.
// One ElasticTrackRun per run (the track model's run state, owned by the engine's State and changed only by
// the periodic update, elastic_track_under_wheels.h); the system is not changed by it.
#include <algorithm>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/track/elastic_track.h"
#include "core/track/moving_section.h"
#include "core/track/track_newmark.h"
#include "core/wheelrail/track_under_wheels.h"

namespace railflex::wheelrail {

struct ElasticTrackSettings {
  double step = 1e-4;               // fixed track (and vehicle) step h [s]
  double section_origin = 0;        // route s of the section start x = 0 at t = 0 [m]
  bool moving_section = true;       // the section follows the vehicle in whole bays
  double front_margin = 3.0;        // foremost contact kept this far from the section's front end [m]
  double deformation_interval = 0;  // output interval of the track deformation [s]; <= 0: none
};

// The rail under one contact point during the open step (track axes: y lateral, z vertical).
struct ElasticContactPoint {
  track::RailPointShape shape;
  double s = 0;                                      // route position at t_{n+1} [m]
  Eigen::Vector2d u_n = Eigen::Vector2d::Zero();     // N q_n
  Eigen::Vector2d v_n = Eigen::Vector2d::Zero();     // N q'_n
  Eigen::Vector2d u_free = Eigen::Vector2d::Zero();  // N q*  (predicted, no contact load)
  // Slope of the rail displacement along x under the point (the moving contact's gap rate gets V times it).
  track::RailPointShape slope_shape;                     // dN/dx
  Eigen::Vector2d slope_n = Eigen::Vector2d::Zero();     // dN/dx q_n
  Eigen::Vector2d slope_free = Eigen::Vector2d::Zero();  // dN/dx q*
};

// The shape of d(rail displacement)/dx at section x (forward difference inside x's element).
track::RailPointShape slopeShape(const track::ElasticTrack& track, int rail, double x);
// (y, z) of a shape applied to q.
Eigen::Vector2d shapeTimes(const track::RailPointShape& p, const Eigen::Ref<const Eigen::VectorXd>& q);

struct TrackDeformationSample {
  double t = 0;       // [s]
  double origin = 0;  // route s of the section start [m]
  Eigen::VectorXd q;  // ElasticTrack DOFs [m, rad]
};

struct ElasticTrackStats {
  long steps = 0;
  long solves = 0;     // forward/back substitutions with the factor of S
  long shifts = 0;     // moving-section shifts
  double seconds = 0;  // wall time in beginStep + finishStep (track predictions, flexibility, updates)
};

class ElasticTrackRun final : public TrackRunState {
 public:
  // `contacts` contact points (2 per wheelset: left, right), track at rest at q_static.
  ElasticTrackRun(std::shared_ptr<const track::ElasticTrack> track, const ElasticTrackSettings& settings, int contacts,
                  const Eigen::VectorXd& q_static);

  const track::ElasticTrack& track() const { return *track_; }
  const ElasticTrackSettings& settings() const { return settings_; }
  double step() const { return settings_.step; }
  int contacts() const { return contacts_; }
  double origin() const { return section_.origin(); }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  const ElasticTrackStats& stats() const { return stats_; }

  bool stepOpen() const { return open_; }
  double stepStart() const { return t_n_; }
  // Opens the step from t_n with the contact points at route positions s_contact (at t_{n+1}), c = 2 i + side.
  // Throws NumericalError when a contact point lies outside the section.
  void beginStep(double t_n, const std::vector<double>& s_contact);
  // Closes the open step with the forces of the wheels on the rails at t_{n+1} (F[2c] = y, F[2c+1] = z).
  void finishStep(const Eigen::VectorXd& F);

  const std::vector<ElasticContactPoint>& points() const { return points_; }
  const Eigen::MatrixXd& flexibility() const { return G_; }       // [m/N]
  const Eigen::MatrixXd& slopeFlexibility() const { return H_; }  // dN/dx S^-1 N^T [1/N]
  const Eigen::VectorXd& forcesAtStart() const { return F_n_; }
  // The forces at the start of the first step (the static contact forces of the initial state).
  void setInitialForces(const Eigen::VectorXd& F) { F_n_ = F; }
  // The rail under a route position from the current q (no step open, e.g. at t = 0):
  // y, z, vy, vz, dy/dx, dz/dx.
  Eigen::Matrix<double, 6, 1> railAt(int rail, double s) const;

  // Deformation samples taken since the last call (in time order).
  std::deque<TrackDeformationSample>& deformationSamples() { return samples_; }

  // Scratch of the periodic update (sized once, reused every step).
  struct UpdateScratch {
    std::vector<double> s_contact;  // per contact point: route s at the end of the step to open [m]
    Eigen::VectorXd forces;         // per contact point: force on the rail, (y, z) [N]
  };
  UpdateScratch& updateScratch() { return update_scratch_; }

 private:
  void sampleDeformation(double t);

  std::shared_ptr<const track::ElasticTrack> track_;
  ElasticTrackSettings settings_;
  int contacts_;
  track::TrackNewmark newmark_;
  track::MovingSection section_;
  track::MirrorSymmetry mirror_;
  Eigen::VectorXd q_, v_, a_, q_free_, f_, rhs_, unit_, column_;
  Eigen::MatrixXd X_, G_, H_;
  Eigen::VectorXd F_n_;
  std::vector<ElasticContactPoint> points_;
  bool open_ = false;
  double t_n_ = 0;
  double next_sample_ = 0;
  std::deque<TrackDeformationSample> samples_;
  UpdateScratch update_scratch_;
  ElasticTrackStats stats_;
};

// Scratch of the contact solve, one per workspace (sized on first use). F is a cache: the last solve's forces,
// the warm start of the next Newton iteration (converged to 1e-11 of the force, so the start leaves only
// the last bits).
struct ElasticContactScratch final : TrackScratch {
  void clearCaches() override { warm = false; }
  bool warm = false;  // F holds the last solve's forces
  Eigen::VectorXd F, a, b, u, v, slope_a, slope, phi, residual, delta, step, F_start;
  Eigen::MatrixXd D, J;  // D: 2m x 2 blocks dPhi_c/du_c; J = I - D G
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  int iterations = 0;  // of the last solve
};

// Solves F = Phi(u(F), u'(F)) over the contact points of the open step at time t:
//   u = (1 - tau) u_n + tau u* + G F - (1 - tau) G F_n,  tau = (t - t_n)/h in [0, 1]  (u = u* + G F at t_{n+1}),
//   u' = (1 - tau) u'_n + tau ((2/h)(u* + G F - u_n) - u'_n)                          (Newmark, gamma = 1/2),
// by Newton's method on (I - D G) dF = -(F - Phi), D the 2 x 2 blocks dPhi_c/du_c (finite differences, the
// velocity following u through u'). The slope of the rail under the contacts, du/dx = (1 - tau) du_n/dx +
// tau du*/dx + H F - (1 - tau) H F_n, enters the contact's gap rate only (its weak dependence on F is left
// out of the Newton matrix). `phi(c, u_c, v_c, slope_c)` returns the force of the wheel on rail point c
// (track axes y, z). Afterwards s.u, s.v, s.slope hold the rail motion and s.F the forces. Returns false if
// Newton did not converge (the last iterate is left in s).
template <class ContactForce>
bool solveElasticContacts(const ElasticTrackRun& run, double t, ElasticContactScratch& s, ContactForce&& phi) {
  const int m = run.contacts(), n = 2 * m;
  const auto& G = run.flexibility();
  const auto& points = run.points();
  const double h = run.step();
  const double tau = std::clamp((t - run.stepStart()) / h, 0.0, 1.0);
  const double kappa = tau * 2.0 / h;
  if (s.F.size() != n) {
    s.F.setZero(n);
    for (auto* v : {&s.a, &s.b, &s.u, &s.v, &s.slope_a, &s.slope, &s.phi, &s.residual, &s.delta, &s.step, &s.F_start})
      v->setZero(n);
    s.D.setZero(n, 2);
    s.J.setZero(n, n);
    s.lu = Eigen::PartialPivLU<Eigen::MatrixXd>(n);
  }
  if (!s.warm) {
    s.F = run.forcesAtStart();
    s.warm = true;
  }
  for (int c = 0; c < m; ++c) {
    const auto& p = points[c];
    s.a.segment<2>(2 * c) = (1 - tau) * p.u_n + tau * p.u_free;
    s.b.segment<2>(2 * c) = (1 - tau) * p.v_n + tau * ((2.0 / h) * (p.u_free - p.u_n) - p.v_n);
    s.slope_a.segment<2>(2 * c) = (1 - tau) * p.slope_n + tau * p.slope_free;
  }
  const auto& H = run.slopeFlexibility();
  s.delta.noalias() = H * run.forcesAtStart();
  s.slope_a -= (1 - tau) * s.delta;
  s.delta.noalias() = G * run.forcesAtStart();
  s.a -= (1 - tau) * s.delta;
  constexpr double kProbe = 1e-9;  // [m], against a static approach of ~5e-5 m
  // The rail motion and the residual F - Phi at the forces s.F; returns the residual's largest entry.
  auto evaluate = [&] {
    s.delta.noalias() = G * s.F;  // G F
    s.u = s.a + s.delta;
    s.v = s.b + kappa * s.delta;
    s.slope.noalias() = H * s.F;
    s.slope += s.slope_a;
    for (int c = 0; c < m; ++c)
      s.phi.segment<2>(2 * c) = phi(c, Eigen::Vector2d(s.u.segment<2>(2 * c)), Eigen::Vector2d(s.v.segment<2>(2 * c)),
                                    Eigen::Vector2d(s.slope.segment<2>(2 * c)));
    s.residual = s.F - s.phi;
    return s.residual.cwiseAbs().maxCoeff();
  };
  double residual = evaluate();
  double scale = std::max(1.0, s.phi.cwiseAbs().maxCoeff());
  double previous = std::numeric_limits<double>::infinity();
  for (s.iterations = 0; s.iterations < 30; ++s.iterations) {
    if (residual <= 1e-11 * scale) return true;
    // Near a kink the finite-difference D no longer gives a good direction and the residual stalls at a
    // floor of ~1e-9 of the force: accept it there (the forces are then good to micronewtons).
    if (residual <= 1e-8 * scale && residual > 0.5 * previous) return true;
    previous = residual;
    for (int c = 0; c < m; ++c)
      for (int k = 0; k < 2; ++k) {
        Eigen::Vector2d u = s.u.segment<2>(2 * c), v = s.v.segment<2>(2 * c);
        u[k] += kProbe, v[k] += kappa * kProbe;
        s.D.block<2, 1>(2 * c, k) =
            (phi(c, u, v, Eigen::Vector2d(s.slope.segment<2>(2 * c))) - s.phi.segment<2>(2 * c)) / kProbe;
      }
    // J = I - D G, block row by block row (no temporaries).
    for (int c = 0; c < m; ++c) s.J.middleRows<2>(2 * c).noalias() = s.D.middleRows<2>(2 * c) * G.middleRows<2>(2 * c);
    s.J *= -1.0;
    s.J.diagonal().array() += 1.0;
    s.lu.compute(s.J);
    s.step.noalias() = s.lu.solve(s.residual);
    // Backtracking: the contact force is only piecewise smooth (FASTSIM's slip cells, the Kik-Piotrowski
    // strips entering the patch, Kalker's creepage-weighted flexibility), and a full Newton step across a
    // kink can cycle between two iterates; halve the step until the residual falls.
    s.F_start = s.F;
    double alpha = 1.0;
    for (int halving = 0;; ++halving) {
      s.F = s.F_start - alpha * s.step;
      const double trial = evaluate();
      if (trial < (1.0 - 1e-4 * alpha) * residual || halving == 10) {
        residual = trial;
        break;
      }
      alpha *= 0.5;
    }
    scale = std::max(1.0, s.phi.cwiseAbs().maxCoeff());
  }
  return residual <= 1e-6 * scale;
}

}  // namespace railflex::wheelrail
