#include "core/mbs/campbell.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <numeric>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/base/error.h"

namespace railflex::mbs {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

const char* toString(CampbellFrame frame) {
  return frame == CampbellFrame::Fixed ? "fixed" : "rotating";
}

const char* toString(WaveDirection wave) {
  switch (wave) {
    case WaveDirection::Forward:
      return "forward";
    case WaveDirection::Backward:
      return "backward";
    case WaveDirection::Standing:
      break;
  }
  return "standing";
}

CampbellMatrices campbellMatrices(const ElasticBodyModel& model) {
  const ElasticBodyInvariants& I = model.invariants();
  const Eigen::Vector3d a = model.data().spin_axis_body;
  const int nm = model.modes();
  CampbellMatrices m;
  m.M = I.M_ff;
  m.G1.setZero(nm, nm);
  m.Kc = I.M_ff;
  for (int c = 0; c < 3; ++c) {
    const int p = (c + 1) % 3, q = (c + 2) % 3;  // the pair (p, q) named by c, as in elastic_body.h
    // Coriolis: Q_f += 2 sum_c omega_c D_c wdot  ->  G = -2 Omega sum_c a_c D_c on the left-hand side.
    m.G1 -= 2.0 * a[c] * I.D[c];
    // Centrifugal: Q_f -= sum_ab W_ab S_ab w with W = Omega^2 (a a^T - 1)  ->  -Omega^2 K_c on the left.
    m.Kc -= a[c] * a[c] * I.S_diag[c] + a[p] * a[q] * I.S_sym[c];
  }
  m.K0 = model.modalStiffness().asDiagonal();
  m.Kg = model.data().K_geometric_spin.size() > 0 ? model.data().K_geometric_spin : MatrixXd::Zero(nm, nm);
  return m;
}

namespace {

struct Eigenpair {
  double omega = 0;   // Im(lambda) >= 0 [rad/s]
  double growth = 0;  // Re(lambda) [1/s]
  VectorXcd w;        // shape, w^H M w = 1
};

// Rotates the shapes of each cluster of equal frequencies (relative gap below 1e-8: one eigenvalue for the
// solver) to the travelling waves: the generalized eigenvectors of the helicity form J within the cluster
// (for an axisymmetric body the rotation about the axis commutes with M, G and K, so its eigenvectors, the
// pure e^{-+i n theta} waves, span every eigenspace). The combinations take the cluster's mean frequency.
void splitClusters(std::vector<Eigenpair>& pairs, const MatrixXd& M, const MatrixXcd& J) {
  size_t first = 0;
  while (first < pairs.size()) {
    size_t last = first + 1;
    while (last < pairs.size() && pairs[last].growth == 0 && pairs[first].growth == 0 &&
           std::abs(pairs[last].omega - pairs[first].omega) <= 1e-8 * std::max(pairs[last].omega, 1e-300))
      ++last;
    const auto m = static_cast<Eigen::Index>(last - first);
    if (m > 1) {
      MatrixXcd W(M.rows(), m);
      double mean = 0;
      for (Eigen::Index q = 0; q < m; ++q) {
        W.col(q) = pairs[first + static_cast<size_t>(q)].w;
        mean += pairs[first + static_cast<size_t>(q)].omega / static_cast<double>(m);
      }
      const MatrixXcd E = W.adjoint() * M * W;
      const MatrixXcd Jc = W.adjoint() * J * W;
      Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXcd> ges(0.5 * (Jc + Jc.adjoint()), 0.5 * (E + E.adjoint()));
      if (ges.info() == Eigen::Success) {
        const MatrixXcd Wn = W * ges.eigenvectors();
        for (Eigen::Index q = 0; q < m; ++q) {
          auto& p = pairs[first + static_cast<size_t>(q)];
          p.w = Wn.col(q);
          p.omega = mean;
        }
      }
    }
    first = last;
  }
}

void normalize(std::vector<Eigenpair>& pairs, const MatrixXd& M) {
  for (auto& p : pairs) {
    const double n2 = p.w.dot(M * p.w).real();
    if (n2 > 0) p.w /= std::sqrt(n2);
  }
}

// Conservative gyroscopic system with positive definite stiffness (Meirovitch 1974): with x = [w'; w],
//   A x' + B x = 0,  A = [[M, 0], [0, K]] (SPD),  B = [[G, K], [-K, 0]] (skew),
// and z = L_A^T x: z' = T z with T = -L_A^{-1} B L_A^{-T} real skew, so i T is Hermitian: eigenvalues
// lambda = +-i omega exactly imaginary, orthonormal eigenvectors also for repeated frequencies.
bool solveHermitian(const CampbellMatrices& mats, const Eigen::LLT<MatrixXd>& llt_M, double spin,
                    std::vector<Eigenpair>& pairs) {
  const auto nm = mats.M.rows();
  const MatrixXd K = mats.stiffness(spin);
  const Eigen::LLT<MatrixXd> llt_K(K);
  if (llt_K.info() != Eigen::Success || !(K.diagonal().minCoeff() > 0)) return false;
  if ((llt_K.matrixLLT().diagonal().array().square() / K.diagonal().array()).minCoeff() < 1e-12) return false;
  const MatrixXd LK = llt_K.matrixL();
  const MatrixXd LMinvG = llt_M.matrixL().solve(spin * mats.G1);
  const MatrixXd Gh = llt_M.matrixL().solve(LMinvG.transpose()).transpose();  // L_M^-1 G L_M^-T (skew)
  const MatrixXd C = llt_M.matrixL().solve(LK);                               // L_M^-1 L_K
  MatrixXd T = MatrixXd::Zero(2 * nm, 2 * nm);
  T.topLeftCorner(nm, nm) = -0.5 * (Gh - Gh.transpose());
  T.topRightCorner(nm, nm) = -C;
  T.bottomLeftCorner(nm, nm) = C.transpose();
  const MatrixXcd H = std::complex<double>(0, 1) * T.cast<std::complex<double>>();
  const Eigen::SelfAdjointEigenSolver<MatrixXcd> es(H);
  if (es.info() != Eigen::Success) return false;
  // i T v = mu v  ->  T v = -i mu v: the eigenvalues +i omega have mu = -omega < 0, the first nm.
  const MatrixXcd Z = es.eigenvectors().bottomRows(nm).leftCols(nm);  // L_K^T w
  const MatrixXd Wr = llt_K.matrixU().solve(Z.real());
  const MatrixXd Wi = llt_K.matrixU().solve(Z.imag());
  pairs.resize(static_cast<size_t>(nm));
  for (Eigen::Index q = 0; q < nm; ++q) {
    // Ascending omega: mu descending among the negative ones.
    const Eigen::Index col = nm - 1 - q;
    auto& p = pairs[static_cast<size_t>(q)];
    p.omega = -es.eigenvalues()[col];
    p.growth = 0;
    p.w = Wr.col(col).cast<std::complex<double>>() +
          std::complex<double>(0, 1) * Wi.col(col).cast<std::complex<double>>();
  }
  return true;
}

// Any other case (a speed past a divergence of K - Omega^2 K_c): the first-order form of the mass-normalized
// coordinates y = L_M^T w, balanced with s_i = sqrt(|K^_ii|): state [S y; y'], real nonsymmetric eigenproblem.
void solveGeneral(const CampbellMatrices& mats, const Eigen::LLT<MatrixXd>& llt_M, double spin,
                  std::vector<Eigenpair>& pairs) {
  const auto nm = mats.M.rows();
  auto congruence = [&](const MatrixXd& A) {
    const MatrixXd left = llt_M.matrixL().solve(A);
    return MatrixXd(llt_M.matrixL().solve(left.transpose()).transpose());
  };
  const MatrixXd Kh = congruence(mats.stiffness(spin));
  const MatrixXd Gh = congruence(spin * mats.G1);
  VectorXd s = Kh.diagonal().cwiseAbs().cwiseSqrt();
  const double floor = std::max(1e-6 * s.maxCoeff(), 1e-12);
  s = s.cwiseMax(floor);
  MatrixXd A = MatrixXd::Zero(2 * nm, 2 * nm);
  A.topRightCorner(nm, nm) = s.asDiagonal();
  A.bottomLeftCorner(nm, nm) = -Kh * s.cwiseInverse().asDiagonal();
  A.bottomRightCorner(nm, nm) = -Gh;
  const Eigen::EigenSolver<MatrixXd> es(A);
  if (es.info() != Eigen::Success)
    throw NumericalError(0.0, "Campbell diagram", fmt::format("the eigen-solution at {} rad/s did not converge", spin));
  const double scale = s.maxCoeff();
  std::vector<Eigen::Index> oscillating, real;
  for (Eigen::Index k = 0; k < 2 * nm; ++k) {
    const auto l = es.eigenvalues()[k];
    if (l.imag() > 1e-12 * scale)
      oscillating.push_back(k);
    else if (std::abs(l.imag()) <= 1e-12 * scale)
      real.push_back(k);
  }
  std::sort(real.begin(), real.end(),
            [&](auto x, auto y) { return es.eigenvalues()[x].real() > es.eigenvalues()[y].real(); });
  std::vector<Eigen::Index> chosen = oscillating;
  for (auto k : real)
    if (static_cast<Eigen::Index>(chosen.size()) < nm) chosen.push_back(k);
  std::sort(chosen.begin(), chosen.end(),
            [&](auto x, auto y) { return es.eigenvalues()[x].imag() < es.eigenvalues()[y].imag(); });
  chosen.resize(static_cast<size_t>(std::min<Eigen::Index>(nm, static_cast<Eigen::Index>(chosen.size()))));
  const MatrixXcd V = es.eigenvectors();
  const MatrixXd U_real = llt_M.matrixU();
  const MatrixXcd U = U_real.cast<std::complex<double>>();
  pairs.clear();
  for (auto k : chosen) {
    Eigenpair p;
    p.omega = std::max(0.0, es.eigenvalues()[k].imag());
    p.growth = es.eigenvalues()[k].real();
    if (std::abs(p.growth) < 1e-9 * std::max(scale, std::abs(es.eigenvalues()[k]))) p.growth = 0;
    const VectorXcd y = V.col(k).head(nm).cwiseQuotient(s.cast<std::complex<double>>());
    p.w = U.triangularView<Eigen::Upper>().solve(y);
    pairs.push_back(std::move(p));
  }
}

// Minimum-cost assignment of rows to columns (square cost matrix), Kuhn-Munkres with potentials, O(n^3).
std::vector<int> assignment(const MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<size_t>(n) + 1, 0.0), v(static_cast<size_t>(n) + 1, 0.0);
  std::vector<int> p(static_cast<size_t>(n) + 1, 0), way(static_cast<size_t>(n) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<size_t>(n) + 1, inf);
    std::vector<char> used(static_cast<size_t>(n) + 1, 0);
    do {
      used[static_cast<size_t>(j0)] = 1;
      const int i0 = p[static_cast<size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[static_cast<size_t>(j)]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[static_cast<size_t>(i0)] - v[static_cast<size_t>(j)];
        if (cur < minv[static_cast<size_t>(j)]) {
          minv[static_cast<size_t>(j)] = cur;
          way[static_cast<size_t>(j)] = j0;
        }
        if (minv[static_cast<size_t>(j)] < delta) {
          delta = minv[static_cast<size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[static_cast<size_t>(j)]) {
          u[static_cast<size_t>(p[static_cast<size_t>(j)])] += delta;
          v[static_cast<size_t>(j)] -= delta;
        } else {
          minv[static_cast<size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[static_cast<size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<size_t>(j0)];
      p[static_cast<size_t>(j0)] = p[static_cast<size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column_of_row(static_cast<size_t>(n), -1);
  for (int j = 1; j <= n; ++j)
    if (p[static_cast<size_t>(j)] > 0) column_of_row[static_cast<size_t>(p[static_cast<size_t>(j)] - 1)] = j - 1;
  return column_of_row;
}

// One rotating-frame curve while it is followed, in ascending speed order.
struct Track {
  std::vector<double> omega, growth, mac;
  std::vector<ShapeHarmonics> shape;
};

bool standingLike(const ShapeHarmonics& s) {
  return std::abs(s.forward - 0.5) < 0.4;
}

// Groups of tracks whose last shapes are one near-degenerate standing pair (or set): the same order n, not
// travelling waves, frequencies within 1 % of each other. A modal basis that holds one more
// shape of an order's cosine family than of its sine family (a Craig-Bampton set that cuts a pair) splits
// such pairs slightly at rest; their shapes are then standing waves that turn into the travelling waves
// as soon as Coriolis outweighs the split, so a shape matches both travelling waves equally (MAC 1/2).
// Within a group the span is matched (the sum of its members' MAC) and the frequency order decides.
std::vector<int> standingGroups(const std::vector<Track>& tracks, bool labelled) {
  std::vector<int> group(tracks.size());
  std::iota(group.begin(), group.end(), 0);
  if (!labelled) return group;
  std::vector<int> by_omega(tracks.size());
  std::iota(by_omega.begin(), by_omega.end(), 0);
  std::sort(by_omega.begin(), by_omega.end(), [&](int a, int b) {
    return tracks[static_cast<size_t>(a)].omega.back() < tracks[static_cast<size_t>(b)].omega.back();
  });
  for (size_t q = 1; q < by_omega.size(); ++q) {
    const auto& a = tracks[static_cast<size_t>(by_omega[q - 1])];
    const auto& b = tracks[static_cast<size_t>(by_omega[q])];
    const auto& sa = a.shape.back();
    const auto& sb = b.shape.back();
    if (sa.nodal_diameters > 0 && sa.nodal_diameters == sb.nodal_diameters && standingLike(sa) && standingLike(sb) &&
        b.omega.back() - a.omega.back() <= 1e-2 * b.omega.back() && a.growth.back() == 0 && b.growth.back() == 0)
      group[static_cast<size_t>(by_omega[q])] = group[static_cast<size_t>(by_omega[q - 1])];
  }
  return group;
}

}  // namespace

CampbellDiagram campbellDiagram(const ElasticBodyModel& model, const ModalHarmonics* harmonics,
                                const CampbellOptions& options) {
  const int nm = model.modes();
  if (nm == 0) throw InputError("", "/modes", "the body has no elastic modes");
  if (options.speeds.empty()) throw InputError("", "/speeds", "expected at least one spin speed [rad/s]");
  for (size_t k = 0; k < options.speeds.size(); ++k)
    if (!std::isfinite(options.speeds[k]) || options.speeds[k] < 0)
      throw InputError("", fmt::format("/speeds/{}", k),
                       fmt::format("expected a spin speed >= 0 rad/s, got {}", options.speeds[k]));
  const bool labelled = harmonics && harmonics->available && harmonics->modes == nm;
  if (options.frame == CampbellFrame::Fixed && !labelled)
    throw InputError("", "/frame",
                     "the non-rotating frame needs the nodal diameters of the modes, and they are not known: " +
                         (harmonics ? harmonics->note : std::string("no section structure given")));

  CampbellDiagram out;
  out.speeds = options.speeds;
  out.frame = options.frame;
  out.labelled = labelled;
  if (!labelled)
    out.label_note =
        harmonics ? (harmonics->available ? std::string("the harmonics are of another mode count") : harmonics->note)
                  : std::string("no section structure given");

  const CampbellMatrices mats = campbellMatrices(model);
  const Eigen::LLT<MatrixXd> llt_M(mats.M);
  if (llt_M.info() != Eigen::Success) throw InputError("", "/H", "the modal mass matrix is not positive definite");
  const MatrixXcd J = labelled ? helicityForm(*harmonics) : MatrixXcd::Zero(nm, nm);

  std::vector<size_t> order(options.speeds.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return options.speeds[a] < options.speeds[b]; });

  std::vector<Track> tracks(static_cast<size_t>(nm));
  std::vector<Eigenpair> pairs;
  MatrixXcd last(nm, nm);  // each track's shape at the previous speed
  double first_unstable = -1;
  for (size_t step = 0; step < order.size(); ++step) {
    const double spin = options.speeds[order[step]];
    if (!solveHermitian(mats, llt_M, spin, pairs)) {
      solveGeneral(mats, llt_M, spin, pairs);
      if (first_unstable < 0) first_unstable = spin;
    }
    if (labelled) splitClusters(pairs, mats.M, J);
    normalize(pairs, mats.M);
    MatrixXcd W(nm, nm);
    for (int c = 0; c < nm; ++c) W.col(c) = pairs[static_cast<size_t>(c)].w;
    std::vector<int> column(static_cast<size_t>(nm));
    MatrixXd macs = MatrixXd::Ones(nm, nm);  // of track r and shape c, by the group rule
    if (step == 0) {
      std::iota(column.begin(), column.end(), 0);
    } else {
      // MAC of unit-M-norm shapes: |w_prev^H M w_new|^2.
      const MatrixXd single = (last.adjoint() * (mats.M * W)).cwiseAbs2();
      const std::vector<int> group = standingGroups(tracks, labelled);
      MatrixXd grouped = MatrixXd::Zero(nm, nm);
      for (int r = 0; r < nm; ++r) grouped.row(group[static_cast<size_t>(r)]) += single.row(r);
      MatrixXd cost(nm, nm);
      for (int r = 0; r < nm; ++r) {
        macs.row(r) = grouped.row(group[static_cast<size_t>(r)]).cwiseMin(1.0);
        const double prev = std::max(tracks[static_cast<size_t>(r)].omega.back(), 1e-300);
        for (int c = 0; c < nm; ++c) {
          // The MAC decides; the squared frequency change only breaks ties (within a group: keeps the order).
          const double d = (pairs[static_cast<size_t>(c)].omega - prev) / prev;
          cost(r, c) = 1.0 - macs(r, c) + 1e-3 * d * d;
        }
      }
      column = assignment(cost);
    }
    for (int r = 0; r < nm; ++r) {
      auto& t = tracks[static_cast<size_t>(r)];
      const int c = column[static_cast<size_t>(r)];
      const auto& p = pairs[static_cast<size_t>(c)];
      t.mac.push_back(macs(r, c));
      t.omega.push_back(p.omega);
      t.growth.push_back(p.growth);
      t.shape.push_back(labelled ? shapeHarmonics(*harmonics, p.w) : ShapeHarmonics{});
      last.col(r) = p.w;
    }
  }
  if (first_unstable >= 0)
    out.warnings.push_back(fmt::format(
        "from {:.6g} rad/s the stiffness K - Omega^2 K_c{} is not positive definite: divergence (a real eigenvalue, "
        "frequency 0, growth_rate > 0) is possible{}",
        first_unstable, mats.Kg.isZero(0.0) ? "" : " + Omega^2 K_geo",
        mats.Kg.isZero(0.0) ? "; the modal data carry no geometric (centrifugal) stiffening" : ""));

  // Curves in the rotating frame, in the speeds' given order.
  const size_t ns = order.size();
  std::vector<CampbellCurve> rotating(static_cast<size_t>(nm));
  int standing_pairs = 0;
  for (int r = 0; r < nm; ++r) {
    const auto& t = tracks[static_cast<size_t>(r)];
    CampbellCurve& c = rotating[static_cast<size_t>(r)];
    c.frequencies_hz.assign(ns, 0.0);
    c.growth_rate.assign(ns, 0.0);
    c.nodal_diameters_at.assign(ns, -1);
    c.rotating_curve = r;
    c.min_mac = *std::min_element(t.mac.begin(), t.mac.end());
    c.purity = 1;
    std::vector<int> votes;
    // The travelling direction weighted by the speed: at rest a nearly degenerate pair may be standing
    // waves (standingGroups), and the direction only matters in proportion to the speed.
    double forward = 0, forward_weighted = 0, weight = 0, axial = 0, radial = 0, circumferential = 0;
    for (size_t step = 0; step < ns; ++step) {
      const size_t at = order[step];
      c.frequencies_hz[at] = t.omega[step] / (2 * std::numbers::pi);
      c.growth_rate[at] = t.growth[step];
      const ShapeHarmonics& s = t.shape[step];
      c.nodal_diameters_at[at] = s.nodal_diameters;
      c.purity = std::min(c.purity, s.purity);
      votes.push_back(s.nodal_diameters);
      forward += s.forward / static_cast<double>(ns);
      forward_weighted += options.speeds[at] * s.forward;
      weight += options.speeds[at];
      axial += s.axial / static_cast<double>(ns);
      radial += s.radial / static_cast<double>(ns);
      circumferential += s.circumferential / static_cast<double>(ns);
    }
    if (weight > 0) forward = forward_weighted / weight;
    c.rotating_hz = c.frequencies_hz;
    if (!labelled) {
      c.purity = 0;
      continue;
    }
    std::sort(votes.begin(), votes.end());
    int best = votes.front(), best_count = 0;
    for (size_t i = 0; i < votes.size();) {
      size_t j = i;
      while (j < votes.size() && votes[j] == votes[i]) ++j;
      if (static_cast<int>(j - i) > best_count) {
        best_count = static_cast<int>(j - i);
        best = votes[i];
      }
      i = j;
    }
    c.nodal_diameters = best;
    c.forward = forward;
    ShapeHarmonics mean;
    mean.nodal_diameters = best;
    mean.axial = axial;
    mean.radial = radial;
    mean.circumferential = circumferential;
    c.family = modeFamily(mean);
    const bool directed = best > 0 && 2 * best != harmonics->section_count;
    c.wave = !directed       ? WaveDirection::Standing
             : forward > 0.9 ? WaveDirection::Forward
             : forward < 0.1 ? WaveDirection::Backward
                             : WaveDirection::Standing;
    if (directed && c.wave == WaveDirection::Standing) ++standing_pairs;
    if (std::count(votes.begin(), votes.end(), best) != static_cast<long>(votes.size()))
      out.warnings.push_back(
          fmt::format("rotating-frame curve {} changes its nodal diameters along the speeds "
                      "(mostly n = {}): its shape mixes orders",
                      r, best));
  }

  if (options.frame == CampbellFrame::Rotating) {
    out.curves = std::move(rotating);
  } else {
    // Non-rotating frame: the shape Re(w e^{i omega t}) with content e^{i k theta} in body angles is, at the
    // fixed angle theta_f = theta + Omega t, Re(w_k e^{i ((omega - k Omega) t + k theta_f)}): frequency
    // |omega - k Omega|, k = -n forward, +n backward (docs/methods/campbell.md section 3).
    for (const auto& c : rotating) {
      auto shifted = [&](int k, WaveDirection wave, bool from_standing) {
        CampbellCurve f = c;
        f.wave = wave;
        f.from_standing_wave = from_standing;
        for (size_t at = 0; at < ns; ++at)
          f.frequencies_hz[at] = std::abs(c.rotating_hz[at] - k * options.speeds[at] / (2 * std::numbers::pi));
        out.curves.push_back(std::move(f));
      };
      const int n = c.nodal_diameters;
      if (c.wave == WaveDirection::Forward)
        shifted(-n, WaveDirection::Forward, false);
      else if (c.wave == WaveDirection::Backward)
        shifted(n, WaveDirection::Backward, false);
      else if (n > 0 && 2 * n != harmonics->section_count) {
        shifted(-n, WaveDirection::Forward, true);
        shifted(n, WaveDirection::Backward, true);
      } else {
        shifted(0, WaveDirection::Standing, false);
      }
    }
    if (standing_pairs > 0)
      out.warnings.push_back(fmt::format(
          "{} mode(s) with nodal diameters are standing waves in the rotating frame: the modal basis is not "
          "axisymmetric (e.g. a Craig-Bampton set whose fixed-interface mode count ends inside an n-diameter pair, "
          "so the pair's cosine and sine families differ; one mode more or less keeps the pairs whole), or the "
          "body is not; in the fixed frame each shows at both |f_r +- n Omega / 2 pi| (two curves, "
          "from_standing_wave)",
          standing_pairs));
  }
  const size_t lowest = order.front(), highest = order.back();
  // By the frequency at the lowest speed to 1 uHz (the two waves of a pair start together), then at the highest.
  auto key = [&](const CampbellCurve& c) {
    return std::pair(std::round(c.frequencies_hz[lowest] * 1e6), c.frequencies_hz[highest]);
  };
  std::stable_sort(out.curves.begin(), out.curves.end(),
                   [&](const CampbellCurve& a, const CampbellCurve& b) { return key(a) < key(b); });
  return out;
}

}  // namespace railflex::mbs
