#include "core/mbs/modal_harmonics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>
#include <numbers>
#include <unordered_map>

#include <fftw3.h>
#include <fmt/format.h>
#include <Eigen/Geometry>

#include "core/base/fftw_planner.h"

namespace railflex::mbs {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// A batch of real FFTs of length N over 3 nm columns (one ring: components x modes), planned once.
class RingTransform {
 public:
  RingTransform(int n, int columns) : n_(n), columns_(columns), half_(n / 2 + 1) {
    in_ = fftw_alloc_real(static_cast<size_t>(n) * static_cast<size_t>(columns));
    out_ = fftw_alloc_complex(static_cast<size_t>(half_) * static_cast<size_t>(columns));
    const std::lock_guard lock(fftwPlannerMutex());
    plan_ = fftw_plan_many_dft_r2c(1, &n_, columns_, in_, nullptr, 1, n_, out_, nullptr, 1, half_, FFTW_ESTIMATE);
  }
  ~RingTransform() {
    {
      const std::lock_guard lock(fftwPlannerMutex());
      fftw_destroy_plan(plan_);
    }
    fftw_free(in_);
    fftw_free(out_);
  }
  RingTransform(const RingTransform&) = delete;
  RingTransform& operator=(const RingTransform&) = delete;

  double& in(int column, int j) { return in_[static_cast<size_t>(column) * static_cast<size_t>(n_) + j]; }
  void run() { fftw_execute(plan_); }
  // sum_j in_j e^{-2 pi i j k / N}
  std::complex<double> out(int column, int k) const {
    const fftw_complex& c = out_[static_cast<size_t>(column) * static_cast<size_t>(half_) + k];
    return {c[0], c[1]};
  }

 private:
  int n_, columns_, half_;
  double* in_ = nullptr;
  fftw_complex* out_ = nullptr;
  fftw_plan plan_ = nullptr;
};

}  // namespace

ModalHarmonics modalHarmonics(const ElasticBodyData& d, const CircumferentialSections& s) {
  ModalHarmonics out;
  const int nm = static_cast<int>(d.H.cols());
  const int nodes = static_cast<int>(d.rho_body.size());
  out.modes = nm;
  out.section_count = s.count;
  auto fail = [&](std::string why) {
    out.available = false;
    out.note = std::move(why);
    out.orders.clear();
    return out;
  };
  if (nm == 0) return fail("the body has no modes");
  if (s.count < 3 || static_cast<int>(s.section.size()) != nodes || static_cast<int>(s.ring.size()) != nodes)
    return fail("the mesh is not revolved (it has no section structure; meshes revolved by RailFlex have one)");
  // Rings: one node per section.
  std::unordered_map<int, int> ring_of_plane;
  std::vector<std::vector<int>> rings;
  for (int k = 0; k < nodes; ++k) {
    const int j = s.section[static_cast<size_t>(k)];
    if (j < 0) continue;
    const int p = s.ring[static_cast<size_t>(k)];
    if (j >= s.count || p < 0)
      return fail(fmt::format("node {}: section {} / ring {} outside the section structure", k, j, p));
    const auto [it, added] = ring_of_plane.try_emplace(p, static_cast<int>(rings.size()));
    if (added) rings.emplace_back(static_cast<size_t>(s.count), -1);
    auto& slot = rings[static_cast<size_t>(it->second)][static_cast<size_t>(j)];
    if (slot >= 0) return fail(fmt::format("nodes {} and {} are both ring {} at section {}", slot, k, p, j));
    slot = k;
  }
  if (rings.empty()) return fail("no node off the axis");
  for (const auto& [plane, r] : ring_of_plane)
    for (int j = 0; j < s.count; ++j)
      if (rings[static_cast<size_t>(r)][static_cast<size_t>(j)] < 0)
        return fail(
            fmt::format("ring {} has no node at section {}: the sections do not close the full turn", plane, j));

  // Cylindrical frames and the sense of the section numbering about the spin axis.
  const Vector3d a = d.spin_axis_body.normalized();
  const double step = 2 * std::numbers::pi / s.count;
  int sense = 0;
  std::vector<Matrix3d> frame(static_cast<size_t>(nodes), Matrix3d::Zero());  // rows: axial, radial, circumferential
  double ring_mass = 0;
  std::vector<double> mean_mass(rings.size(), 0.0);
  for (size_t r = 0; r < rings.size(); ++r) {
    const auto& ring = rings[r];
    const Vector3d p0 = d.rho_body[static_cast<size_t>(ring[0])];
    const Vector3d e0 = p0 - p0.dot(a) * a;
    const double r0 = e0.norm();
    if (!(r0 > 0)) return fail(fmt::format("node {} of ring {} lies on the spin axis", ring[0], r));
    const Vector3d er0 = e0 / r0, et0 = a.cross(er0);
    for (int j = 0; j < s.count; ++j) {
      const int k = ring[static_cast<size_t>(j)];
      const Vector3d p = d.rho_body[static_cast<size_t>(k)];
      const Vector3d perp = p - p.dot(a) * a;
      const double rk = perp.norm();
      const double angle = std::atan2(perp.dot(et0), perp.dot(er0));
      if (j == 1 && sense == 0) sense = angle > 0 ? 1 : -1;
      const double expected = std::remainder(sense * j * step, 2 * std::numbers::pi);
      if (std::abs(rk - r0) > 1e-6 * r0 ||
          (j > 0 && std::abs(std::remainder(angle - expected, 2 * std::numbers::pi)) > 1e-6))
        return fail(fmt::format(
            "node {} (ring of node {}, section {}) is not at the section's angle about the spin axis through the "
            "body origin: the mesh is not revolved about that axis",
            k, ring[0], j));
      const Vector3d er = perp / rk;
      frame[static_cast<size_t>(k)].row(0) = a.transpose();
      frame[static_cast<size_t>(k)].row(1) = er.transpose();
      frame[static_cast<size_t>(k)].row(2) = a.cross(er).transpose();
      mean_mass[r] += d.node_mass[k] / s.count;
    }
    ring_mass += mean_mass[r] * s.count;
  }
  out.rings = static_cast<int>(rings.size());
  out.ring_mass_fraction = ring_mass / d.node_mass.sum();

  // Coefficient of e^{+i k theta} (theta_j = sense j step): c_k = 1/N sum_j u_j e^{-i k sense j step}.
  const int N = s.count, half = N / 2 + 1, columns = 3 * nm;
  RingTransform fft(N, columns);
  auto transformRing = [&](size_t r) {
    const auto& ring = rings[r];
    for (int j = 0; j < N; ++j) {
      const int k = ring[static_cast<size_t>(j)];
      const Eigen::Matrix<double, 3, Eigen::Dynamic> U = frame[static_cast<size_t>(k)] * d.H.middleRows(3 * k, 3);
      for (int c = 0; c < 3; ++c)
        for (int i = 0; i < nm; ++i) fft.in(c * nm + i, j) = U(c, i);
    }
    fft.run();
  };
  auto coefficient = [&](int c, int i, int k) {
    const std::complex<double> z = fft.out(c * nm + i, k) / static_cast<double>(N);
    return sense > 0 ? z : std::conj(z);
  };
  // Pass 1: energy of every mode in every order (weight m N |c_k|^2, both signs of k).
  Eigen::MatrixXd energy = Eigen::MatrixXd::Zero(half, nm);
  for (size_t r = 0; r < rings.size(); ++r) {
    transformRing(r);
    const double w = mean_mass[r] * N;
    for (int k = 0; k < half; ++k) {
      const double both = (k == 0 || 2 * k == N) ? 1.0 : 2.0;
      for (int i = 0; i < nm; ++i)
        for (int c = 0; c < 3; ++c) energy(k, i) += both * w * std::norm(coefficient(c, i, k));
    }
  }
  const Eigen::RowVectorXd mode_energy = energy.colwise().sum();
  for (int k = 0; k < half; ++k) {
    HarmonicOrder order;
    order.n = k;
    for (int i = 0; i < nm; ++i)
      if (mode_energy[i] > 0 && energy(k, i) >= 1e-8 * mode_energy[i]) order.modes.push_back(i);
    if (order.modes.empty()) continue;
    const auto m = static_cast<Eigen::Index>(order.modes.size());
    for (auto& X : order.X) X.setZero(m, m);
    out.orders.push_back(std::move(order));
  }
  // Pass 2: the forms over each order's modes.
  Eigen::VectorXcd v;
  for (size_t r = 0; r < rings.size(); ++r) {
    transformRing(r);
    const double w = mean_mass[r] * N;
    for (auto& order : out.orders) {
      const auto m = static_cast<Eigen::Index>(order.modes.size());
      v.resize(m);
      for (int c = 0; c < 3; ++c) {
        for (Eigen::Index q = 0; q < m; ++q) v[q] = coefficient(c, order.modes[static_cast<size_t>(q)], order.n);
        order.X[c].noalias() += w * v.conjugate() * v.transpose();
      }
    }
  }
  for (auto& order : out.orders) {
    for (auto& X : order.X) X = 0.5 * (X + X.adjoint()).eval();  // exactly Hermitian
    order.X_total = order.X[0] + order.X[1] + order.X[2];
  }
  out.available = true;
  return out;
}

namespace {

bool hasDirection(const ModalHarmonics& h, int n) {
  return n > 0 && 2 * n != h.section_count;
}

Eigen::VectorXcd gather(const std::vector<int>& modes, const Eigen::Ref<const Eigen::VectorXcd>& w) {
  Eigen::VectorXcd ws(static_cast<Eigen::Index>(modes.size()));
  for (size_t q = 0; q < modes.size(); ++q) ws[static_cast<Eigen::Index>(q)] = w[modes[q]];
  return ws;
}

}  // namespace

ShapeHarmonics shapeHarmonics(const ModalHarmonics& h, const Eigen::Ref<const Eigen::VectorXcd>& w) {
  ShapeHarmonics out;
  if (!h.available || w.size() != h.modes) return out;
  double total = 0, best = -1;
  const HarmonicOrder* chosen = nullptr;
  Eigen::VectorXcd chosen_ws;
  for (const auto& order : h.orders) {
    const Eigen::VectorXcd ws = gather(order.modes, w);
    const Eigen::VectorXcd Xw = order.X_total * ws;
    double e = ws.dot(Xw).real();                                                      // e^{+i n theta}: w^H X w
    if (hasDirection(h, order.n)) e += ws.dot(order.X_total.conjugate() * ws).real();  // e^{-i n theta}
    total += e;
    if (e > best) {
      best = e;
      chosen = &order;
      chosen_ws = ws;
    }
  }
  if (!chosen || !(total > 0)) return out;
  out.nodal_diameters = chosen->n;
  out.purity = best / total;
  const bool directed = hasDirection(h, chosen->n);
  double comp[3], forward = 0, all = 0;
  for (int c = 0; c < 3; ++c) {
    const double backward_c = chosen_ws.dot(chosen->X[c] * chosen_ws).real();
    const double forward_c = directed ? chosen_ws.dot(chosen->X[c].conjugate() * chosen_ws).real() : 0.0;
    comp[c] = backward_c + forward_c;
    forward += forward_c;
    all += comp[c];
  }
  if (all > 0) {
    out.axial = comp[0] / all;
    out.radial = comp[1] / all;
    out.circumferential = comp[2] / all;
    out.forward = directed ? forward / all : 0.5;
  }
  return out;
}

Eigen::MatrixXcd helicityForm(const ModalHarmonics& h) {
  Eigen::MatrixXcd J = Eigen::MatrixXcd::Zero(h.modes, h.modes);
  if (!h.available) return J;
  for (const auto& order : h.orders) {
    if (!hasDirection(h, order.n)) continue;
    const Eigen::MatrixXcd part = static_cast<double>(order.n) * (order.X_total.conjugate() - order.X_total);
    for (size_t p = 0; p < order.modes.size(); ++p)
      for (size_t q = 0; q < order.modes.size(); ++q)
        J(order.modes[p], order.modes[q]) += part(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(q));
  }
  return J;
}

std::string modeFamily(const ShapeHarmonics& s) {
  if (s.nodal_diameters < 0) return "unknown";
  if (s.nodal_diameters == 0) {
    if (s.circumferential >= s.axial && s.circumferential >= s.radial) return "torsional";
    return s.axial >= s.radial ? "axial" : "radial";
  }
  if (s.nodal_diameters == 1) return "bending";
  return s.axial >= 0.5 ? "axial" : "radial";
}

}  // namespace railflex::mbs
