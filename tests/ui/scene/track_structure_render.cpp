// Render tests of the layout editor's VTK pictures: the elastic track in 3D with the static deflection
// line under two wheel loads, the plan view and the curvature / cant diagrams of the methods paper's
// route, and the irregularity charts; offscreen snapshots compared with tests/baselines/ (docs/gui.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/track/elastic_track.h"
#include "core/track/track_description.h"
#include "ui/image_compare.h"
#include "ui/scene/route_irregularity_plot.h"
#include "ui/scene/route_plots.h"
#include "ui/scene/snapshot.h"
#include "ui/scene/track_structure_view.h"

namespace railflex {
namespace {

// Methods paper route (DESIGN.md section 6): straight 10 m, transition 50 m, R = 300 m curve of 200 m
// with 100 mm cant, transition 50 m, straight 1000 m.
track::RouteSpec paperRoute() {
  track::RouteSpec r;
  r.elements = {{track::RouteElementType::Straight, 10, 0, true, 0, 0, 0},
                {track::RouteElementType::Transition, 50, 0, true, 0, 0, 0},
                {track::RouteElementType::Curve, 200, 300, true, 0.1, 0.0, 0},
                {track::RouteElementType::Transition, 50, 0, true, 0, 0, 0},
                {track::RouteElementType::Straight, 1000, 0, true, 0, 0, 0}};
  return r;
}

TEST(TrackStructureRender, StaticDeflectionUnderTwoWheelLoadsMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  track::ElasticTrackSpec spec;  // defaults: 60E1 on pads, 80 sleepers at 0.6 m, 4 elements per bay
  spec.sleepers = 40;
  const track::ElasticTrack elastic(spec, 1.5);
  const double x_load = 11.7;  // a sleeper bay middle, 2.5 m axle spacing
  const auto q = scene::staticDeflection(elastic, {{x_load, 100e3}, {x_load + 2.5, 100e3}});
  const auto d = scene::deflectionOf(elastic, q);
  ASSERT_EQ(d.rail[0].size(), static_cast<size_t>(elastic.railNodes()));
  ASSERT_EQ(d.sleeper.size(), 40u);
  // The deflection line: down under the wheels, by the order of a millimetre (static receptance about
  // 1e-8 m/N per rail, docs/track.md), symmetric in the rails, decayed at the section ends.
  const auto node = static_cast<size_t>(std::lround(x_load / spec.element_length));
  EXPECT_LT(d.rail[0][node], -0.6e-3);
  EXPECT_GT(d.rail[0][node], -2.0e-3);
  EXPECT_NEAR(d.rail[0][node], d.rail[1][node], 1e-9);
  EXPECT_LT(std::abs(d.rail[0].front()), 0.02 * std::abs(d.rail[0][node]));

  const auto route = paperRoute();
  const auto alignment = track::buildAlignment(route);
  scene::TrackStructureScene view;
  view.build(spec, alignment, 40.0, route.rail_distance);  // in the entry transition: curving and canting
  EXPECT_EQ(view.railNodes(), elastic.railNodes());
  view.setDeflection(d, 200.0);
  view.setCaption("Static deflection under 2 x 100 kN per rail, drawn x200");
  EXPECT_NEAR(view.maxDeflection(), std::max(std::abs(d.rail[0][node]), std::abs(d.rail[0][node + 16])), 0.2e-3);
  view.resetCamera(x_load + 1.25);
  auto image = scene::renderImage(view.renderer(), 640, 360);
  const std::string problem = test::checkAgainstBaseline(image, "track_structure_deflection");
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(TrackStructureRender, PlanViewOfThePaperRouteMatchesBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto alignment = track::buildAlignment(paperRoute());
  const auto samples = scene::sampleRoute(alignment);
  EXPECT_NEAR(samples.s.back(), 1310.0, 1e-9);
  EXPECT_EQ(samples.joint_s.size(), 6u);
  scene::RoutePlanPlot plan;
  plan.setRoute(samples);
  plan.setHighlight(60.0, 260.0);  // the curve
  plan.fitEqualAspect(640, 420);
  // Equal scales: the same metres per pixel on both axes, and the whole route in view.
  EXPECT_NEAR(plan.metresPerPixelX() / plan.metresPerPixelY(), 1.0, 1e-12);
  EXPECT_GT(plan.metresPerPixelY() * (420 - 92), samples.end.y);
  auto image = scene::renderImage(plan.renderer(), 640, 420);
  const std::string problem = test::checkAgainstBaseline(image, "route_plan_paper");
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(TrackStructureRender, CurvatureAndCantDiagramsMatchBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  const auto alignment = track::buildAlignment(paperRoute());
  scene::RouteDiagramPlot diagrams;
  diagrams.setRoute(scene::sampleRoute(alignment));
  diagrams.setHighlight(60.0, 260.0);
  auto image = scene::renderImage(diagrams.renderer(), 640, 400);
  const std::string problem = test::checkAgainstBaseline(image, "route_diagrams_paper");
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(TrackStructureRender, IrregularitiesAndTheirPsdMatchBaseline) {
  ASSERT_TRUE(scene::haveDisplay()) << "render tests need an X display: run under xvfb-run";
  track::TrackDescription d;
  d.route = paperRoute();
  d.irregularities.source = track::IrregularitySource::Psd;
  d.irregularities.spectrum = "ore_b176_high";
  const auto data = scene::irregularityPlotData(d);
  ASSERT_FALSE(data.s.empty());
  const auto& v = data.channel[0];
  ASSERT_FALSE(v.omega.empty());
  // The generated signal follows its target: RMS within 15 % on 1.3 km (docs/track.md section 3.4).
  EXPECT_NEAR(v.rms_signal / v.rms_target, 1.0, 0.15);
  scene::RouteIrregularityPlot plot;
  plot.setData(data);
  plot.setChannel(track::Channel::Vertical);
  auto image = scene::renderImage(plot.renderer(), 900, 340);
  const std::string problem = test::checkAgainstBaseline(image, "route_irregularities_paper");
  EXPECT_TRUE(problem.empty()) << problem;
}

}  // namespace
}  // namespace railflex
