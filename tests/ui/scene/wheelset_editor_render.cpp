// Render test of the wheelset editor's section view: the half cross-section outline of
// tests/data/fe/wheelset_coarse.json (the paper-size wheelset of bench_fe_wheelset.cpp) with the running
// surfaces highlighted and the left-wheel detail, against tests/baselines/wheelset_editor_section_coarse.png
// (run under xvfb-run).
#include <gtest/gtest.h>

#include "core/fe/wheelset_geometry.h"
#include "core/fe/wheelset_mesh.h"
#include "ui/image_compare.h"
#include "ui/scene/snapshot.h"
#include "ui/scene/wheelset_editor_section.h"

namespace railflex {
namespace {

TEST(WheelsetEditorRender, SectionOutlineWithProfilesMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto g = fe::readWheelsetFile(std::string(RAILFLEX_SOURCE_DIR) + "/tests/data/fe/wheelset_coarse.json");
  const auto outline = fe::wheelsetOutline(g);
  scene::WheelsetSectionPlot plot;
  plot.setOutline(outline, g.wheel.nominal_radius, g.wheel.tape_distance);
  EXPECT_EQ(plot.outlinePointCount(), static_cast<int>(outline.points.size()) + 1);
  EXPECT_EQ(plot.profilePointCount(), 30);  // the file's 15 profile points on each wheel
  plot.fitAxes(1000, 360);
  auto image = scene::renderImage(plot.renderer(), 1000, 360);
  const std::string problem = test::checkAgainstBaseline(image, "wheelset_editor_section_coarse");
  EXPECT_TRUE(problem.empty()) << problem;
}

}  // namespace
}  // namespace railflex
