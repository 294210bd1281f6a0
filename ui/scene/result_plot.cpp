#include "ui/scene/result_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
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
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

namespace railflex::scene {

namespace {

constexpr std::array<std::array<unsigned char, 3>, 6> kPalette{{
    {31, 119, 180},
    {214, 39, 40},
    {44, 160, 44},
    {255, 127, 14},
    {148, 103, 189},
    {23, 190, 207},
}};

void styleAxis(vtkAxis* axis, const std::string& title) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(13);
  axis->GetTitleProperties()->BoldOff();
  axis->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  axis->GetLabelProperties()->SetFontSize(12);
  axis->GetLabelProperties()->SetColor(0.15, 0.15, 0.15);
  axis->GetGridPen()->SetColor(215, 218, 224);
}

}  // namespace

std::vector<PlotPanel> standardPanels(const std::vector<engine::Channel>& channels,
                                      const std::vector<std::string>& wheelset_names, results::UnitSystem units) {
  const auto length = results::displayUnit("m", units);
  const auto force = results::displayUnit("N", units);
  PlotPanel lateral{"Lateral displacement of the wheelsets", "y [" + length.unit + "]", {}};
  PlotPanel normal{"Wheel-rail normal forces", "N [" + force.unit + "]", {}};
  for (const auto& name : wheelset_names) {
    const int y = engine::findChannel(channels, "/" + name + "/y");
    if (y >= 0) lateral.series.push_back({name + " y", y, length.scale});
    for (const char* side : {"left", "right"}) {
      const int fn = engine::findChannel(channels, "/" + name + "/contact/" + side + "/fn");
      if (fn >= 0) normal.series.push_back({name + " " + side, fn, force.scale});
    }
  }
  std::vector<PlotPanel> panels;
  for (auto* p : {&lateral, &normal})
    if (!p->series.empty()) panels.push_back(std::move(*p));
  return panels;
}

ResultPlot::ResultPlot() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(matrix_);
  matrix_->SetGutter(vtkVector2f(70.0f, 40.0f));
}

ResultPlot::~ResultPlot() = default;

std::vector<PlotPanel> ResultPlot::panels() const {
  std::vector<PlotPanel> out;
  for (const auto& p : panels_) out.push_back(p.spec);
  return out;
}

vtkRenderer* ResultPlot::renderer() const {
  return view_->GetRenderer();
}

void ResultPlot::configure(std::vector<PlotPanel> panels, double end_time) {
  end_time_ = end_time > 0 ? end_time : 1.0;
  panels_.clear();
  matrix_->SetSize(vtkVector2i(0, 0));
  const int n = std::max<int>(1, static_cast<int>(panels.size()));
  matrix_->SetSize(vtkVector2i(n, 1));
  matrix_->SetBorders(70, 50, 20, 30);
  for (int i = 0; i < static_cast<int>(panels.size()); ++i) {
    Panel p;
    p.spec = std::move(panels[static_cast<size_t>(i)]);
    p.chart = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(i, 0)));
    p.chart->ClearPlots();
    p.chart->SetTitle(p.spec.title);
    p.chart->GetTitleProperties()->SetFontSize(14);
    p.chart->GetTitleProperties()->BoldOn();
    p.chart->SetShowLegend(true);
    p.chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    p.chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    p.chart->GetLegend()->GetLabelProperties()->SetFontSize(12);
    p.chart->GetLegend()->GetBrush()->SetColor(255, 255, 255, 200);
    styleAxis(p.chart->GetAxis(vtkAxis::BOTTOM), "time t [s]");
    styleAxis(p.chart->GetAxis(vtkAxis::LEFT), p.spec.y_label);
    auto* time_axis = p.chart->GetAxis(vtkAxis::BOTTOM);
    time_axis->SetBehavior(vtkAxis::FIXED);
    time_axis->SetRange(0.0, end_time_);

    p.table = vtkSmartPointer<vtkTable>::New();
    auto add_column = [&](const std::string& name) {
      vtkNew<vtkDoubleArray> column;
      column->SetName(name.c_str());
      p.table->AddColumn(column);
      p.columns.push_back(column);
    };
    add_column("time");
    for (const auto& s : p.spec.series) add_column(s.label);
    for (size_t k = 0; k < p.spec.series.size(); ++k) {
      vtkPlot* line = p.chart->AddPlot(vtkChart::LINE);
      line->SetInputData(p.table, 0, static_cast<vtkIdType>(k + 1));
      const auto& c = kPalette[k % kPalette.size()];
      line->SetColor(c[0], c[1], c[2], 255);
      line->SetWidth(2.0);
    }
    // Playback marker: a two-point vertical line, hidden until used.
    p.marker = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> mx, my;
    mx->SetName("marker t");
    my->SetName("marker");
    mx->SetNumberOfValues(2);
    my->SetNumberOfValues(2);
    mx->Fill(0.0);
    my->Fill(0.0);
    p.marker->AddColumn(mx);
    p.marker->AddColumn(my);
    vtkPlot* marker = p.chart->AddPlot(vtkChart::LINE);
    marker->SetInputData(p.marker, 0, 1);
    marker->SetColor(90, 90, 90, 255);
    marker->SetWidth(1.0);
    marker->SetLegendVisibility(false);
    marker->SetVisible(false);
    marker->SetSelectable(false);
    panels_.push_back(std::move(p));
  }
  refresh();
}

void ResultPlot::clear() {
  for (auto& p : panels_) {
    for (auto* c : p.columns) c->Reset();
    p.table->Modified();
  }
  setTimeMarker(-1);
  refresh();
}

void ResultPlot::append(double t, std::span<const double> values) {
  for (auto& p : panels_) {
    p.columns[0]->InsertNextValue(t);
    for (size_t k = 0; k < p.spec.series.size(); ++k) {
      const auto& s = p.spec.series[k];
      const double v = s.channel >= 0 && static_cast<size_t>(s.channel) < values.size()
                           ? s.scale * values[static_cast<size_t>(s.channel)]
                           : std::numeric_limits<double>::quiet_NaN();
      p.columns[k + 1]->InsertNextValue(v);
    }
  }
}

void ResultPlot::refresh() {
  for (auto& p : panels_) {
    for (auto* c : p.columns) c->Modified();
    p.table->Modified();
    // Value axis: the data range with a margin, so that a flat line stays readable.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t k = 1; k < p.columns.size(); ++k) {
      double r[2];
      if (p.columns[k]->GetNumberOfTuples() == 0) continue;
      p.columns[k]->GetRange(r);
      lo = std::min(lo, r[0]);
      hi = std::max(hi, r[1]);
    }
    // A line of fewer than two points makes VTK complain at every paint.
    const bool drawable = p.columns[0]->GetNumberOfTuples() >= 2;
    for (vtkIdType k = 0; k < static_cast<vtkIdType>(p.spec.series.size()); ++k)
      p.chart->GetPlot(k)->SetVisible(drawable);
    auto* axis = p.chart->GetAxis(vtkAxis::LEFT);
    p.chart->SetShowLegend(drawable);
    if (std::isfinite(lo) && std::isfinite(hi)) {
      const double span = std::max(hi - lo, 1e-6 * std::max(1.0, std::abs(hi)));
      axis->SetBehavior(vtkAxis::FIXED);
      axis->SetRange(lo - 0.08 * span, hi + 0.08 * span);
      axis->AutoScale();
    }
    p.chart->Update();
  }
  setTimeMarker(-2);  // re-fit the marker to the new value range
}

void ResultPlot::setTimeMarker(double t) {
  if (t == -2) t = marker_time_;
  marker_time_ = t;
  for (auto& p : panels_) {
    vtkPlot* marker = p.chart->GetPlot(p.chart->GetNumberOfPlots() - 1);
    // A chart with no visible plot draws no axes: until there are data, the marker stands on
    // the value axis (t = 0), where it coincides with the axis line.
    const bool empty = p.columns[0]->GetNumberOfTuples() < 2;
    if (t < 0 && !empty) {
      marker->SetVisible(false);
      continue;
    }
    const double t_drawn = t < 0 ? 0.0 : t;
    auto* axis = p.chart->GetAxis(vtkAxis::LEFT);
    auto* x = vtkDoubleArray::SafeDownCast(p.marker->GetColumn(0));
    auto* y = vtkDoubleArray::SafeDownCast(p.marker->GetColumn(1));
    x->SetValue(0, t_drawn);
    x->SetValue(1, t_drawn);
    y->SetValue(0, axis->GetMinimum());
    y->SetValue(1, axis->GetMaximum());
    x->Modified();
    y->Modified();
    p.marker->Modified();
    marker->SetVisible(true);
  }
}

size_t ResultPlot::sampleCount() const {
  return panels_.empty() ? 0 : static_cast<size_t>(panels_.front().columns[0]->GetNumberOfTuples());
}

}  // namespace railflex::scene
