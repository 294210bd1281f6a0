#include "ui/scene/wheelset_editor_section.h"

#include <algorithm>
#include <limits>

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

namespace railflex::scene {

namespace {

constexpr float kBorderLeft = 62, kBorderBottom = 48, kBorderRight = 18, kBorderTop = 40, kGutter = 64;

void styleAxis(vtkAxis* axis, const char* title) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(12);
  axis->GetTitleProperties()->BoldOff();
  axis->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  axis->GetLabelProperties()->SetFontSize(11);
  axis->GetLabelProperties()->SetColor(0.15, 0.15, 0.15);
  axis->GetGridPen()->SetColor(222, 225, 230);
  axis->SetBehavior(vtkAxis::FIXED);
}

void styleChart(vtkChartXY* chart, const char* title) {
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(13);
  chart->GetTitleProperties()->BoldOn();
  chart->SetShowLegend(false);
  styleAxis(chart->GetAxis(vtkAxis::BOTTOM), "axial position y [mm]");
  styleAxis(chart->GetAxis(vtkAxis::LEFT), "radius r [mm]");
}

void makeColumns(vtkTable* table) {
  for (const char* n : {"y", "r"}) {
    vtkNew<vtkDoubleArray> c;
    c->SetName(n);
    table->AddColumn(c);
  }
}

void resize(vtkTable* t, int n) {
  for (int c = 0; c < 2; ++c) vtkDoubleArray::SafeDownCast(t->GetColumn(c))->SetNumberOfTuples(n);
}

void set(vtkTable* t, int i, double y, double r) {
  vtkDoubleArray::SafeDownCast(t->GetColumn(0))->SetValue(i, y);
  vtkDoubleArray::SafeDownCast(t->GetColumn(1))->SetValue(i, r);
}

// Outline, running surfaces and taping-line marks in one chart.
void addPlots(vtkChartXY* chart, vtkTable* outline, vtkTable* left, vtkTable* right, vtkTable* taping, bool markers) {
  vtkPlot* body = chart->AddPlot(vtkChart::LINE);
  body->SetInputData(outline, 0, 1);
  body->SetColor(45, 62, 85, 255);
  body->SetWidth(1.6f);
  for (vtkTable* profile : {left, right}) {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(profile, 0, 1);
    line->SetColor(214, 39, 40, 255);
    line->SetWidth(3.5f);
    if (markers) {
      auto* points = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
      points->SetInputData(profile, 0, 1);
      points->SetColor(214, 39, 40, 255);
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(6.0f);
    }
  }
  auto* tape = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
  tape->SetInputData(taping, 0, 1);
  tape->SetColor(31, 119, 180, 255);
  tape->SetMarkerStyle(vtkPlotPoints::DIAMOND);
  tape->SetMarkerSize(9.0f);
}

// Ranges of `chart` so that one mm is as long on both axes, centred on bounds (y0, y1, r0, r1).
void fitEqual(vtkChartXY* chart, const double* b, double width_px, double height_px) {
  const double pad = 0.06;
  double dy = (b[1] - b[0]) * (1 + 2 * pad), dr = (b[3] - b[2]) * (1 + 2 * pad);
  const double scale = std::max(dy / std::max(width_px, 10.0), dr / std::max(height_px, 10.0));  // mm per px
  dy = scale * width_px;
  dr = scale * height_px;
  const double yc = 0.5 * (b[0] + b[1]), rc = 0.5 * (b[2] + b[3]);
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(yc - 0.5 * dy, yc + 0.5 * dy);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(rc - 0.5 * dr, rc + 0.5 * dr);
}

}  // namespace

WheelsetSectionPlot::WheelsetSectionPlot() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(matrix_);
  matrix_->SetSize(vtkVector2i(3, 1));
  matrix_->SetBorders(kBorderLeft, kBorderBottom, kBorderRight, kBorderTop);
  matrix_->SetGutter(vtkVector2f(kGutter, 30.0f));
  matrix_->SetChartSpan(vtkVector2i(0, 0), vtkVector2i(2, 1));
  section_chart_ = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(0, 0)));
  wheel_chart_ = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(2, 0)));
  for (vtkTable* t : {outline_.Get(), profile_left_.Get(), profile_right_.Get(), taping_.Get()}) makeColumns(t);
  styleChart(section_chart_, "Half cross-section");
  styleChart(wheel_chart_, "Left wheel");
  addPlots(section_chart_, outline_, profile_left_, profile_right_, taping_, false);
  addPlots(wheel_chart_, outline_, profile_left_, profile_right_, taping_, true);
  clear("no wheelset");
}

WheelsetSectionPlot::~WheelsetSectionPlot() = default;

vtkRenderer* WheelsetSectionPlot::renderer() const {
  return view_->GetRenderer();
}

void WheelsetSectionPlot::setOutline(const fe::SectionOutline& outline, double nominal_radius, double tape_distance) {
  const int n = static_cast<int>(outline.points.size());
  resize(outline_, n > 0 ? n + 1 : 0);
  double b[4] = {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 0.0,
                 -std::numeric_limits<double>::max()};
  for (int i = 0; i <= n && n > 0; ++i) {
    const auto& p = outline.points[i % n];
    set(outline_, i, 1e3 * p.x(), 1e3 * p.y());
    b[0] = std::min(b[0], 1e3 * p.x());
    b[1] = std::max(b[1], 1e3 * p.x());
    b[3] = std::max(b[3], 1e3 * p.y());
  }
  vtkTable* profiles[2] = {profile_left_, profile_right_};
  double d[4] = {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 0.0, b[3]};
  for (int w = 0; w < 2; ++w) {
    const std::vector<int> none;
    const auto& ids = w < static_cast<int>(outline.profile_points.size()) ? outline.profile_points[w] : none;
    resize(profiles[w], static_cast<int>(ids.size()));
    for (size_t i = 0; i < ids.size(); ++i) {
      const auto& p = outline.points[ids[i]];
      set(profiles[w], static_cast<int>(i), 1e3 * p.x(), 1e3 * p.y());
      if (w == 0) {
        d[0] = std::min(d[0], 1e3 * p.x());
        d[1] = std::max(d[1], 1e3 * p.x());
      }
    }
  }
  // Detail: the left end of the axle (journal, collar, seat) with the wheel, to just past the flange.
  d[0] = std::min(d[0] - 40.0, b[0]);
  d[1] = d[1] + 40.0;
  resize(taping_, 2);
  set(taping_, 0, -500.0 * tape_distance, 1e3 * nominal_radius);
  set(taping_, 1, 500.0 * tape_distance, 1e3 * nominal_radius);
  std::copy(b, b + 4, bounds_);
  std::copy(d, d + 4, detail_);
  for (vtkTable* t : {outline_.Get(), profile_left_.Get(), profile_right_.Get(), taping_.Get()}) t->Modified();
  section_chart_->SetTitle("Half cross-section (profile on the rims in red)");
  wheel_chart_->SetTitle("Left wheel: profile nodes");
}

void WheelsetSectionPlot::clear(const std::string& message) {
  for (vtkTable* t : {outline_.Get(), profile_left_.Get(), profile_right_.Get(), taping_.Get()}) {
    resize(t, 0);
    t->Modified();
  }
  section_chart_->SetTitle(message);
  wheel_chart_->SetTitle("");
}

void WheelsetSectionPlot::fitAxes(int width_px, int height_px) {
  // Three columns with a gutter between each: the section spans two (and the gutter between them).
  const double column = (width_px - kBorderLeft - kBorderRight - 2 * kGutter) / 3.0;
  const double inner_h = height_px - kBorderBottom - kBorderTop;
  fitEqual(section_chart_, bounds_, 2 * column + kGutter, inner_h);
  fitEqual(wheel_chart_, detail_, column, inner_h);
}

int WheelsetSectionPlot::outlinePointCount() const {
  return static_cast<int>(outline_->GetNumberOfRows());
}

int WheelsetSectionPlot::profilePointCount() const {
  return static_cast<int>(profile_left_->GetNumberOfRows() + profile_right_->GetNumberOfRows());
}

}  // namespace railflex::scene
