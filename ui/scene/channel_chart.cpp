#include "ui/scene/channel_chart.h"

#include <array>
#include <cmath>
#include <limits>

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "ui/scene/route_chart_style.h"

namespace railflex::scene {

namespace {
constexpr std::array<Rgb, 5> kPalette{kRouteBlue, kRouteRed, kRouteGreen, kRouteOrange, kRoutePurple};
}  // namespace

std::array<unsigned char, 3> curveColour(const ChartCurve& curve, size_t k) {
  const size_t colour = curve.colour >= 0 ? static_cast<size_t>(curve.colour) : k;
  return kPalette[colour % kPalette.size()];
}

ChannelChart::ChannelChart() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(chart_);
  styleChartTitle(chart_);
  chart_->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart_->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart_->GetLegend()->GetLabelProperties()->SetFontSize(12);
  chart_->GetLegend()->GetBrush()->SetColor(255, 255, 255, 220);
}

ChannelChart::~ChannelChart() = default;

vtkRenderer* ChannelChart::renderer() const {
  return view_->GetRenderer();
}

void ChannelChart::show(const ChartSpec& spec) {
  chart_->ClearPlots();
  chart_->SetTitle(spec.title);
  for (const auto& [side, title, log] :
       {std::tuple{vtkAxis::BOTTOM, &spec.x_label, spec.log_x}, std::tuple{vtkAxis::LEFT, &spec.y_label, spec.log_y}}) {
    auto* axis = chart_->GetAxis(side);
    styleChartAxis(axis, title->c_str());
    axis->SetLogScale(log);
    axis->SetBehavior(vtkAxis::AUTO);
  }
  int shown = 0;
  for (size_t k = 0; k < spec.curves.size(); ++k) {
    const auto& curve = spec.curves[k];
    std::vector<double> x, y;  // on log axes without the points that have none there
    for (size_t i = 0; i < curve.x.size() && i < curve.y.size(); ++i)
      if ((!spec.log_x || curve.x[i] > 0) && (!spec.log_y || curve.y[i] > 0)) {
        x.push_back(curve.x[i]);
        y.push_back(curve.y[i]);
      }
    if (x.size() < 2) continue;  // VTK complains about a line of fewer than two points
    auto table = makeXYTable("x", curve.label.c_str());
    setXY(table, x, y);
    vtkPlot* line = addLine(chart_, table, curveColour(curve, k), 2.0f);
    constexpr int kPen[] = {vtkPen::SOLID_LINE, vtkPen::DASH_LINE, vtkPen::DOT_LINE, vtkPen::DASH_DOT_LINE};
    line->GetPen()->SetLineType(kPen[static_cast<int>(curve.style)]);
    ++shown;
  }
  curves_ = shown;
  chart_->SetShowLegend(shown > 0);
  chart_->RecalculateBounds();
  chart_->Update();
  if (has_marker_) setMarker(marker_);
}

int ChannelChart::curveCount() const {
  return curves_;
}

void ChannelChart::setMarker(double x) {
  // The marker is the last plot, after the curves; show() clears it with them.
  const vtkIdType n = chart_->GetNumberOfPlots();
  if (n > curves_) chart_->RemovePlot(n - 1);
  has_marker_ = std::isfinite(x);
  marker_ = x;
  if (!has_marker_ || curves_ == 0) return;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType k = 0; k < curves_; ++k) {
    double bounds[4];
    chart_->GetPlot(k)->GetBounds(bounds);
    lo = std::min(lo, bounds[2]);
    hi = std::max(hi, bounds[3]);
  }
  if (!(lo <= hi)) return;
  auto table = makeXYTable("marker x", "marker");
  setXY(table, {x, x}, {lo, hi});
  vtkPlot* line = addLine(chart_, table, kRouteBlack, 1.0f);
  line->SetLegendVisibility(false);
  line->SetSelectable(false);
}

}  // namespace railflex::scene
