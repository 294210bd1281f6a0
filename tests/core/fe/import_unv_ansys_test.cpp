// Universal-file importer (core/fe/import/unv.*) on the bar written by pyuff 2.5 (datasets 164, 2411,
// 2412 with one rod to skip, and 10 modes as 55 or as 2414; tests/data/fe/unv/make_fixture.py), and
// the ANSYS archive importer (core/fe/import/ansys.*) on the bar's .cdb (NBLOCK, EBLOCK, CMBLOCK and a
// shell element to skip; tests/data/fe/ansys/make_fixture.py). Reference: RailFlex's own hex8 analysis
// of the imported mesh, and the malformed-input messages with their line numbers.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "ccx_runner.h"
#include "core/fe/assembly.h"
#include "core/fe/import/ansys.h"
#include "core/fe/import/import_model.h"
#include "core/fe/import/unv.h"
#include "import_fixtures.h"

namespace railflex::fe {
namespace {

using test::fixture;

void expectBarModes(const io::UnvFile& u) {
  EXPECT_EQ(u.mesh.nodeCount(), 99);
  EXPECT_EQ(u.mesh.elementCount(), 40);
  ASSERT_EQ(u.modes.cols(), 10);
  const auto own = test::barSystem(u.mesh);
  const auto r = test::lowestModes(own.K, own.M, 16);
  // The file's frequencies (5 printed digits) are RailFlex's elastic modes 7..16.
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(u.frequencies_hz[i] / r.frequencies_hz[i + 6], 1.0, 1e-5) << i;
  io::ImportedModel m;
  m.mesh = u.mesh;
  m.modes = u.modes;
  m.frequencies_hz = u.frequencies_hz;
  const auto check = io::checkImport(m, own.K, own.M);
  EXPECT_LT(check.mass_normalization_error, 2e-4);  // E13.5 values
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(check.rayleigh_hz[i] / u.frequencies_hz[i], 1.0, 1e-4) << i;
}

TEST(FeImportUnv, Dataset55ModesMatchRailFlexAnalysis) {
  const auto u = io::readUnv(fixture("unv/bar_55.unv"));
  EXPECT_EQ(u.skipped.at(11), 1);  // the rod
  EXPECT_EQ(u.other_datasets, 1);  // 164 units
  EXPECT_DOUBLE_EQ(u.modal_mass.at(0), 1.0);
  ASSERT_EQ(u.mesh.node_sets.count("X0"), 1u);  // 2467 groups
  EXPECT_EQ(u.mesh.node_sets.at("X0").size(), 9u);
  EXPECT_EQ(u.mesh.node_sets.at("X1").size(), 9u);
  expectBarModes(u);
}

TEST(FeImportUnv, Dataset2414ModesMatchRailFlexAnalysis) {
  const auto u = io::readUnv(fixture("unv/bar_2414.unv"));
  expectBarModes(u);
  io::ImportRequest req;
  req.mesh = fixture("unv/bar_2414.unv");
  const auto m = io::importModel(req);  // the mesh file brings its modes
  EXPECT_EQ(m.modeCount(), 10);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], "skipped elements: 1 of FE descriptor 11");
}

TEST(FeImportUnv, MalformedFilesGiveLineNumbers) {
  const auto dir = test::freshTempDir("unv_bad");
  const auto text = test::readText(fixture("unv/bar_55.unv"));
  const auto error = [&](const std::string& name, const std::string& t) {
    return test::inputErrorOf([&] { io::readUnv(test::writeText(dir / name, t)); });
  };
  EXPECT_EQ(error("a.unv", test::replaced(text, "   1.0000000000000001e-01", "   1.00000000000000x1e-01")),
            "line 12: expected a number for x, got \"1.00000000000000x1e-01\"");
  EXPECT_EQ(error("b.unv", "    -1\n  2411\n         1         1         1\n"),
            "line 3: expected record 1 of a node: label, coordinate systems, colour (4 integers)");
  EXPECT_EQ(error("c.unv", "    -1\n  2411\n         1         1         1         1\n"),
            "line 3: the file ends inside a dataset; expected the node coordinates");
  const std::string node = "    -1\n  2411\n         1         1         1         1\n   0.0 0.0 0.0\n    -1\n";
  EXPECT_EQ(error("d.unv", node + "    -1\n  2412\n         1       115         1         1         7         7\n"
                                  "         1         1         1         1         1         1         1\n    -1\n"),
            "line 8: element 1: FE descriptor 115 with 7 nodes");
  EXPECT_EQ(error("e.unv", node + "    -1\n  2412\n         1       115         1         1         7         8\n"
                                  "         1         1         1         1         1         1         1         9\n"
                                  "    -1\n"),
            "line 8: element 1 refers to node 9, which is not defined");
  EXPECT_EQ(error("f.unv", "  2411\n"), "line 1: expected \"    -1\" opening a dataset");
  std::filesystem::remove_all(dir);
}

TEST(FeImportUnv, WedgesAndTetrahedraWithEitherOrientation) {
  // Unit cube corner nodes; a wedge (112) written with the top triangle first (mirrored on import) and
  // a tetrahedron (111) of volume 1/6, which RailFlex models as the collapsed wedge (a, b, c, d, d, d).
  const auto dir = test::freshTempDir("unv_wedge_tet");
  std::string text = "    -1\n  2411\n";
  const double xyz[7][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {0, 0, 2}};
  for (int k = 0; k < 7; ++k)
    text += fmt::format("{:10d}{:10d}{:10d}{:10d}\n{:25.16E}{:25.16E}{:25.16E}\n", k + 1, 1, 1, 11, xyz[k][0],
                        xyz[k][1], xyz[k][2]);
  text += "    -1\n    -1\n  2412\n";
  text += fmt::format("{:10d}{:10d}{:10d}{:10d}{:10d}{:10d}\n{:10d}{:10d}{:10d}{:10d}{:10d}{:10d}\n", 1, 112, 1, 1, 7,
                      6, 4, 5, 6, 1, 2, 3);
  text +=
      fmt::format("{:10d}{:10d}{:10d}{:10d}{:10d}{:10d}\n{:10d}{:10d}{:10d}{:10d}\n", 2, 111, 1, 1, 7, 4, 4, 5, 6, 7);
  text += "    -1\n";
  const auto u = io::readUnv(test::writeText(dir / "w.unv", text));
  ASSERT_EQ(u.mesh.elementCount(), 2);
  EXPECT_EQ(u.mesh.countOf(ElementType::Wedge6), 2);
  EXPECT_GE(u.reoriented, 1);
  // Volumes from the lumped masses with rho = 1: prism 1/2, tetrahedron 1/6.
  EXPECT_NEAR(lumpedNodalMasses(u.mesh, 1.0).sum(), 0.5 + 1.0 / 6, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(FeImportAnsys, ArchiveMeshAndComponents) {
  const auto a = io::readAnsysCdb(fixture("ansys/bar.cdb"));
  EXPECT_EQ(a.mesh.nodeCount(), 99);
  EXPECT_EQ(a.mesh.elementCount(), 40);
  EXPECT_EQ(a.skipped.at(181), 1);  // the shell
  EXPECT_EQ(a.reoriented, 0);
  EXPECT_EQ(a.mesh.node_sets.at("X0").size(), 9u);
  EXPECT_EQ(a.mesh.node_sets.at("X1").size(), 9u);
  EXPECT_DOUBLE_EQ(a.mesh.nodes[98].x(), 1.0);
  // The same mesh as the NASTRAN and CalculiX fixtures give: the same frequencies.
  const auto own = test::barSystem(a.mesh);
  const auto r = test::lowestModes(own.K, own.M, 8);
  EXPECT_EQ(r.rigid_modes, 6);
  EXPECT_NEAR(r.frequencies_hz[6], 620.6715, 0.001);  // CalculiX bar_modes.dat, mode 7
}

TEST(FeImportAnsys, DegenerateBricksBecomeWedgesAndTetrahedra) {
  const auto dir = test::freshTempDir("cdb_degenerate");
  std::string cdb = "ET,1,185\nNBLOCK,6,SOLID,6,6\n(3i8,6e20.13)\n";
  const double xyz[6][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  for (int k = 0; k < 6; ++k)
    cdb += fmt::format("{:8d}{:8d}{:8d}{:20.13E}{:20.13E}{:20.13E}\n", k + 1, 0, 0, xyz[k][0], xyz[k][1], xyz[k][2]);
  cdb += "N,R5.3,LOC,      -1,\nEBLOCK,19,SOLID,2,2\n(19i8)\n";
  const auto element = [](int number, std::array<int, 8> n) {
    std::string s;
    for (int v : {1, 1, 1, 1, 0, 0, 0, 0, 8, 0, number}) s += fmt::format("{:8d}", v);
    for (int v : n) s += fmt::format("{:8d}", v);
    return s + "\n";
  };
  cdb += element(1, {1, 2, 3, 3, 4, 5, 6, 6});  // prism I J K K M N O O
  cdb += element(2, {1, 2, 3, 3, 4, 4, 4, 4});  // tetrahedron I J K K L L L L
  cdb += "      -1\n";
  const auto a = io::readAnsysCdb(test::writeText(dir / "d.cdb", cdb));
  ASSERT_EQ(a.mesh.elementCount(), 2);
  EXPECT_EQ(a.mesh.countOf(ElementType::Wedge6), 2);
  EXPECT_EQ(a.mesh.elements[0].nodes[3], 3);  // node 4 (index 3) starts the top triangle
  std::filesystem::remove_all(dir);
}

TEST(FeImportAnsys, MalformedArchivesGiveLineNumbers) {
  const auto dir = test::freshTempDir("cdb_bad");
  const auto text = test::readText(fixture("ansys/bar.cdb"));
  const auto error = [&](const std::string& name, const std::string& t) {
    return test::inputErrorOf([&] { io::readAnsysCdb(test::writeText(dir / name, t)); });
  };
  EXPECT_EQ(error("a.cdb", test::replaced(text, "  1.0000000000000E-01", "  1.00000000000x0E-01")),
            "line 9: expected a number for x, got \"1.00000000000x0E-01\"");
  EXPECT_EQ(error("b.cdb", test::replaced(text, "(3i9,6e21.13e3)", "(free)")),
            "line 7: expected a Fortran format like (3i9,6e21.13e3) or (19i9), got \"(free)\"");
  EXPECT_EQ(error("c.cdb", test::replaced(text, "ET,        1,185", "ET,        1,186")),
            "line 110: element 1: quadratic solid (type 186, 8 nodes) is not supported; mesh with SOLID185 or "
            "SOLID45");
  EXPECT_EQ(error("d.cdb", test::replaced(text, "EBLOCK,19,SOLID", "EBLOCK,10,")),
            "line 108: only the solid EBLOCK format (\"EBLOCK,19,SOLID,...\") is supported");
  EXPECT_EQ(error("e.cdb", text.substr(0, text.find("N,R5.3"))),
            "line 106: the file ends inside NBLOCK; expected \"N,R5.3,LOC, -1\" or -1");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railflex::fe
