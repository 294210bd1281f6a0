// Unit tests of the static correction of the Craig-Bampton reduction (core/fe/craig_bampton.*, docs/fe.md
// "Static correction"): the rim loads' resultants, the corrected set's orthonormality and rigid-motion
// removal, exact static solutions for the loads it holds, dropped negligible vectors, the reduction hash
// and the .rfmodal record (also of a file written before the record existed).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <hdf5.h>
#include <Eigen/CholmodSupport>
#include <Eigen/Dense>

#include "ccx_runner.h"
#include "core/base/error.h"
#include "core/fe/craig_bampton.h"
#include "core/fe/model_input.h"
#include "core/fe/rfmodal.h"
#include "core/fe/wheelset_geometry.h"
#include "core/fe/wheelset_mesh.h"
#include "test_support.h"

namespace railflex::fe {
namespace {

// The example wheelset, very coarse: 8 cm elements, 30 deg sections.
const Mesh& tinyWheelset() {
  static const Mesh mesh = [] {
    auto g = readWheelsetFile(railflex::testing::sourceDir() / "examples" / "elastic-wheelset-geometry.json");
    g.mesh.element_size = 0.08;
    g.mesh.d_alpha = std::numbers::pi / 6;
    return wheelsetMesh(g);
  }();
  return mesh;
}

const IsotropicMaterial kSteel{2.1e11, 0.3, 7850};

CraigBamptonOptions options(int fixed_modes, StaticCorrection correction) {
  CraigBamptonOptions o;
  o.interface_sets = {"journal_left", "journal_right"};
  o.fixed_interface_modes = fixed_modes;
  o.static_correction = correction;
  o.compute_stress = false;
  return o;
}

AssemblyOptions lumped() {
  AssemblyOptions a;
  a.mass = MassType::Lumped;
  return a;
}

// Force and moment (about the origin) of a load vector.
Eigen::Matrix<double, 6, 1> resultant(const Mesh& mesh, const Eigen::VectorXd& f) {
  return rigidBodyModes(mesh).transpose() * f;
}

TEST(FeStaticCorrection, OnlyTheFirstTwoHarmonicsCarryAResultant) {
  const auto& mesh = tinyWheelset();
  const int sections = mesh.revolved.section_count;
  using D = RimLoadDirection;
  const auto F = rimHarmonicLoads(mesh, {{0, D::Axial, 0, false},
                                         {0, D::Tangential, 0, false},
                                         {0, D::Radial, 1, false},
                                         {0, D::Radial, 1, true},
                                         {0, D::Radial, 0, false},
                                         {0, D::Roll, 0, false},
                                         {0, D::Radial, 2, false},
                                         {0, D::Axial, 3, true}});
  ASSERT_EQ(F.cols(), 8);
  // n = 0 axial: F_y = one unit per section, no moment; tangential: a torque about +y of one unit force
  // times the profile nodes' mean radius per section (p x e_t = r e_y in the section plane).
  const auto ax = resultant(mesh, F.col(0));
  EXPECT_NEAR(ax[1], sections, 1e-9);
  EXPECT_NEAR(ax[0], 0.0, 1e-9);
  EXPECT_NEAR(ax[2], 0.0, 1e-9);
  EXPECT_NEAR(ax.tail<3>().norm(), 0.0, 1e-9);
  const auto tq = resultant(mesh, F.col(1));
  EXPECT_NEAR(tq.head<3>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(tq[4] / sections, 0.46, 0.03);  // the rim's radius
  EXPECT_NEAR(tq[3], 0.0, 1e-9);
  EXPECT_NEAR(tq[5], 0.0, 1e-9);
  // n = 1 radial, cos: F_z = sections / 2; sin: F_x = sections / 2.
  const auto rc = resultant(mesh, F.col(2)), rs = resultant(mesh, F.col(3));
  EXPECT_NEAR(rc[2], 0.5 * sections, 1e-9);
  EXPECT_NEAR(rc[0], 0.0, 1e-9);
  EXPECT_NEAR(rs[0], 0.5 * sections, 1e-9);
  EXPECT_NEAR(rs[2], 0.0, 1e-9);
  // n = 0 radial and roll, n = 2 and 3: self-equilibrated.
  for (int c = 4; c < 8; ++c) EXPECT_NEAR(resultant(mesh, F.col(c)).norm(), 0.0, 1e-9) << c;
  // The tread set: six loads per wheel.
  EXPECT_EQ(staticCorrectionSet(mesh, StaticCorrection::Tread).size(), 12u);
  EXPECT_TRUE(staticCorrectionSet(mesh, StaticCorrection::None).empty());
  EXPECT_THROW(rimHarmonicLoads(mesh, {{2, D::Axial, 0, false}}), InputError);
  EXPECT_THROW(rimHarmonicLoads(mesh, {{0, D::Axial, sections, false}}), InputError);
  Mesh plain = mesh;
  plain.revolved = {};
  EXPECT_THROW(rimHarmonicLoads(plain, {{0, D::Axial, 0, false}}), InputError);
  EXPECT_EQ(parseStaticCorrection("tread"), StaticCorrection::Tread);
  EXPECT_EQ(parseStaticCorrection("none"), StaticCorrection::None);
  EXPECT_THROW(parseStaticCorrection("flange"), InputError);
}

// The corrected set: 12 more modes, still H^T M H = I and free of rigid motion; a load the correction
// holds (here self-equilibrated combinations of the set's loads: the wheels pushed apart and twisted
// against each other) is solved exactly, as the full model with the same journal ties solves it, while
// the uncorrected set of the same size is percent-level off; a duplicate load and a load on the
// interfaces only are dropped.
TEST(FeStaticCorrection, TheCorrectedSetSolvesItsLoadsExactly) {
  const auto& mesh = tinyWheelset();
  const auto sys = assemble(mesh, kSteel, lumped());
  const auto plain = craigBampton(mesh, sys, kSteel, HexFormulation::Incompatible, options(16, StaticCorrection::None));
  const auto tread = craigBampton(mesh, sys, kSteel, HexFormulation::Incompatible, options(4, StaticCorrection::Tread));
  ASSERT_EQ(plain.H.cols(), 16 + 12 - 6);
  ASSERT_EQ(tread.H.cols(), 4 + 12 - 6 + 12);
  EXPECT_EQ(tread.correction_loads, 12);
  EXPECT_EQ(tread.correction_vectors, 12);
  EXPECT_LT(tread.orthonormality_error, 1e-9);
  EXPECT_LT(tread.rigid_coupling, 1e-9);
  for (int i = 1; i < tread.frequencies_hz.size(); ++i) EXPECT_GE(tread.frequencies_hz[i], tread.frequencies_hz[i - 1]);
  EXPECT_GT(tread.frequencies_hz[0], 10.0);

  using D = RimLoadDirection;
  const auto surfaces = rimHarmonicLoads(
      mesh,
      {{0, D::Axial, 0, false}, {1, D::Axial, 0, false}, {0, D::Tangential, 0, false}, {1, D::Tangential, 0, false}});
  const Eigen::VectorXd f = 1e3 * (surfaces.col(0) - surfaces.col(1) + surfaces.col(2) - surfaces.col(3));
  ASSERT_LT(resultant(mesh, f).norm(), 1e-6 * f.norm());
  // Full model with the same ties: T^T (K + sigma M) T q = T^T f, sigma = (2 pi 1 Hz)^2 keeping the free
  // body regular (the load is self-equilibrated: no rigid response); the modes take the same shift, which
  // leaves a difference of order (sigma / omega_1^2)^2 ~ 3e-8 (the correction holds K^-1 f, not
  // (K + sigma M)^-1 f).
  const double sigma = std::pow(2 * std::numbers::pi, 2);
  const auto ties = interfaceTies(mesh, {"journal_left", "journal_right"});
  const SparseMatrix Tt = ties.T.transpose();
  const SparseMatrix A = Tt * SparseMatrix(sys.K + sigma * sys.M) * ties.T;
  Eigen::CholmodSupernodalLLT<SparseMatrix> llt(A);
  ASSERT_EQ(llt.info(), Eigen::Success);
  Eigen::VectorXd u = ties.T * llt.solve(Tt * f);
  const Eigen::MatrixXd R = rigidBodyModes(mesh);
  const Eigen::MatrixXd MR = sys.M * R;
  u -= R * (R.transpose() * MR).ldlt().solve(MR.transpose() * u);
  auto modal = [&](const CraigBamptonResult& cb) {
    const Eigen::VectorXd w =
        (cb.H.transpose() * f)
            .cwiseQuotient(((2 * std::numbers::pi * cb.frequencies_hz).array().square() + sigma).matrix());
    return Eigen::VectorXd(cb.H * w);
  };
  const double error_tread = (modal(tread) - u).norm() / u.norm(), error_plain = (modal(plain) - u).norm() / u.norm();
  std::printf("static load of the set: relative error %.2e with the correction, %.2e without\n", error_tread,
              error_plain);
  EXPECT_LT(error_tread, 1e-6);
  EXPECT_GT(error_plain, 1e-4);

  // Duplicate loads and a load on interface nodes only (a journal's nodes) add nothing.
  auto o = options(4, StaticCorrection::Tread);
  o.correction_loads = Eigen::MatrixXd::Zero(mesh.dofCount(), 2);
  o.correction_loads.col(0) = 2.0 * surfaces.col(2);
  for (int k : *findNodeSet(mesh, "journal_left")) o.correction_loads(3 * k + 2, 1) = 1.0;
  const auto dropped = craigBampton(mesh, sys, kSteel, HexFormulation::Incompatible, o);
  EXPECT_EQ(dropped.correction_loads, 14);
  EXPECT_EQ(dropped.correction_vectors, 12);
  EXPECT_EQ(dropped.H.cols(), tread.H.cols());
  // No fixed-interface modes: the interface modes and the correction alone.
  const auto bare = craigBampton(mesh, sys, kSteel, HexFormulation::Incompatible, options(0, StaticCorrection::Tread));
  EXPECT_EQ(bare.H.cols(), 12 - 6 + 12);
  EXPECT_EQ(bare.fixed_interface_hz.size(), 0);
  EXPECT_LT(bare.orthonormality_error, 1e-9);
  // A mesh that is not revolved cannot take the tread set.
  Mesh flat = mesh;
  flat.revolved = {};
  EXPECT_THROW(craigBampton(flat, sys, kSteel, HexFormulation::Incompatible, options(4, StaticCorrection::Tread)),
               InputError);
}

ReductionInputs tinyInputs(StaticCorrection correction) {
  ReductionInputs in;
  in.mesh = tinyWheelset();
  in.material = kSteel;
  in.assembly.mass = MassType::Lumped;
  in.cb = options(4, correction);
  in.cb.compute_stress = true;
  in.source_hash = "tiny";
  return in;
}

// The correction is in the reduction hash only when there is one (reductions without it keep their
// hash and are reused), and the .rfmodal records it; a file written before the record existed (no
// attributes) reads as "none".
TEST(FeStaticCorrection, TheHashAndTheFileRecordTheCorrection) {
  auto none = tinyInputs(StaticCorrection::None);
  const auto hash_none = reductionHash(none);
  none.cb.correction_tolerance = 1e-3;  // only used with a correction
  EXPECT_EQ(reductionHash(none), hash_none);
  const auto tread = tinyInputs(StaticCorrection::Tread);
  EXPECT_NE(reductionHash(tread), hash_none);
  auto custom = tinyInputs(StaticCorrection::None);
  custom.cb.correction_loads = rimHarmonicLoads(custom.mesh, {{0, RimLoadDirection::Radial, 2, false}});
  EXPECT_NE(reductionHash(custom), hash_none);

  const auto dir = test::freshTempDir("static_correction_file");
  const auto file = dir / "tiny.rfmodal";
  ModalBody body;
  EXPECT_FALSE(reduceOrReuse(tread, file, body));
  EXPECT_EQ(body.static_correction, "tread");
  EXPECT_EQ(body.correction_vectors, 12);
  EXPECT_EQ(body.stress_modes.size(), static_cast<size_t>(body.H.cols()));
  EXPECT_TRUE(reduceOrReuse(tread, file, body));
  const auto back = readRfmodal(file);
  EXPECT_EQ(back.static_correction, "tread");
  EXPECT_EQ(back.correction_vectors, 12);
  EXPECT_EQ(back.H.cols(), 4 + 6 + 12);
  // An older file: the same without the two attributes.
  {
    const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t g = H5Gopen2(f, "modes", H5P_DEFAULT);
    EXPECT_GE(H5Adelete(g, "static_correction"), 0);
    EXPECT_GE(H5Adelete(g, "correction_vectors"), 0);
    H5Gclose(g);
    H5Fclose(f);
  }
  const auto old = readRfmodal(file);
  EXPECT_EQ(old.static_correction, "none");
  EXPECT_EQ(old.correction_vectors, 0);
  EXPECT_EQ(old.H.cols(), back.H.cols());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railflex::fe
