// NASTRAN importer (core/fe/import/nastran.*): the bar in small-field and large-field bulk data written
// by pyNastran 1.4, in free field written by tests/data/fe/nastran/make_fixture.py, and SOL 103
// eigenvectors in punch format (bar.pch, 16 mass-normalized modes of CalculiX's matrices of the bar by
// scipy). Reference: RailFlex's own hex8 analysis of the imported mesh (the same element as the matrices
// behind the punch file), and the malformed-input messages with their line numbers.
#include <gtest/gtest.h>

#include "ccx_runner.h"
#include "core/fe/import/import_model.h"
#include "core/fe/import/nastran.h"
#include "core/fe/import/text_fields.h"
#include "import_fixtures.h"

namespace railflex::fe {
namespace {

using test::fixture;

TEST(FeImportNastran, NastranNumberNotation) {
  double v = 0;
  ASSERT_TRUE(io::parseReal("1.-3", v));
  EXPECT_DOUBLE_EQ(v, 1e-3);
  ASSERT_TRUE(io::parseReal("-.5+2", v));
  EXPECT_DOUBLE_EQ(v, -50);
  ASSERT_TRUE(io::parseReal("2.5D+4", v));
  EXPECT_DOUBLE_EQ(v, 2.5e4);
  ASSERT_TRUE(io::parseReal("7.", v));
  EXPECT_DOUBLE_EQ(v, 7);
  EXPECT_FALSE(io::parseReal("1.2.3", v));
  EXPECT_FALSE(io::parseReal("", v));
}

TEST(FeImportNastran, SmallLargeAndFreeFieldGiveTheSameMesh) {
  const auto small = io::readNastranBulk(fixture("nastran/bar_small.bdf"));
  const auto large = io::readNastranBulk(fixture("nastran/bar_large.bdf"));
  const auto free = io::readNastranBulk(fixture("nastran/bar_free.bdf"));
  for (const auto* d : {&small, &large, &free}) {
    ASSERT_EQ(d->mesh.nodeCount(), 99);
    ASSERT_EQ(d->mesh.elementCount(), 40);
    EXPECT_EQ(d->reoriented, 0);
    ASSERT_NE(findNodeSet(d->mesh, "SPC1_1"), nullptr);
    EXPECT_EQ(findNodeSet(d->mesh, "SPC1_1")->size(), 9u);
    ASSERT_TRUE(d->material.has_value());
    EXPECT_DOUBLE_EQ(d->material->E, 2.1e11);
    EXPECT_DOUBLE_EQ(d->material->nu, 0.3);
    EXPECT_DOUBLE_EQ(d->material->rho, 7850);
    for (int k = 0; k < 99; ++k) EXPECT_LT((d->mesh.nodes[k] - small.mesh.nodes[k]).norm(), 1e-12) << k;
    for (int e = 0; e < 40; ++e) EXPECT_EQ(d->mesh.elements[e].nodes, small.mesh.elements[e].nodes) << e;
  }
  EXPECT_DOUBLE_EQ(small.mesh.nodes[98].x(), 1.0);
  EXPECT_DOUBLE_EQ(small.mesh.nodes[98].z(), 0.1);
}

TEST(FeImportNastran, PunchModesMatchRailFlexAnalysisAndAreMassNormalized) {
  io::ImportRequest req;
  req.mesh = fixture("nastran/bar_small.bdf");
  req.shapes = fixture("nastran/bar.pch");
  const auto m = io::importModel(req);
  ASSERT_EQ(m.modeCount(), 16);
  ASSERT_EQ(m.frequencies_hz.size(), 16);
  const auto own = test::barSystem(m.mesh);
  const auto r = test::lowestModes(own.K, own.M, 16);
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(m.frequencies_hz[i] / r.frequencies_hz[i], 1.0, 1e-6) << "mode " << i + 1;
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(m.frequencies_hz[i]), 0.01);  // rigid-body modes
  const auto check = io::checkImport(m, own.K, own.M);
  EXPECT_LT(check.mass_normalization_error, 1e-5);  // 7 printed digits
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(check.rayleigh_hz[i] / m.frequencies_hz[i], 1.0, 1e-5);
  EXPECT_TRUE(check.warnings.empty());
}

std::string bulkError(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  return test::inputErrorOf([&] { io::readNastranBulk(test::writeText(dir / name, text)); });
}

TEST(FeImportNastran, MalformedBulkDataGivesLineNumbers) {
  const auto dir = test::freshTempDir("nastran_bad");
  const std::string grids =
      "BEGIN BULK\n"
      "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,1.,1.,0.\nGRID,4,,0.,1.,0.\n"
      "GRID,5,,0.,0.,1.\nGRID,6,,1.,0.,1.\nGRID,7,,1.,1.,1.\nGRID,8,,0.,1.,1.\n";
  EXPECT_EQ(bulkError(dir, "ok.bdf", grids + "CHEXA,1,1,1,2,3,4,5,6,+\n+,7,8\nENDDATA\n"), "no error");
  // A long free-field line (all ten fields of the brick on one line) reads the same.
  EXPECT_EQ(bulkError(dir, "ok2.bdf", grids + "CHEXA,1,1,1,2,3,4,5,6,7,8\n"), "no error");
  EXPECT_EQ(
      bulkError(dir, "a.bdf", test::replaced(grids, "GRID,3,,1.,1.", "GRID,3,,1.,1x") + "CHEXA,1,1,1,2,3,4,5,6,7,8\n"),
      "line 4: GRID: expected a number for X2 (field 5), got \"1x\"");
  EXPECT_EQ(bulkError(dir, "b.bdf", grids + "CTETRA,7,1,1,2,4,99\n"),
            "line 10: element 7 refers to GRID 99, which is not defined");
  EXPECT_EQ(bulkError(dir, "c.bdf", grids + "CHEXA,1,1,1,2,3,4,5,6\n+,7,8,9,10\n"),
            "line 10: CHEXA 1: 10-node quadratic elements are not supported (linear elements only)");
  EXPECT_EQ(bulkError(dir, "d.bdf", grids + "GRID,9,5,0.,0.,2.\n"),
            "line 10: GRID 9: coordinate system CP = 5 is not supported (basic system only)");
  EXPECT_EQ(bulkError(dir, "e.bdf", "BEGIN BULK\n+,7,8\n"), "line 2: continuation line without a card before it");
  EXPECT_EQ(bulkError(dir, "f.bdf", grids + "GRID,1,,0.,0.,0.\n"), "line 10: GRID 1 defined twice");
  EXPECT_EQ(bulkError(dir, "g.bdf", grids), ": no CHEXA, CPENTA or CTETRA element found");
  std::filesystem::remove_all(dir);
}

TEST(FeImportNastran, MixedElementsAndMirroredOrder) {
  const auto dir = test::freshTempDir("nastran_mixed");
  // A brick (small field, written with its top face first: mirrored on import), a wedge on top of it and
  // a tetrahedron on the wedge's side.
  const std::string deck =
      "$ mixed\nBEGIN BULK\n"
      "GRID           1              0.      0.      0.\n"
      "GRID           2              1.      0.      0.\n"
      "GRID           3              1.      1.      0.\n"
      "GRID           4              0.      1.      0.\n"
      "GRID           5              0.      0.      1.\n"
      "GRID           6              1.      0.      1.\n"
      "GRID           7              1.      1.      1.\n"
      "GRID           8              0.      1.      1.\n"
      "GRID           9              .5      0.      2.\n"
      "GRID          10              .5      1.      2.\n"
      "GRID          11              2.      0.      .5\n"
      "CHEXA          1       1       5       6       7       8       1       2+\n"
      "+              3       4\n"
      "CPENTA         2       1       5       6       9       8       7      10\n"
      "CTETRA         3       1       2       3       6      11\n"
      "ENDDATA\n";
  const auto d = io::readNastranBulk(test::writeText(dir / "m.bdf", deck));
  ASSERT_EQ(d.mesh.elementCount(), 3);
  EXPECT_EQ(d.mesh.countOf(ElementType::Hex8), 1);
  EXPECT_EQ(d.mesh.countOf(ElementType::Wedge6), 2);
  EXPECT_GE(d.reoriented, 1);
  std::filesystem::remove_all(dir);
}

TEST(FeImportNastran, MalformedPunchGivesLineNumbers) {
  const auto dir = test::freshTempDir("pch_bad");
  const auto mesh = io::readNastranBulk(fixture("nastran/bar_small.bdf")).mesh;
  const auto pch = test::readText(fixture("nastran/bar.pch"));
  const auto error = [&](const std::string& name, const std::string& text) {
    return test::inputErrorOf([&] { io::readNastranPunch(test::writeText(dir / name, text), mesh); });
  };
  EXPECT_EQ(error("a.pch", test::replaced(pch, "         2       G", "        -2       G")),
            "line 10: grid point -2 is not in the mesh");
  EXPECT_EQ(error("b.pch", test::replaced(pch, "MODE =     1", "MODE =     2")), "line 7: expected mode 1, got 2");
  EXPECT_EQ(error("c.pch", test::replaced(pch, "       G  ", "       X  ")),
            "line 8: expected point type G, got \"X\"");
  EXPECT_EQ(error("d.pch", "$TITLE = x\n"), ": no $EIGENVECTOR block with $EIGENVALUE headers found");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railflex::fe
