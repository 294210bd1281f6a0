// Importers of assembled matrices (core/fe/import/matrix_files.*) on the bar fixture: CalculiX
// MATRIXSTORAGE (.sti/.mas/.dof, written by ccx 2.20 itself, tests/data/fe/calculix/make_fixture.py),
// Abaqus .mtx (MATRIX INPUT format, written from those matrices by tests/data/fe/abaqus/make_fixture.py)
// and ANSYS Harwell-Boeing + .mapping (scipy.io.hb_write over a permuted equation order,
// tests/data/fe/ansys/make_fixture.py). Reference: CalculiX's own *FREQUENCY result for the same mesh
// (bar_modes.dat), which the eigen-solution of the imported K, M must reproduce to the 7 printed digits,
// and RailFlex's own hex8 matrices of the mesh.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "ccx_runner.h"
#include "core/fe/import/calculix.h"
#include "core/fe/import/import_model.h"
#include "core/fe/import/matrix_files.h"
#include "import_fixtures.h"

namespace railflex::fe {
namespace {

using test::fixture;

// Elastic frequencies 7..16 of the imported matrices against CalculiX's own (7 significant digits).
void expectCalculixFrequencies(const io::ImportedModel& m) {
  ASSERT_TRUE(m.hasStiffness());
  ASSERT_TRUE(m.hasMass());
  const auto ccx = io::readCalculixDatFrequencies(fixture("calculix/bar_modes.dat"));
  ASSERT_EQ(ccx.size(), 16u);
  const auto r = test::lowestModes(m.K, m.M, 16);
  EXPECT_EQ(r.rigid_modes, 6);
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(r.frequencies_hz[i] / ccx[i], 1.0, 2e-6) << "mode " << i + 1;
}

TEST(FeImportMatrices, CalculixMatrixStorageReproducesCcxFrequencies) {
  io::ImportRequest req;
  req.mesh = fixture("calculix/bar.inp");
  req.stiffness = fixture("calculix/bar.sti");
  req.mass = fixture("calculix/bar.mas");  // .dof found beside them
  const auto m = io::importModel(req);
  EXPECT_EQ(m.mesh.nodeCount(), 99);
  EXPECT_EQ(m.mesh.elementCount(), 40);
  EXPECT_EQ(m.fixedCount(), 0);
  EXPECT_TRUE(m.warnings.empty());
  expectCalculixFrequencies(m);
  // ccx's C3D8 matrices are RailFlex's hex8 ones (consistent mass) to round-off.
  const auto own = test::barSystem(m.mesh);
  EXPECT_LT((m.K - own.K).norm() / own.K.norm(), 1e-10);
  EXPECT_LT((m.M - own.M).norm() / own.M.norm(), 1e-10);
}

TEST(FeImportMatrices, CalculixModesAreMassNormalized) {
  io::ImportRequest req;
  req.mesh = fixture("calculix/bar_modes.inp");
  req.stiffness = fixture("calculix/bar.sti");
  req.mass = fixture("calculix/bar.mas");
  req.shapes = fixture("calculix/bar_modes.frd");
  const auto m = io::importModel(req);
  ASSERT_EQ(m.modeCount(), 16);
  const auto check = io::checkImport(m, m.K, m.M);
  EXPECT_EQ(check.modes, 16);
  EXPECT_LT(check.mass_normalization_error, 1e-4);  // .frd values carry 6 digits
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(check.rayleigh_hz[i] / m.frequencies_hz[i], 1.0, 1e-4);
}

TEST(FeImportMatrices, AbaqusMtxReproducesCcxFrequencies) {
  io::ImportRequest req;
  req.mesh = fixture("abaqus/bar.inp");
  req.format = "abaqus";
  req.stiffness = fixture("abaqus/bar_STIF1.mtx");
  req.mass = fixture("abaqus/bar_MASS1.mtx");
  const auto m = io::importModel(req);
  EXPECT_EQ(m.mesh.nodeCount(), 99);
  EXPECT_EQ(m.mesh.elementCount(), 40);
  ASSERT_NE(findNodeSet(m.mesh, "x0"), nullptr);
  EXPECT_EQ(findNodeSet(m.mesh, "x0")->size(), 9u);
  EXPECT_EQ(findNodeSet(m.mesh, "all")->size(), 99u);
  expectCalculixFrequencies(m);
}

TEST(FeImportMatrices, AbaqusPenaltyMarksClampedDofs) {
  const auto mesh = io::readCalculixInp(fixture("abaqus/bar.inp"));
  std::vector<bool> fixed;
  const auto K = io::readAbaqusMtx(fixture("abaqus/bar_clamped_STIF1.mtx"), mesh, fixed);
  std::vector<bool> mesh_fixed(mesh.dofCount(), false);
  for (int k : *findNodeSet(mesh, "X0"))
    for (int d = 0; d < 3; ++d) mesh_fixed[3 * k + d] = true;
  EXPECT_EQ(fixed, mesh_fixed);
  // Clamped at X0, the imported K gives RailFlex's own clamped hex8 frequencies.
  const auto own = test::barSystem(mesh);
  SystemMatrices imported{K, own.M};
  EigenOptions o;
  o.modes = 6;
  const auto a = solveEigenConstrained(imported, fixed, o), b = solveEigenConstrained(own, fixed, o);
  EXPECT_EQ(a.rigid_modes, 0);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.frequencies_hz[i] / b.frequencies_hz[i], 1.0, 1e-9);
}

TEST(FeImportMatrices, AbaqusCoordinateFormatOverSortedNodes) {
  // FORMAT=COORDINATE ("row, column, value") over equations 3 (k - 1) + d of the nodes in ascending
  // number order: the Abaqus fixture's stiffness rewritten that way reads back identically.
  const auto dir = test::freshTempDir("mtx_coordinate");
  const auto mesh = io::readCalculixInp(fixture("abaqus/bar.inp"));
  std::vector<bool> fixed;
  const auto K = io::readAbaqusMtx(fixture("abaqus/bar_STIF1.mtx"), mesh, fixed);
  std::string text = "** coordinate format\n";
  for (int c = 0; c < K.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(K, c); it; ++it)
      if (it.row() >= c) text += fmt::format("{}, {}, {:.17g}\n", it.row() + 1, c + 1, it.value());
  const auto Kc = io::readAbaqusMtx(test::writeText(dir / "c.mtx", text), mesh, fixed);
  EXPECT_EQ((Kc - K).norm(), 0.0);
  // As Abaqus/CAE writes it: space-separated rows ("1 1  8.238577604155140e+09"), both formats.
  std::string spaced = "** coordinate format, space separated\n";
  for (int c = 0; c < K.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(K, c); it; ++it)
      if (it.row() >= c) spaced += fmt::format("{} {}  {:.15e}\n", it.row() + 1, c + 1, it.value());
  const auto Ks = io::readAbaqusMtx(test::writeText(dir / "s.mtx", spaced), mesh, fixed);
  EXPECT_LE((Ks - K).norm(), 1e-14 * K.norm());
  const auto Km = io::readAbaqusMtx(fixture("abaqus/bar_STIF1.mtx"), mesh, fixed);  // comma rows still read
  EXPECT_EQ((Km - K).norm(), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(FeImportMatrices, FormatFromExtensionOrContent) {
  const auto dir = test::freshTempDir("sniff");
  EXPECT_EQ(io::detectMeshFormat("a.INP", "auto"), "calculix");
  EXPECT_EQ(io::detectMeshFormat("a.nas", "auto"), "nastran");
  EXPECT_EQ(io::detectMeshFormat("a.cdb", "auto"), "ansys");
  EXPECT_EQ(io::detectMeshFormat("a.unv", "auto"), "unv");
  EXPECT_EQ(io::detectMeshFormat("a.unv", "abaqus"), "abaqus");
  EXPECT_EQ(io::detectMeshFormat(test::writeText(dir / "m1", "$ deck\nBEGIN BULK\n"), "auto"), "nastran");
  EXPECT_EQ(io::detectMeshFormat(test::writeText(dir / "m2", "** deck\n*Heading\n"), "auto"), "calculix");
  EXPECT_EQ(io::detectMeshFormat(test::writeText(dir / "m3", "/PREP7\n"), "auto"), "ansys");
  EXPECT_EQ(io::detectMeshFormat(test::writeText(dir / "m4", "    -1\n  2411\n"), "auto"), "unv");
  EXPECT_NE(test::inputErrorOf([&] {
              io::detectMeshFormat(test::writeText(dir / "m5", "hello\n"), "auto");
            }).find("cannot tell the format"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(FeImportMatrices, AnsysHarwellBoeingWithPermutedMappingReproducesCcxFrequencies) {
  io::ImportRequest req;
  req.mesh = fixture("ansys/bar.cdb");
  req.stiffness = fixture("ansys/bar_K.hb");  // full storage (RUA)
  req.mass = fixture("ansys/bar_M.hb");       // lower triangle (RSA)
  const auto m = io::importModel(req);
  EXPECT_EQ(m.mesh.nodeCount(), 99);
  expectCalculixFrequencies(m);
  const auto own = test::barSystem(m.mesh);
  EXPECT_LT((m.K - own.K).norm() / own.K.norm(), 1e-10);
  EXPECT_LT((m.M - own.M).norm() / own.M.norm(), 1e-10);
}

TEST(FeImportMatrices, StiffnessWithoutMassWarns) {
  io::ImportRequest req;
  req.mesh = fixture("calculix/bar.inp");
  req.stiffness = fixture("calculix/bar.sti");
  const auto m = io::importModel(req);
  EXPECT_FALSE(m.hasMass());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("no mass matrix"), std::string::npos);
}

TEST(FeImportMatrices, MalformedMatrixFilesGiveLineNumbers) {
  const auto dir = test::freshTempDir("bad_matrices");
  const auto mesh = io::readCalculixInp(fixture("calculix/bar.inp"));
  const auto dof = test::readText(fixture("calculix/bar.dof"));
  EXPECT_EQ(test::inputErrorOf([&] {
              io::readCalculixDofFile(test::writeText(dir / "a.dof", test::replaced(dof, "\n2.1\n", "\n2x1\n")), mesh);
            }),
            "line 4: expected \"node.direction\", got \"2x1\"");
  EXPECT_EQ(test::inputErrorOf([&] {
              io::readCalculixDofFile(test::writeText(dir / "b.dof", test::replaced(dof, "\n2.1\n", "\n2.5\n")), mesh);
            }),
            "line 4: rotational DOF 5 of node 2: only solid meshes (translations 1-3) are supported");
  const auto map = io::readCalculixDofFile(fixture("calculix/bar.dof"), mesh);
  EXPECT_EQ(
      test::inputErrorOf([&] { io::readCalculixMatrix(test::writeText(dir / "c.sti", "1 1 2.0\n1 2\n"), map, mesh); }),
      "line 2: expected \"row column value\"");
  EXPECT_EQ(test::inputErrorOf(
                [&] { io::readCalculixMatrix(test::writeText(dir / "d.sti", "1 1 2.0\n1 999 1.0\n"), map, mesh); }),
            "line 2: equation 1 or 999 is outside 1..297 (the .dof file's equations)");
  std::vector<bool> fixed;
  EXPECT_EQ(test::inputErrorOf([&] {
              io::readAbaqusMtx(test::writeText(dir / "e.mtx", "1,1, 1,1, 2.0\n1,1, 1,x, 1.0\n"), mesh, fixed);
            }),
            "line 2: expected an integer for the column DOF, got \"x\"");
  EXPECT_EQ(test::inputErrorOf(
                [&] { io::readAbaqusMtx(test::writeText(dir / "f.mtx", "1,1, 1,1, 2.0\n1,1, 1,1\n"), mesh, fixed); }),
            "line 2: expected \"node, dof, node, dof, value\" (FORMAT=MATRIX INPUT) or \"row, column, value\" "
            "(FORMAT=COORDINATE)");
  EXPECT_EQ(test::inputErrorOf([&] {
              io::readAbaqusMtx(test::writeText(dir / "g.mtx", "1,1, 1,1, 2.0\n-1,1, 1,1, 1.0\n"), mesh, fixed);
            }),
            "line 2: internal node -1 (Lagrange multiplier or internal element DOF): only nodal DOFs of solid "
            "elements can be imported");
  EXPECT_EQ(
      test::inputErrorOf([&] { io::readAbaqusMtx(test::writeText(dir / "h.mtx", "1,1, 1000,1, 2.0\n"), mesh, fixed); }),
      "line 1: node 1000 is not in the mesh");
  const auto mapping = test::readText(fixture("ansys/bar_K.mapping"));
  EXPECT_EQ(test::inputErrorOf([&] {
              io::readAnsysMapping(test::writeText(dir / "i.mapping", test::replaced(mapping, "UY", "TEMP")), mesh);
            }),
            "line 3: DOF \"TEMP\" is not supported; expected UX, UY or UZ");
  const auto hb = test::readText(fixture("ansys/bar_M.hb"));
  const auto map_a = io::readAnsysMapping(fixture("ansys/bar_M.mapping"), mesh);
  EXPECT_EQ(test::inputErrorOf([&] {
              io::readHarwellBoeing(test::writeText(dir / "j.hb", test::replaced(hb, "RSA", "CSA")), map_a, mesh);
            }),
            "line 3: matrix type \"CSA\" is not supported; expected RSA or RUA (real, assembled)");
  // A truncated file: the values end early.
  const auto truncated = test::inputErrorOf(
      [&] { io::readHarwellBoeing(test::writeText(dir / "k.hb", hb.substr(0, hb.size() / 2)), map_a, mesh); });
  EXPECT_NE(truncated.find(": the file ends after"), std::string::npos) << truncated;
  EXPECT_EQ(truncated.rfind("line ", 0), 0u) << truncated;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railflex::fe
