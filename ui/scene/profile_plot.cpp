#include "ui/scene/profile_plot.h"

#include <algorithm>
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

void styleAxis(vtkAxis* axis, const char* title) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(12);
  axis->GetTitleProperties()->BoldOff();
  axis->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  axis->GetLabelProperties()->SetFontSize(11);
  axis->GetLabelProperties()->SetColor(0.15, 0.15, 0.15);
  axis->GetGridPen()->SetColor(215, 218, 224);
}

void addColumns(vtkTable* table, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    vtkNew<vtkDoubleArray> c;
    c->SetName(n);
    table->AddColumn(c);
  }
}

vtkDoubleArray* column(vtkTable* t, int i) {
  return vtkDoubleArray::SafeDownCast(t->GetColumn(i));
}

void styleChart(vtkChartXY* chart, const char* title, const char* y_label) {
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(13);
  chart->GetTitleProperties()->BoldOn();
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(11);
  chart->GetLegend()->GetBrush()->SetColor(255, 255, 255, 210);
  styleAxis(chart->GetAxis(vtkAxis::BOTTOM), "lateral shift y [mm]");
  styleAxis(chart->GetAxis(vtkAxis::LEFT), y_label);
}

vtkPlot* addLine(vtkChartXY* chart, vtkTable* table, int y_column, unsigned char r, unsigned char g, unsigned char b,
                 float width) {
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, y_column);
  line->SetColor(r, g, b, 255);
  line->SetWidth(width);
  return line;
}

}  // namespace

ProfileGeometryPlot::ProfileGeometryPlot() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(matrix_);
  matrix_->SetSize(vtkVector2i(2, 1));
  matrix_->SetBorders(60, 45, 15, 42);
  matrix_->SetGutter(vtkVector2f(70.0f, 30.0f));
  delta_r_chart_ = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(0, 0)));
  angle_chart_ = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(1, 0)));
  styleChart(delta_r_chart_, "Rolling radius difference", "r_left - r_right [mm]");
  styleChart(angle_chart_, "Contact angle", "contact angle [deg]");
  addColumns(delta_r_, {"y", "delta r"});
  addColumns(angle_, {"y", "left wheel", "right wheel"});
  addColumns(delta_r_marker_, {"y", "shift"});
  addColumns(angle_marker_, {"y", "shift"});
  for (vtkTable* m : {delta_r_marker_.Get(), angle_marker_.Get()})
    for (int i = 0; i < 2; ++i) column(m, i)->SetNumberOfValues(2);
  addLine(delta_r_chart_, delta_r_, 1, 31, 119, 180, 2.0f)->SetLegendVisibility(false);
  delta_r_chart_->SetShowLegend(false);  // one curve: the axis title says what it is
  addLine(angle_chart_, angle_, 1, 31, 119, 180, 2.0f);
  addLine(angle_chart_, angle_, 2, 214, 39, 40, 2.0f);
  for (auto [chart, marker] :
       {std::pair{delta_r_chart_.Get(), delta_r_marker_.Get()}, std::pair{angle_chart_.Get(), angle_marker_.Get()}}) {
    vtkPlot* m = addLine(chart, marker, 1, 90, 90, 90, 1.0f);
    m->SetLegendVisibility(false);
    m->SetSelectable(false);
    m->GetPen()->SetLineType(vtkPen::DASH_LINE);
  }
  clear();
}

ProfileGeometryPlot::~ProfileGeometryPlot() = default;

vtkRenderer* ProfileGeometryPlot::renderer() const {
  return view_->GetRenderer();
}

int ProfileGeometryPlot::pointCount() const {
  return static_cast<int>(delta_r_->GetNumberOfRows());
}

void ProfileGeometryPlot::clear() {
  for (vtkTable* t : {delta_r_.Get(), angle_.Get()}) {
    for (vtkIdType i = 0; i < t->GetNumberOfColumns(); ++i) column(t, static_cast<int>(i))->Reset();
    t->Modified();
  }
  for (vtkChartXY* c : {delta_r_chart_.Get(), angle_chart_.Get()})
    for (vtkIdType k = 0; k < c->GetNumberOfPlots(); ++k) c->GetPlot(k)->SetVisible(false);
}

void ProfileGeometryPlot::setFunctions(const contact::ContactGeometryFunctions& f, const std::string& subtitle) {
  clear();
  for (const auto& p : f.points) {
    if (!std::isfinite(p.r_left) || !std::isfinite(p.r_right)) continue;
    column(delta_r_, 0)->InsertNextValue(p.y * 1e3);
    column(delta_r_, 1)->InsertNextValue((p.r_left - p.r_right) * 1e3);
    column(angle_, 0)->InsertNextValue(p.y * 1e3);
    column(angle_, 1)->InsertNextValue(p.angle_left * 180 / M_PI);
    column(angle_, 2)->InsertNextValue(p.angle_right * 180 / M_PI);
  }
  for (vtkTable* t : {delta_r_.Get(), angle_.Get()}) {
    for (vtkIdType i = 0; i < t->GetNumberOfColumns(); ++i) column(t, static_cast<int>(i))->Modified();
    t->Modified();
  }
  const std::string title = subtitle.empty() ? "Rolling radius difference" : "Rolling radius difference\n" + subtitle;
  delta_r_chart_->SetTitle(title);
  const bool drawable = delta_r_->GetNumberOfRows() >= 2;
  for (vtkChartXY* c : {delta_r_chart_.Get(), angle_chart_.Get()}) {
    for (vtkIdType k = 0; k < c->GetNumberOfPlots(); ++k) c->GetPlot(k)->SetVisible(drawable);
    c->RecalculateBounds();
    for (int a : {vtkAxis::LEFT, vtkAxis::BOTTOM}) {
      c->GetAxis(a)->SetBehavior(vtkAxis::AUTO);
      c->GetAxis(a)->AutoScale();
    }
    c->Update();
  }
  setMarker(marker_y_);
}

void ProfileGeometryPlot::placeMarker(vtkChartXY* chart, vtkTable* marker, double y_mm) {
  // The value range of the data, so that the marker does not change the automatic axis range.
  vtkTable* data = chart == delta_r_chart_.Get() ? delta_r_.Get() : angle_.Get();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType i = 1; i < data->GetNumberOfColumns(); ++i) {
    if (column(data, static_cast<int>(i))->GetNumberOfTuples() == 0) continue;
    double r[2];
    column(data, static_cast<int>(i))->GetRange(r);
    lo = std::min(lo, r[0]);
    hi = std::max(hi, r[1]);
  }
  if (!std::isfinite(lo)) lo = hi = 0;
  column(marker, 0)->SetValue(0, y_mm);
  column(marker, 0)->SetValue(1, y_mm);
  column(marker, 1)->SetValue(0, lo);
  column(marker, 1)->SetValue(1, hi);
  column(marker, 0)->Modified();
  column(marker, 1)->Modified();
  marker->Modified();
}

void ProfileGeometryPlot::setMarker(double y) {
  marker_y_ = y;
  placeMarker(delta_r_chart_, delta_r_marker_, y * 1e3);
  placeMarker(angle_chart_, angle_marker_, y * 1e3);
}

}  // namespace railflex::scene
