#pragma once
// The Campbell diagram as a VTK chart: frequency [Hz] against spin speed [rad/s], one line per curve of an
// mbs::CampbellDiagram (core/engine/campbell_study.h), coloured by its number of nodal diameters, forward
// waves solid, backward waves dashed, a legend entry per order and direction. Used by the GUI's Campbell
// page (ui/widgets/campbell_panel.h).
#include <string>

#include <vtkNew.h>

#include "core/engine/campbell_study.h"
#include "ui/scene/route_chart_style.h"

class vtkChartXY;
class vtkContextView;
class vtkRenderer;

namespace railflex::scene {

class CampbellChart {
 public:
  CampbellChart();
  ~CampbellChart();
  CampbellChart(const CampbellChart&) = delete;
  CampbellChart& operator=(const CampbellChart&) = delete;

  // Replaces the curves; max_hz > 0 limits the frequency axis (curves above it are left out).
  void show(const mbs::CampbellDiagram& diagram, double max_hz = 0);
  // No curves, `title` as the chart's title.
  void clear(const std::string& title);

  int curveCount() const { return curves_; }  // lines drawn
  vtkContextView* view() const { return view_; }
  vtkRenderer* renderer() const;
  vtkChartXY* chart() const { return chart_; }

  // The colour of the curves with n nodal diameters (-1: unknown).
  static Rgb colourOf(int nodal_diameters);

 private:
  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartXY> chart_;
  int curves_ = 0;
};

}  // namespace railflex::scene
