#include "ui/scene/campbell_chart.h"

#include <algorithm>
#include <array>
#include <set>

#include <fmt/format.h>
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

namespace railflex::scene {

CampbellChart::CampbellChart() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(chart_);
  styleChartTitle(chart_);
  chart_->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart_->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart_->GetLegend()->GetLabelProperties()->SetFontSize(11);
  chart_->GetLegend()->GetBrush()->SetColor(255, 255, 255, 225);
  styleChartAxis(chart_->GetAxis(vtkAxis::BOTTOM), "spin speed Omega [rad/s]");
  styleChartAxis(chart_->GetAxis(vtkAxis::LEFT), "frequency [Hz]");
  clear("Campbell diagram");
}

CampbellChart::~CampbellChart() = default;

vtkRenderer* CampbellChart::renderer() const {
  return view_->GetRenderer();
}

Rgb CampbellChart::colourOf(int n) {
  static constexpr std::array<Rgb, 8> palette{kRouteBlack,  kRouteBlue,   kRouteRed,        kRouteGreen,
                                              kRouteOrange, kRoutePurple, Rgb{140, 86, 75}, Rgb{227, 119, 194}};
  if (n < 0) return Rgb{127, 127, 127};
  return palette[static_cast<size_t>(n) % palette.size()];
}

void CampbellChart::clear(const std::string& title) {
  chart_->ClearPlots();
  chart_->SetTitle(title);
  chart_->SetShowLegend(false);
  curves_ = 0;
  chart_->Update();
}

void CampbellChart::show(const mbs::CampbellDiagram& d, double max_hz) {
  chart_->ClearPlots();
  curves_ = 0;
  chart_->SetTitle(d.frame == mbs::CampbellFrame::Fixed ? "Campbell diagram, non-rotating frame"
                                                        : "Campbell diagram, rotating (wheelset) frame");
  // Points in ascending speed (the diagram keeps the order the speeds were given in).
  std::vector<size_t> order(d.speeds.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return d.speeds[a] < d.speeds[b]; });
  // Drawn (and so listed in the legend) by order n, then standing, forward, backward.
  auto rank = [](mbs::WaveDirection w) {
    return w == mbs::WaveDirection::Standing ? 0 : w == mbs::WaveDirection::Forward ? 1 : 2;
  };
  std::vector<size_t> drawing(d.curves.size());
  for (size_t i = 0; i < drawing.size(); ++i) drawing[i] = i;
  std::stable_sort(drawing.begin(), drawing.end(), [&](size_t a, size_t b) {
    const auto& ca = d.curves[a];
    const auto& cb = d.curves[b];
    return std::pair(ca.nodal_diameters, rank(ca.wave)) < std::pair(cb.nodal_diameters, rank(cb.wave));
  });
  std::set<std::pair<int, int>> in_legend;
  double top = 0;
  for (size_t i : drawing) {
    const auto& c = d.curves[i];
    std::vector<double> x, y;
    for (size_t k : order) {
      x.push_back(d.speeds[k]);
      y.push_back(c.frequencies_hz[k]);
    }
    if (max_hz > 0 && *std::min_element(y.begin(), y.end()) > max_hz) continue;
    top = std::max(top, *std::max_element(y.begin(), y.end()));
    std::string label =
        c.nodal_diameters < 0 ? std::string("modes (n unknown)") : fmt::format("n = {}", c.nodal_diameters);
    const bool backward = c.wave == mbs::WaveDirection::Backward;
    if (c.nodal_diameters > 0 && c.wave != mbs::WaveDirection::Standing) label += backward ? " backward" : " forward";
    if (x.size() == 1) {  // one speed: a short horizontal tick, so the frequency shows
      x.push_back(x[0] + 1e-3);
      y.push_back(y[0]);
    }
    auto table = makeXYTable("Omega", label.c_str());
    setXY(table, x, y);
    vtkPlot* line = addLine(chart_, table, colourOf(c.nodal_diameters), backward ? 1.6f : 2.0f);
    if (backward) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    line->SetLegendVisibility(in_legend.insert({c.nodal_diameters, rank(c.wave)}).second);
    ++curves_;
  }
  auto* bottom = chart_->GetAxis(vtkAxis::BOTTOM);
  auto* left = chart_->GetAxis(vtkAxis::LEFT);
  bottom->SetBehavior(vtkAxis::AUTO);
  // Frequencies from 0, up to max_hz or a little above the highest curve.
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(0, max_hz > 0 ? max_hz : std::max(1.0, 1.05 * top));
  chart_->SetShowLegend(curves_ > 0);
  chart_->RecalculateBounds();
  chart_->Update();
}

}  // namespace railflex::scene
