#include "core/wheelrail/elastic_track_run.h"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex::wheelrail {

Eigen::Vector2d shapeTimes(const track::RailPointShape& p, const Eigen::Ref<const Eigen::VectorXd>& q) {
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (int a = 0; a < 4; ++a) {
    if (p.lateral_dofs[a] >= 0) r.x() += p.lateral[a] * q[p.lateral_dofs[a]];
    if (p.vertical_dofs[a] >= 0) r.y() += p.vertical[a] * q[p.vertical_dofs[a]];
  }
  return r;
}

track::RailPointShape slopeShape(const track::ElasticTrack& track, int rail, double x) {
  // The element's shape functions are cubic in x: a difference of 1e-6 of the element length is exact to
  // ~1e-6 relative; taken on the side of x that lies in the same element.
  const double eps = 1e-6 * track.spec().element_length;
  track::RailPointShape a = track.shapeAt(rail, x), b = track.shapeAt(rail, x + eps);
  double step = eps;
  if (b.vertical_dofs != a.vertical_dofs || x + eps > track.length()) {
    b = a;
    a = track.shapeAt(rail, x - eps);
    if (a.vertical_dofs != b.vertical_dofs) return {};  // x on a node at both ends: no slope
  }
  track::RailPointShape d = b;
  for (int k = 0; k < 4; ++k) {
    d.lateral[k] = (b.lateral[k] - a.lateral[k]) / step;
    d.vertical[k] = (b.vertical[k] - a.vertical[k]) / step;
  }
  d.roll = {0, 0};
  return d;
}

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The section's front margin: the setting, but inside the section.
double frontMargin(const track::ElasticTrack& t, const ElasticTrackSettings& s) {
  return std::clamp(s.front_margin, 1e-3 * t.length(), 0.999 * t.length());
}
}  // namespace

ElasticTrackRun::ElasticTrackRun(std::shared_ptr<const track::ElasticTrack> track, const ElasticTrackSettings& settings,
                                 int contacts, const Eigen::VectorXd& q_static)
    : track_(std::move(track)),
      settings_(settings),
      contacts_(contacts),
      newmark_(*track_, settings.step),
      section_(*track_, settings.section_origin, frontMargin(*track_, settings)),
      mirror_(track_->mirrorSymmetry()) {
  const int n = track_->dofs();
  q_ = q_static.size() == n ? q_static : Eigen::VectorXd::Zero(n);
  for (auto* v : {&v_, &a_, &q_free_, &f_, &rhs_, &unit_, &column_}) v->setZero(n);
  X_.setZero(n, 2 * contacts);
  G_.setZero(2 * contacts, 2 * contacts);
  H_.setZero(2 * contacts, 2 * contacts);
  F_n_.setZero(2 * contacts);
  points_.resize(static_cast<size_t>(contacts));
  sampleDeformation(0.0);
}

Eigen::Matrix<double, 6, 1> ElasticTrackRun::railAt(int rail, double s) const {
  const double x = s - section_.origin();
  const auto shape = track_->shapeAt(rail, x);
  const Eigen::Vector2d u = shapeTimes(shape, q_), v = shapeTimes(shape, v_);
  const Eigen::Vector2d slope = shapeTimes(slopeShape(*track_, rail, x), q_);
  Eigen::Matrix<double, 6, 1> r;
  r << u.x(), u.y(), v.x(), v.y(), slope.x(), slope.y();
  return r;
}

void ElasticTrackRun::beginStep(double t_n, const std::vector<double>& s_contact) {
  const auto start = std::chrono::steady_clock::now();
  t_n_ = t_n;
  // Free prediction: the step with the pad nonlinearity (explicit, from q_n) and no contact load.
  f_.setZero();
  track_->addPadNonlinearity(q_, f_);
  newmark_.stepRhs(q_, v_, a_, f_, rhs_);
  newmark_.solve(rhs_, q_free_);
  ++stats_.solves;
  for (int c = 0; c < contacts_; ++c) {
    auto& p = points_[static_cast<size_t>(c)];
    p.s = s_contact[static_cast<size_t>(c)];
    const double x = p.s - section_.origin();
    if (x < 0 || x > track_->length())
      throw NumericalError(t_n, "elastic track",
                           fmt::format("contact point {} at s = {:.3f} m left the track section [{:.3f}, {:.3f}] m "
                                       "(moving_section off, or the section is too short for the vehicle)",
                                       c, p.s, section_.origin(), section_.origin() + track_->length()));
    p.shape = track_->shapeAt(c % 2, x);
    p.u_n = shapeTimes(p.shape, q_);
    p.v_n = shapeTimes(p.shape, v_);
    p.u_free = shapeTimes(p.shape, q_free_);
    p.slope_shape = slopeShape(*track_, c % 2, x);
    p.slope_n = shapeTimes(p.slope_shape, q_);
    p.slope_free = shapeTimes(p.slope_shape, q_free_);
    // The right wheel of a wheelset sits at the left wheel's x: its columns are the mirror images of the
    // left wheel's (S commutes with the mirror map; lateral loads are odd under it, vertical ones even).
    const auto& left = points_[static_cast<size_t>(c - (c % 2))];
    if (c % 2 == 1 && left.s == p.s) {
      for (int k = 0; k < 2; ++k) {
        const double sign = k == 0 ? -1.0 : 1.0;
        const auto from = X_.col(2 * (c - 1) + k);
        auto to = X_.col(2 * c + k);
        for (int i = 0; i < track_->dofs(); ++i)
          to[mirror_.partner[static_cast<size_t>(i)]] = sign * mirror_.sign[static_cast<size_t>(i)] * from[i];
      }
      continue;
    }
    for (int k = 0; k < 2; ++k) {
      unit_.setZero();
      track_->addPointLoad(p.shape, k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, 0.0, unit_);
      newmark_.solve(unit_, column_);
      ++stats_.solves;
      X_.col(2 * c + k) = column_;
    }
  }
  for (int c = 0; c < contacts_; ++c)
    for (int d = 0; d < 2 * contacts_; ++d) {
      const auto& p = points_[static_cast<size_t>(c)];
      const Eigen::Vector2d g = shapeTimes(p.shape, X_.col(d)), slope = shapeTimes(p.slope_shape, X_.col(d));
      G_(2 * c, d) = g.x();
      G_(2 * c + 1, d) = g.y();
      H_(2 * c, d) = slope.x();
      H_(2 * c + 1, d) = slope.y();
    }
  for (int i = 0; i < G_.rows(); ++i)  // symmetric up to round-off
    for (int j = 0; j < i; ++j) G_(i, j) = G_(j, i) = 0.5 * (G_(i, j) + G_(j, i));
  open_ = true;
  stats_.seconds += secondsSince(start);
}

void ElasticTrackRun::finishStep(const Eigen::VectorXd& F) {
  const auto start = std::chrono::steady_clock::now();
  rhs_ = q_free_;
  rhs_.noalias() += X_ * F;
  newmark_.finishStep(rhs_, q_, v_, a_);
  F_n_ = F;
  open_ = false;
  ++stats_.steps;
  const double t = t_n_ + settings_.step;
  if (settings_.moving_section) {
    double s_front = points_.empty() ? section_.origin() : points_.front().s;
    for (const auto& p : points_) s_front = std::max(s_front, p.s);
    if (section_.follow(s_front, q_, v_, a_) > 0) ++stats_.shifts;
  }
  sampleDeformation(t);
  stats_.seconds += secondsSince(start);
}

void ElasticTrackRun::sampleDeformation(double t) {
  if (!(settings_.deformation_interval > 0) || t < next_sample_ - 1e-9 * settings_.step) return;
  samples_.push_back({t, section_.origin(), q_});
  next_sample_ += settings_.deformation_interval *
                  std::max(1.0, std::floor((t - next_sample_) / settings_.deformation_interval) + 1);
}

}  // namespace railflex::wheelrail
