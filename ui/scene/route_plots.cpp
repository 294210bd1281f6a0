#include "ui/scene/route_plots.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "ui/scene/route_chart_style.h"

namespace railflex::scene {

namespace {

// Plan view margins around the axes [px]: room for tick labels, axis titles and the chart title.
constexpr int kPlanLeft = 78, kPlanBottom = 52, kPlanRight = 24, kPlanTop = 40;

}  // namespace

RouteSamples sampleRoute(const track::Alignment& a, double ds_max, size_t max_points) {
  RouteSamples r;
  const double length = a.length();
  const double ds = std::max(ds_max, length / static_cast<double>(std::max<size_t>(max_points, 16)));
  auto add = [&](double s) {
    const track::TrackPoint p = a.evaluate(s);
    r.s.push_back(s);
    r.x.push_back(p.x);
    r.y.push_back(p.y);
    r.heading.push_back(p.heading);
    r.curvature.push_back(p.curvature);
    r.cant.push_back(p.cant);
  };
  const auto& segments = a.segments();
  for (size_t i = 0; i < segments.size(); ++i) {
    const double s0 = a.segmentStart(i), len = segments[i].length;
    const int n = std::max(8, static_cast<int>(std::ceil(len / ds)));
    r.joint_s.push_back(s0);
    for (int j = i == 0 ? 0 : 1; j <= n; ++j) add(j == n ? s0 + len : s0 + len * j / n);
  }
  r.joint_s.push_back(length);
  r.end = a.evaluate(length);
  return r;
}

// ---------------------------------------------------------------------------------------------------------
RoutePlanPlot::RoutePlanPlot() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  chart_ = vtkSmartPointer<vtkChartXY>::New();
  view_->GetScene()->AddItem(chart_);
  chart_->SetTitle("Plan view of the centre line");
  styleChartTitle(chart_);
  styleChartAxis(chart_->GetAxis(vtkAxis::BOTTOM), "x [m]");
  styleChartAxis(chart_->GetAxis(vtkAxis::LEFT), "y [m]");
  chart_->SetLayoutStrategy(vtkChart::AXES_TO_RECT);
  chart_->SetShowLegend(true);
  chart_->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
  chart_->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart_->GetLegend()->GetLabelProperties()->SetFontSize(12);
  chart_->GetLegend()->GetBrush()->SetColor(255, 255, 255, 220);

  line_ = makeXYTable("x", "centre line");
  highlight_ = makeXYTable("x", "selected element");
  joints_ = makeXYTable("x", "element joints");
  ends_ = makeXYTable("x", "start, end");
  addLine(chart_, line_, kRouteBlue, 2.5);
  addLine(chart_, highlight_, kRouteOrange, 6.0);
  addMarkers(chart_, joints_, {40, 40, 40}, vtkPlotPoints::CIRCLE, 7.0);
  addMarkers(chart_, ends_, kRouteRed, vtkPlotPoints::DIAMOND, 11.0);
  for (vtkIdType k = 0; k < chart_->GetNumberOfPlots(); ++k) chart_->GetPlot(k)->SetVisible(false);
  fitEqualAspect(width_, height_);
}

RoutePlanPlot::~RoutePlanPlot() = default;

vtkRenderer* RoutePlanPlot::renderer() const {
  return view_->GetRenderer();
}

void RoutePlanPlot::setRoute(const RouteSamples& route) {
  route_ = route;
  setXY(line_, route.x, route.y);
  std::vector<double> jx, jy;
  for (size_t i = 1; i + 1 < route.joint_s.size(); ++i) {
    const auto it = std::lower_bound(route.s.begin(), route.s.end(), route.joint_s[i] - 1e-9);
    const auto k = static_cast<size_t>(
        std::min<std::ptrdiff_t>(it - route.s.begin(), static_cast<std::ptrdiff_t>(route.s.size()) - 1));
    jx.push_back(route.x[k]);
    jy.push_back(route.y[k]);
  }
  setXY(joints_, jx, jy);
  if (!route.x.empty()) setXY(ends_, {route.x.front(), route.x.back()}, {route.y.front(), route.y.back()});
  chart_->GetPlot(0)->SetVisible(route.s.size() >= 2);
  chart_->GetPlot(2)->SetVisible(!jx.empty());
  chart_->GetPlot(3)->SetVisible(!route.x.empty());
  updateHighlight();
  fitEqualAspect(width_, height_);
}

void RoutePlanPlot::clearRoute() {
  setRoute({});
}

void RoutePlanPlot::setHighlight(double s0, double s1) {
  highlight_s0_ = s0;
  highlight_s1_ = s1;
  updateHighlight();
}

void RoutePlanPlot::updateHighlight() {
  std::vector<double> x, y;
  if (highlight_s1_ > highlight_s0_)
    for (size_t k = 0; k < route_.s.size(); ++k)
      if (route_.s[k] >= highlight_s0_ - 1e-9 && route_.s[k] <= highlight_s1_ + 1e-9) {
        x.push_back(route_.x[k]);
        y.push_back(route_.y[k]);
      }
  setXY(highlight_, x, y);
  chart_->GetPlot(1)->SetVisible(x.size() >= 2);
}

void RoutePlanPlot::fitEqualAspect(int width, int height) {
  width_ = std::max(width, kPlanLeft + kPlanRight + 20);
  height_ = std::max(height, kPlanBottom + kPlanTop + 20);
  const double pw = width_ - kPlanLeft - kPlanRight, ph = height_ - kPlanBottom - kPlanTop;
  chart_->SetSize(vtkRectf(kPlanLeft, kPlanBottom, static_cast<float>(pw), static_cast<float>(ph)));
  double x0 = 0, x1 = 100, y0 = -50, y1 = 50;
  if (!route_.x.empty()) {
    x0 = *std::min_element(route_.x.begin(), route_.x.end());
    x1 = *std::max_element(route_.x.begin(), route_.x.end());
    y0 = *std::min_element(route_.y.begin(), route_.y.end());
    y1 = *std::max_element(route_.y.begin(), route_.y.end());
  }
  // Metres per pixel: the larger of both directions, with a margin; then centre both ranges.
  const double span = std::max({x1 - x0, y1 - y0, 1.0});
  const double m_per_px = 1.08 * std::max({(x1 - x0) / pw, (y1 - y0) / ph, 0.02 * span / std::min(pw, ph)});
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  auto* bottom = chart_->GetAxis(vtkAxis::BOTTOM);
  auto* left = chart_->GetAxis(vtkAxis::LEFT);
  bottom->SetBehavior(vtkAxis::FIXED);
  left->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(cx - 0.5 * m_per_px * pw, cx + 0.5 * m_per_px * pw);
  left->SetRange(cy - 0.5 * m_per_px * ph, cy + 0.5 * m_per_px * ph);
  chart_->Update();
}

double RoutePlanPlot::metresPerPixelX() const {
  auto* axis = chart_->GetAxis(vtkAxis::BOTTOM);
  return (axis->GetMaximum() - axis->GetMinimum()) / (width_ - kPlanLeft - kPlanRight);
}

double RoutePlanPlot::metresPerPixelY() const {
  auto* axis = chart_->GetAxis(vtkAxis::LEFT);
  return (axis->GetMaximum() - axis->GetMinimum()) / (height_ - kPlanBottom - kPlanTop);
}

// ---------------------------------------------------------------------------------------------------------
RouteDiagramPlot::RouteDiagramPlot() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(matrix_);
  matrix_->SetSize(vtkVector2i(1, 2));
  matrix_->SetBorders(78, 48, 24, 30);
  matrix_->SetGutter(vtkVector2f(30.0f, 72.0f));
  const char* titles[2] = {"Curvature", "Cant (positive lifts the right rail)"};
  const char* labels[2] = {"curvature [1/km]", "cant [mm]"};
  for (int i = 0; i < 2; ++i) {
    Panel& p = panels_[i];
    // Row 1 of the matrix is the top one: curvature above cant.
    p.chart = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(0, 1 - i)));
    p.chart->SetTitle(titles[i]);
    styleChartTitle(p.chart);
    styleChartAxis(p.chart->GetAxis(vtkAxis::BOTTOM), "s [m]");
    styleChartAxis(p.chart->GetAxis(vtkAxis::LEFT), labels[i]);
    p.line = makeXYTable("s", labels[i]);
    p.highlight = makeXYTable("s", "selected element");
    p.joints = makeXYTable("s", "element joints");
    addLine(p.chart, p.line, i == 0 ? kRouteBlue : kRouteGreen, 2.5);
    addLine(p.chart, p.highlight, kRouteOrange, 5.0);
    addMarkers(p.chart, p.joints, {40, 40, 40}, vtkPlotPoints::CIRCLE, 6.0);
    for (vtkIdType k = 0; k < p.chart->GetNumberOfPlots(); ++k) {
      p.chart->GetPlot(k)->SetVisible(false);
      p.chart->GetPlot(k)->SetLegendVisibility(false);
    }
  }
}

RouteDiagramPlot::~RouteDiagramPlot() = default;

vtkRenderer* RouteDiagramPlot::renderer() const {
  return view_->GetRenderer();
}

void RouteDiagramPlot::setRoute(const RouteSamples& route) {
  route_ = route;
  for (int i = 0; i < 2; ++i) {
    Panel& p = panels_[i];
    const auto& source = i == 0 ? route.curvature : route.cant;
    std::vector<double> v(source.size());
    for (size_t k = 0; k < v.size(); ++k) v[k] = 1e3 * source[k];  // 1/m -> 1/km, m -> mm
    setXY(p.line, route.s, v);
    std::vector<double> js, jv;
    for (double s : route.joint_s) {
      const auto it = std::lower_bound(route.s.begin(), route.s.end(), s - 1e-9);
      if (it == route.s.end()) continue;
      js.push_back(s);
      jv.push_back(v[static_cast<size_t>(it - route.s.begin())]);
    }
    setXY(p.joints, js, jv);
    p.chart->GetPlot(0)->SetVisible(route.s.size() >= 2);
    p.chart->GetPlot(2)->SetVisible(!js.empty());
    auto* bottom = p.chart->GetAxis(vtkAxis::BOTTOM);
    bottom->SetBehavior(vtkAxis::FIXED);
    bottom->SetRange(0.0, route.s.empty() ? 1.0 : std::max(route.s.back(), 1.0));
    // Value axis with a margin, and zero always in view.
    double lo = 0, hi = 0;
    for (double x : v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    const double span = std::max(hi - lo, 1e-3);
    auto* left = p.chart->GetAxis(vtkAxis::LEFT);
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(lo - 0.12 * span, hi + 0.12 * span);
    left->AutoScale();
  }
  updateHighlight();
}

void RouteDiagramPlot::clearRoute() {
  setRoute({});
}

void RouteDiagramPlot::setHighlight(double s0, double s1) {
  highlight_s0_ = s0;
  highlight_s1_ = s1;
  updateHighlight();
}

void RouteDiagramPlot::updateHighlight() {
  for (int i = 0; i < 2; ++i) {
    Panel& p = panels_[i];
    const auto& source = i == 0 ? route_.curvature : route_.cant;
    std::vector<double> s, v;
    if (highlight_s1_ > highlight_s0_)
      for (size_t k = 0; k < route_.s.size(); ++k)
        if (route_.s[k] >= highlight_s0_ - 1e-9 && route_.s[k] <= highlight_s1_ + 1e-9) {
          s.push_back(route_.s[k]);
          v.push_back(1e3 * source[k]);
        }
    setXY(p.highlight, s, v);
    p.chart->GetPlot(1)->SetVisible(s.size() >= 2);
    p.chart->Update();
  }
}

}  // namespace railflex::scene
