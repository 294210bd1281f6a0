// Peer benchmark of issue 5: a free, spinning, vibrating elastic shaft in the floating frame of reference,
// RailFlex (core/mbs/elastic_body, Park's method at a fixed step) against Exudyn (ObjectFFRFreducedOrder,
// generalized-alpha at the same step) on the same FE model and the same modes.
//
// This program builds the shaft (steel bar 0.12 x 1.6 x 0.12 m, hex8i, lumped mass, the first N elastic
// free-free modes), writes the FE data Exudyn needs into OUTDIR, integrates a tight reference (CVODE BDF,
// rtol 1e-11) and the fixed-step Park run, and writes both modal trajectories and the Park wall time.
// bench/exudyn/compare_ffrf_shaft.py runs this program and Exudyn side by side and prints the ratio.
//   build/bin/bench_ffrf_shaft OUTDIR [--step H] [--end T] [--modes N] [--spin RAD/S]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/os.h>

#include "core/fe/assembly.h"
#include "core/fe/box_mesh.h"
#include "core/fe/eigen_solver.h"
#include "core/mbs/elastic_body.h"
#include "core/mbs/free_elastic_body_ode.h"
#include "core/solver/integrator.h"
#include "core/solver/park_integrator.h"

namespace {

using namespace railflex;

struct Options {
  std::filesystem::path out_dir;
  double step = 5e-5;             // [s]
  double end = 0.2;               // [s]
  int modes = 12;                 // elastic modes
  double spin = 100.0;            // spin rate about the shaft axis [rad/s]
  double output_interval = 1e-3;  // [s]
};

struct Shaft {
  fe::Mesh mesh;
  fe::SparseMatrix K;
  Eigen::VectorXd node_mass;
  mbs::ElasticBodyData body;
};

Shaft buildShaft(int modes) {
  Shaft s;
  const fe::IsotropicMaterial steel{2.1e11, 0.3, 7850};
  s.mesh = fe::boxMesh(0.12, 1.6, 0.12, 3, 20, 3);  // axis along body y, as a wheelset axle
  fe::AssemblyOptions options;
  options.mass = fe::MassType::Lumped;
  const auto system = fe::assemble(s.mesh, steel, options);
  s.K = system.K;
  s.node_mass = fe::lumpedNodalMasses(s.mesh, steel.rho);
  // Mass matrix of exactly these lumped masses, so both codes see the same M.
  std::vector<Eigen::Triplet<double>> diagonal;
  for (int k = 0; k < s.mesh.nodeCount(); ++k)
    for (int d = 0; d < 3; ++d) diagonal.emplace_back(3 * k + d, 3 * k + d, s.node_mass[k]);
  fe::SparseMatrix M(s.mesh.dofCount(), s.mesh.dofCount());
  M.setFromTriplets(diagonal.begin(), diagonal.end());

  fe::EigenOptions eigen;
  eigen.modes = 6 + modes;
  const auto result = fe::solveEigen(s.K, M, eigen);
  if (result.rigid_modes != 6)
    throw std::runtime_error(fmt::format("expected 6 rigid modes, found {}", result.rigid_modes));

  const double mass = s.node_mass.sum();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int k = 0; k < s.mesh.nodeCount(); ++k) centre += s.node_mass[k] * s.mesh.nodes[k];
  centre /= mass;
  for (auto& p : s.mesh.nodes) p -= centre;  // body frame at the centre of mass

  s.body.rho_body = s.mesh.nodes;
  s.body.node_mass = s.node_mass;
  s.body.H = result.modes.middleCols(6, modes);
  s.body.omega = result.eigenvalues.segment(6, modes).cwiseSqrt();
  s.body.damping_ratio = Eigen::VectorXd::Zero(modes);
  return s;
}

void writeShaft(const Shaft& s, const std::filesystem::path& dir) {
  auto nodes = fmt::output_file((dir / "shaft_nodes.txt").string());
  for (const auto& p : s.mesh.nodes) nodes.print("{:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
  auto mass = fmt::output_file((dir / "shaft_mass.txt").string());
  for (int k = 0; k < s.node_mass.size(); ++k) mass.print("{:.17g}\n", s.node_mass[k]);
  auto stiffness = fmt::output_file((dir / "shaft_K.txt").string());
  for (int c = 0; c < s.K.outerSize(); ++c)
    for (fe::SparseMatrix::InnerIterator it(s.K, c); it; ++it)
      stiffness.print("{} {} {:.17g}\n", it.row(), it.col(), it.value());
  auto modes = fmt::output_file((dir / "shaft_modes.txt").string());
  for (int r = 0; r < s.body.H.rows(); ++r) {
    for (int c = 0; c < s.body.H.cols(); ++c) modes.print("{:.17g} ", s.body.H(r, c));
    modes.print("\n");
  }
  auto omega = fmt::output_file((dir / "shaft_frequencies.txt").string());
  for (int i = 0; i < s.body.omega.size(); ++i) omega.print("{:.17g}\n", s.body.omega[i] / (2 * M_PI));
}

// Initial state: spin about the body y axis and the first four modes set vibrating with about 1 mm of
// peak nodal displacement each.
Eigen::VectorXd initialState(const mbs::ElasticBodyData& body, double spin) {
  const int nm = static_cast<int>(body.H.cols());
  const int n = 6 + nm;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
  x[n + 5] = spin;  // pitch rate: rotation about body y (the last Cardan rotation)
  for (int i = 0; i < std::min(4, nm); ++i) x[n + 6 + i] = body.omega[i] * 1e-3 / body.H.col(i).cwiseAbs().maxCoeff();
  return x;
}

struct Trajectory {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> w;
  double wall_seconds = 0;
  solver::SolverStats stats;
};

Trajectory integrate(const mbs::ElasticBodyModel& model, const Eigen::VectorXd& x0, const Options& o, bool reference) {
  mbs::FreeElasticBodyOde ode(model);
  auto rhs = [&ode](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xd) {
    ode.rhs(x, xd);
  };
  solver::IntegratorSettings settings;
  settings.end_time = o.end;
  std::unique_ptr<solver::Integrator> integrator;
  if (reference) {
    settings.method = "cvode_bdf";
    settings.rtol = 1e-11;
    settings.atol = 1e-14;
    settings.max_step = o.step;
    integrator = solver::makeIntegrator(ode.states(), rhs, settings, 0.0, x0);
  } else {
    settings.max_step = o.step;
    solver::ParkOptions park;
    park.fixed_step = true;
    integrator = solver::makeParkIntegrator(ode.states(), rhs, settings, 0.0, x0, park);
  }
  Trajectory tr;
  const int n = model.dofs();
  Eigen::VectorXd x(ode.states());
  const int samples = static_cast<int>(std::lround(o.end / o.output_interval));
  tr.t.reserve(samples + 1);
  tr.w.reserve(samples + 1);
  tr.t.push_back(0);
  tr.w.push_back(x0.segment(6, n - 6));
  const auto start = std::chrono::steady_clock::now();
  int next = 1;
  while (next <= samples) {
    const double t_reached = integrator->step();
    while (next <= samples && next * o.output_interval <= t_reached + 1e-12) {
      const double t = std::min(next * o.output_interval, t_reached);
      integrator->interpolate(t, x);
      tr.t.push_back(t);
      tr.w.push_back(x.segment(6, n - 6));
      ++next;
    }
  }
  tr.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tr.stats = integrator->stats();
  return tr;
}

void writeTrajectory(const Trajectory& tr, const std::filesystem::path& file) {
  auto out = fmt::output_file(file.string());
  for (size_t j = 0; j < tr.t.size(); ++j) {
    out.print("{:.17g}", tr.t[j]);
    for (int i = 0; i < tr.w[j].size(); ++i) out.print(" {:.17g}", tr.w[j][i]);
    out.print("\n");
  }
}

int usage() {
  std::fprintf(stderr, "usage: bench_ffrf_shaft OUTDIR [--step H] [--end T] [--modes N] [--spin RAD/S]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  Options o;
  o.out_dir = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const double value = std::atof(argv[i + 1]);
    if (key == "--step")
      o.step = value;
    else if (key == "--end")
      o.end = value;
    else if (key == "--modes")
      o.modes = static_cast<int>(value);
    else if (key == "--spin")
      o.spin = value;
    else
      return usage();
  }
  if (!(o.step > 0) || !(o.end > o.step) || o.modes < 1 || o.modes > 60 || !std::isfinite(o.spin)) {
    std::fprintf(stderr, "bench_ffrf_shaft: need --step > 0, --end > step, 1 <= --modes <= 60, a finite --spin\n");
    return 2;
  }
  std::filesystem::create_directories(o.out_dir);
  const Shaft shaft = buildShaft(o.modes);
  writeShaft(shaft, o.out_dir);
  const mbs::ElasticBodyModel model(shaft.body);
  const Eigen::VectorXd x0 = initialState(shaft.body, o.spin);
  auto init = fmt::output_file((o.out_dir / "initial_modal_velocity.txt").string());
  for (int i = 0; i < o.modes; ++i) init.print("{:.17g}\n", x0[model.dofs() + 6 + i]);
  init.close();

  const Trajectory reference = integrate(model, x0, o, true);
  writeTrajectory(reference, o.out_dir / "reference.txt");
  // Best of three: the machine is shared, the minimum is the least disturbed run.
  Trajectory park;
  for (int run = 0; run < 3; ++run) {
    Trajectory candidate = integrate(model, x0, o, false);
    if (run == 0 || candidate.wall_seconds < park.wall_seconds) park = std::move(candidate);
  }
  writeTrajectory(park, o.out_dir / "railflex_park.txt");
  auto summary = fmt::output_file((o.out_dir / "railflex.json").string());
  summary.print(
      "{{\"nodes\": {}, \"modes\": {}, \"step\": {}, \"end\": {}, \"spin\": {}, \"wall_seconds\": {}, "
      "\"steps\": {}, \"rhs_evaluations\": {}, \"jacobians\": {}, \"reference_steps\": {}}}\n",
      shaft.mesh.nodeCount(), o.modes, o.step, o.end, o.spin, park.wall_seconds, park.stats.steps,
      park.stats.rhs_evaluations, park.stats.jacobian_evaluations, reference.stats.steps);
  std::printf("RailFlex Park, h = %g s, %g s simulated: %.4f s wall (%ld steps)\n", o.step, o.end, park.wall_seconds,
              static_cast<long>(park.stats.steps));
  return 0;
}
