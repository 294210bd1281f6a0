// Render test of the modal import wizard's mode view (ui/scene/modal_mode_view.*): the CalculiX bar
// fixture (tests/data/fe/calculix/bar_modes.inp, 10 x 2 x 2 C3D8) deformed by CalculiX's first bending
// mode (bar_modes.frd, mode 7, 620.67 Hz), compared with tests/baselines/modal_bar_bending.png.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/fe/import/import_model.h"
#include "ui/image_compare.h"
#include "ui/scene/modal_mode_view.h"
#include "ui/scene/snapshot.h"

namespace railflex {
namespace {

std::filesystem::path fixture(const std::string& relative) {
  return std::filesystem::path(RAILFLEX_SOURCE_DIR) / "tests" / "data" / "fe" / relative;
}

TEST(ModalModeRender, SurfaceOfAMixedMeshKeepsOnlyOuterFaces) {
  // Two unit bricks side by side along x and a wedge against the second one's x = 2 face:
  // 2 x 6 - 2 shared + 5 - 2 shared = 13 outer faces (9 quads of the bricks, 2 triangles + 2 quads of the wedge).
  fe::Mesh mesh;
  for (double x : {0.0, 1.0, 2.0})
    for (double y : {0.0, 1.0})
      for (double z : {0.0, 1.0}) mesh.nodes.emplace_back(x, y, z);
  const auto id = [](int i, int j, int k) { return 4 * i + 2 * j + k; };
  for (int i = 0; i < 2; ++i) {
    fe::Element e;
    e.nodes = {id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
               id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)};
    mesh.elements.push_back(e);
  }
  mesh.nodes.emplace_back(3.0, 0.0, 0.0);  // 12
  mesh.nodes.emplace_back(3.0, 1.0, 0.0);  // 13
  fe::Element w;
  w.type = fe::ElementType::Wedge6;  // triangles at y = 0 and y = 1; its face {0, 1, 4, 3} is the brick's x = 2 face
  w.nodes = {id(2, 0, 0), id(2, 0, 1), 12, id(2, 1, 0), id(2, 1, 1), 13, -1, -1};
  mesh.elements.push_back(w);
  const auto faces = scene::surfaceFaces(mesh);
  EXPECT_EQ(faces.size(), 13u);
  EXPECT_EQ(std::count_if(faces.begin(), faces.end(), [](const auto& f) { return f.size() == 3; }), 2);
}

TEST(ModalModeRender, CalculixBarFirstBendingModeMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  fe::io::ImportRequest req;
  req.mesh = fixture("calculix/bar_modes.inp");
  req.shapes = fixture("calculix/bar_modes.frd");
  const auto model = fe::io::importModel(req);
  ASSERT_EQ(model.modeCount(), 16);
  scene::ModalModeView view;
  view.setMesh(model.mesh);
  EXPECT_EQ(view.faceCount(), 88);  // 4 long sides of 10 x 2 faces, 2 ends of 2 x 2
  view.setMode(model.modes.col(6), "Mode 7: 620.67 Hz (CalculiX)");
  view.setScale(0.1);
  view.setPhase(1.0);
  // The largest displacement is drawn as 10 % of the bar's length (1 m).
  EXPECT_NEAR(view.drawingFactor() * view.maxDisplacement(), 0.1, 1e-12);
  auto image = scene::renderImage(view.renderer(), 800, 450);
  const std::string problem = test::checkAgainstBaseline(image, "modal_bar_bending");
  EXPECT_TRUE(problem.empty()) << problem;
}

}  // namespace
}  // namespace railflex
