#include "ui/scene/route_chart_style.h"

#include <algorithm>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

namespace railflex::scene {

void styleChartAxis(vtkAxis* axis, const char* title) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(13);
  axis->GetTitleProperties()->BoldOff();
  axis->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  axis->GetLabelProperties()->SetFontSize(12);
  axis->GetLabelProperties()->SetColor(0.15, 0.15, 0.15);
  axis->GetGridPen()->SetColor(215, 218, 224);
}

void styleChartTitle(vtkChartXY* chart) {
  chart->GetTitleProperties()->SetFontSize(14);
  chart->GetTitleProperties()->BoldOn();
  chart->GetTitleProperties()->SetColor(0.08, 0.1, 0.14);
}

vtkSmartPointer<vtkTable> makeXYTable(const char* x_name, const char* y_name) {
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const char* name : {x_name, y_name}) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
  }
  return table;
}

void setXY(vtkTable* table, const std::vector<double>& x, const std::vector<double>& y) {
  auto* cx = vtkDoubleArray::SafeDownCast(table->GetColumn(0));
  auto* cy = vtkDoubleArray::SafeDownCast(table->GetColumn(1));
  const auto n = static_cast<vtkIdType>(std::min(x.size(), y.size()));
  cx->SetNumberOfValues(n);
  cy->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    cx->SetValue(i, x[static_cast<size_t>(i)]);
    cy->SetValue(i, y[static_cast<size_t>(i)]);
  }
  cx->Modified();
  cy->Modified();
  table->Modified();
}

vtkPlot* addLine(vtkChartXY* chart, vtkTable* table, Rgb colour, float width) {
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 1);
  line->SetColor(colour[0], colour[1], colour[2], 255);
  line->SetWidth(width);
  return line;
}

vtkPlot* addMarkers(vtkChartXY* chart, vtkTable* table, Rgb colour, int marker_style, float size) {
  vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
  points->SetInputData(table, 0, 1);
  points->SetColor(colour[0], colour[1], colour[2], 255);
  if (auto* p = vtkPlotPoints::SafeDownCast(points)) {
    p->SetMarkerStyle(marker_style);
    p->SetMarkerSize(size);
  }
  return points;
}

}  // namespace railflex::scene
