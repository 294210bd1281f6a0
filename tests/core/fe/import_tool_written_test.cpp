// Importers on files written by the FE tools themselves (not by RailFlex's fixture scripts), taken from
// public repositories (origins, commits and licences in tests/data/fe/<tool>/README.md):
// - ANSYS: sector.cdb, written by CDWRITE (pymapdl-reader's example archive), SOLID185 bricks and
//   prisms beside a MESH200 plane mesh; HexBeam.cdb, written by ANSYS 2019 R2, SOLID186 (quadratic).
// - NASTRAN: fsi.bdf, written by Patran 2010 (pyNastran's models/fsi), in inches and lbf (MAT1 1.+7 psi,
//   2.54-4 lbf s^2/in^4: aluminium); fsi.pch, punched by MSC Nastran 2005 (SOL 107, complex).
// References: counts read from the files' own block headers and cards (stated at each check), the box's
// volume from its GRID coordinates, and the unit definitions (1 in = 0.0254 m, 1 lbf = 4.4482216152605 N).
#include <gtest/gtest.h>

#include "core/fe/import/ansys.h"
#include "core/fe/import/import_model.h"
#include "core/fe/import/nastran.h"
#include "import_fixtures.h"

namespace railflex::fe {
namespace {

using test::fixture;

bool hasWarningStarting(const io::ImportedModel& m, const std::string& text) {
  for (const auto& w : m.warnings)
    if (w.rfind(text, 0) == 0) return true;
  return false;
}

TEST(FeImportToolWritten, AnsysCdwriteSectorArchive) {
  const auto a = io::readAnsysCdb(fixture("ansys/sector.cdb"));
  EXPECT_EQ(a.mesh.nodeCount(), 655);  // "NBLOCK,6,SOLID, 678, 655"
  // "EBLOCK,19,SOLID, 328, 105": all of type 2 (ET,2,185); 4 are prisms I J K K M N O O.
  EXPECT_EQ(a.mesh.elementCount(), 105);
  EXPECT_EQ(a.mesh.countOf(ElementType::Wedge6), 4);
  EXPECT_TRUE(a.skipped.empty());
  EXPECT_EQ(a.reoriented, 0);  // SOLID185's node order is RailFlex's (CalculiX's)
  // "CMBLOCK,REFINE ,NODE, 7 ! users node ...": 384, 395 -396, 438 -446, 503 -515 are 25 nodes.
  ASSERT_NE(findNodeSet(a.mesh, "REFINE"), nullptr);
  EXPECT_EQ(findNodeSet(a.mesh, "REFINE")->size(), 25u);

  io::ImportRequest req;
  req.mesh = fixture("ansys/sector.cdb");
  const auto m = io::importModel(req);
  EXPECT_EQ(m.mesh.nodeCount(), 230);  // the distinct node numbers of the EBLOCK (the rest is MESH200's)
  EXPECT_TRUE(hasWarningStarting(m, "425 of 655 nodes are on no solid element")) << m.warnings.size();
  // One connected free body: six rigid-body modes, then elastic ones.
  const auto own = assemble(m.mesh, test::barMaterial(), {});
  const auto r = test::lowestModes(own.K, own.M, 8);
  EXPECT_EQ(r.rigid_modes, 6);
  EXPECT_GT(r.frequencies_hz[6], 10.0);
}

TEST(FeImportToolWritten, AnsysQuadraticArchiveIsRefusedByName) {
  // ET,1,186 with 20-node elements, the first EBLOCK record on line 362.
  EXPECT_EQ(test::inputErrorOf([] { io::readAnsysCdb(fixture("ansys/HexBeam.cdb")); }),
            "line 362: element 1: quadratic solid (type 186, 20 nodes) is not supported; mesh with SOLID185 or "
            "SOLID45");
}

TEST(FeImportToolWritten, PatranDeckInInchesPoundForce) {
  io::ImportRequest req;
  req.mesh = fixture("nastran/fsi.bdf");
  req.units = io::UnitSystem::InchPoundForceSecond;
  const auto m = io::importModel(req);
  // 36 GRIDs, 8 CHEXA, 4 CQUAD4 on grids 1-9 (left out: RailFlex takes the solids).
  EXPECT_EQ(m.mesh.nodeCount(), 27);
  EXPECT_EQ(m.mesh.elementCount(), 8);
  EXPECT_TRUE(hasWarningStarting(m, "9 of 36 nodes are on no solid element"));
  ASSERT_TRUE(m.material.has_value());
  EXPECT_NEAR(m.material->E / (1e7 * 4.4482216152605 / (0.0254 * 0.0254)), 1.0, 1e-14);  // 1.+7 psi
  EXPECT_NEAR(m.material->E, 6.894757e10, 1e5);
  EXPECT_NEAR(m.material->rho, 2714.5, 0.1);  // 2.54-4 lbf s^2/in^4
  // The box 20 x 20 x 100 in: 40000 in^3 x 2.54e-4 = 10.16 lbf s^2/in of mass, in kg.
  const double box_kg = 40000 * 2.54e-4 * 4.4482216152605 / 0.0254;
  const auto own = assemble(m.mesh, *m.material, {});
  Eigen::VectorXd ex = Eigen::VectorXd::Zero(m.mesh.dofCount());
  for (int k = 0; k < m.mesh.nodeCount(); ++k) ex[3 * k] = 1;
  EXPECT_NEAR(ex.dot(own.M * ex) / box_kg, 1.0, 1e-12);
  EXPECT_NEAR(box_kg, 1779.29, 0.01);
}

TEST(FeImportToolWritten, MscComplexPunchIsRefusedByName) {
  io::ImportRequest req;
  req.mesh = fixture("nastran/fsi.bdf");
  req.shapes = fixture("nastran/fsi.pch");
  EXPECT_EQ(test::inputErrorOf([&] { io::importModel(req); }),
            "line 5: complex eigenvectors (\"$REAL-IMAGINARY OUTPUT\", SOL 107/110) are not supported; RailFlex "
            "reads the real eigenvectors of SOL 103 (\"$REAL OUTPUT\")");
}

}  // namespace
}  // namespace railflex::fe
