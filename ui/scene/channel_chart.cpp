#include "ui/scene/channel_chart.h"

#include <array>

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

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

void styleAxis(vtkAxis* axis, const std::string& title, bool log) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(14);
  axis->GetTitleProperties()->BoldOff();
  axis->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  axis->GetLabelProperties()->SetFontSize(12);
  axis->GetLabelProperties()->SetColor(0.15, 0.15, 0.15);
  axis->GetGridPen()->SetColor(215, 218, 224);
  axis->SetLogScale(log);
  axis->SetBehavior(vtkAxis::AUTO);
}

}  // namespace

ChannelChart::ChannelChart() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(chart_);
  chart_->GetTitleProperties()->SetFontSize(16);
  chart_->GetTitleProperties()->BoldOn();
  chart_->SetShowLegend(true);
  chart_->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart_->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart_->GetLegend()->GetLabelProperties()->SetFontSize(13);
  chart_->GetLegend()->GetBrush()->SetColor(255, 255, 255, 220);
}

ChannelChart::~ChannelChart() = default;

vtkRenderer* ChannelChart::renderer() const {
  return view_->GetRenderer();
}

void ChannelChart::show(const ChartSpec& spec) {
  chart_->ClearPlots();
  chart_->SetTitle(spec.title);
  styleAxis(chart_->GetAxis(vtkAxis::BOTTOM), spec.x_label, spec.log_x);
  styleAxis(chart_->GetAxis(vtkAxis::LEFT), spec.y_label, spec.log_y);
  for (size_t k = 0; k < spec.curves.size(); ++k) {
    const auto& curve = spec.curves[k];
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(curve.label.c_str());
    for (size_t i = 0; i < curve.x.size() && i < curve.y.size(); ++i) {
      if ((spec.log_x && !(curve.x[i] > 0)) || (spec.log_y && !(curve.y[i] > 0))) continue;
      x->InsertNextValue(curve.x[i]);
      y->InsertNextValue(curve.y[i]);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    if (x->GetNumberOfTuples() < 2) continue;  // VTK complains about a line of fewer than two points
    vtkPlot* line = chart_->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const auto& c = kPalette[k % kPalette.size()];
    line->SetColor(c[0], c[1], c[2], 255);
    line->SetWidth(2.0);
  }
  chart_->SetShowLegend(spec.curves.size() > 1 || !spec.curves.empty());
  chart_->RecalculateBounds();
  chart_->Update();
}

}  // namespace railflex::scene
