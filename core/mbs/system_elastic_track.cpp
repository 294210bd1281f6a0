// The System's side of the elastic track coupling (elastic_track_coupling.h, docs/track.md 9.5): the wheels'
// contact forces on the rails in, the rail motion under the contact points out.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/base/error.h"
#include "core/mbs/system.h"

namespace railflex::mbs {

std::shared_ptr<ElasticTrackRun> System::makeElasticTrackRun() const {
  if (!hasElasticTrack()) return nullptr;
  return std::make_shared<ElasticTrackRun>(track_.elastic, track_.elastic_settings,
                                           2 * static_cast<int>(wheelsets_.size()), track_.initial_q);
}

void System::elasticContactPositions(const SystemWorkspace& ws, double h, std::vector<double>& s_contact) const {
  s_contact.resize(2 * wheelsets_.size());
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const double rate = ws.elastic_scratch.s_rate.size() > i ? ws.elastic_scratch.s_rate[i] : wheelsets_[i].speed;
    s_contact[2 * i] = s_contact[2 * i + 1] = ws.frames[i].s + h * rate;
  }
}

void System::elasticContactForces(const SystemWorkspace& ws, Eigen::VectorXd& F) const {
  F.resize(static_cast<Eigen::Index>(4 * wheelsets_.size()));
  for (size_t i = 0; i < wheelsets_.size(); ++i)
    for (int r = 0; r < 2; ++r) {
      F[static_cast<Eigen::Index>(4 * i + 2 * r)] = ws.rails[i][r].force_local.y();
      F[static_cast<Eigen::Index>(4 * i + 2 * r + 1)] = ws.rails[i][r].force_local.z();
    }
}

void System::elasticTrackContacts(double t, SystemWorkspace& ws) const {
  auto& scratch = ws.elastic_scratch;
  scratch.s_rate.resize(wheelsets_.size());
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    const auto& k = ws.tree.bodies[w.body];
    const double guess = ws.frames_valid ? ws.frames[i].s : w.s0 + w.speed * t;
    ws.frames[i] = trackFrame(project(k.r_track, guess));
    const auto& f = ws.frames[i];
    const Eigen::Vector2d tangent(std::cos(f.heading), std::sin(f.heading)), normal(-tangent.y(), tangent.x());
    const double lateral = (k.r_track.head<2>() - f.origin.head<2>()).dot(normal);
    scratch.s_rate[i] = k.v_track.head<2>().dot(tangent) / std::max(1.0 - f.curvature * lateral, 0.1);
  }
  ws.frames_valid = true;
  // Force of wheel c (= 2 i + side) on its rail for the rail motion (u, v) under it, track axes (y, z).
  auto railForce = [&](int c, const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& slope) {
    const size_t i = static_cast<size_t>(c / 2);
    const Side side = static_cast<Side>(c % 2);
    const auto& w = wheelsets_[i];
    RailPointState rail;
    rail.y = u.x(), rail.z = u.y(), rail.vy = v.x(), rail.vz = v.y();
    rail.dy_ds = slope.x(), rail.dz_ds = slope.y();
    Wrench unused;
    const auto contact = wheelContact(i, side, ws.tree.bodies[w.body],
                                      railUnderWheel(ws.frames[i], w, side, scratch.s_rate[i], rail), ws, unused);
    return Eigen::Vector2d(-contact.force_track.y(), -contact.force_track.z());
  };
  const auto& run = ws.elastic_run;
  const bool coupled = run && run->stepOpen();
  if (coupled && !solveElasticContacts(*run, t, scratch, railForce))
    throw NumericalError(t, "elastic track",
                         fmt::format("the wheel-rail forces on the elastic track do not converge in {} Newton "
                                     "iterations (use a smaller time_step)",
                                     scratch.iterations));
  for (size_t i = 0; i < wheelsets_.size(); ++i) {
    const auto& w = wheelsets_[i];
    for (Side side : {Side::Left, Side::Right}) {
      const int r = static_cast<int>(side);
      const int c = static_cast<int>(2 * i) + r;
      auto& rail = ws.rails[i][r];
      rail = RailPointState{};
      if (coupled) {
        rail.y = scratch.u[2 * c], rail.z = scratch.u[2 * c + 1];
        rail.vy = scratch.v[2 * c], rail.vz = scratch.v[2 * c + 1];
        rail.dy_ds = scratch.slope[2 * c], rail.dz_ds = scratch.slope[2 * c + 1];
      } else {
        // Between steps or without a run: the rails as the track state (or the static deflection) has them.
        Eigen::Matrix<double, 6, 1> m = Eigen::Matrix<double, 6, 1>::Zero();
        if (run) {
          m = run->railAt(r, ws.frames[i].s);
        } else {
          const double x = ws.frames[i].s - track_.elastic_settings.section_origin;
          if (x >= 0 && x <= track_.elastic->length()) {
            const auto motion = track::railMotion(track_.elastic->shapeAt(r, x), track_.initial_q,
                                                  Eigen::VectorXd::Zero(track_.initial_q.size()));
            const Eigen::Vector2d slope = shapeTimes(slopeShape(*track_.elastic, r, x), track_.initial_q);
            m << motion.y, motion.z, 0, 0, slope.x(), slope.y();
          }
        }
        rail.y = m[0], rail.z = m[1], rail.vy = m[2], rail.vz = m[3], rail.dy_ds = m[4], rail.dz_ds = m[5];
      }
      ws.contacts[i][r] =
          wheelContact(i, side, ws.tree.bodies[w.body], railUnderWheel(ws.frames[i], w, side, scratch.s_rate[i], rail),
                       ws, ws.wrenches[w.body]);
      rail.force_local = -ws.contacts[i][r].force_track;
    }
  }
}

}  // namespace railflex::mbs
