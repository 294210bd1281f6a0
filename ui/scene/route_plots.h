#pragma once
// Charts of a route (VTK charts, no Qt): the plan view x-y of the centre line with the element joints,
// and the curvature and cant diagrams against s. The layout editor shows them; the render tests draw
// the same objects offscreen. Display units: metres in the plan, 1/km for curvature, mm for cant.
#include <cstddef>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/track/alignment.h"

class vtkChartMatrix;
class vtkChartXY;
class vtkContextView;
class vtkRenderer;
class vtkTable;

namespace railflex::scene {

// The route sampled along s for drawing (SI units).
struct RouteSamples {
  std::vector<double> s, x, y, heading, curvature, cant;
  std::vector<double> joint_s;  // s of the segment boundaries, both ends included
  track::TrackPoint end;        // the alignment at its end
};

// Samples every segment at no more than `ds_max` and at least 8 points per segment (curves stay smooth),
// with at most about `max_points` points in all.
RouteSamples sampleRoute(const track::Alignment& alignment, double ds_max = 1.0, size_t max_points = 20000);

// Plan view: the centre line in x-y with equal scales on both axes, joints as markers, start and end
// marked, and an optional highlighted stretch (the selected element).
class RoutePlanPlot {
 public:
  RoutePlanPlot();
  ~RoutePlanPlot();
  RoutePlanPlot(const RoutePlanPlot&) = delete;
  RoutePlanPlot& operator=(const RoutePlanPlot&) = delete;

  void setRoute(const RouteSamples& route);
  void clearRoute();  // an empty plan (the route has problems)
  // Draws [s0, s1] highlighted; s1 <= s0 hides the highlight.
  void setHighlight(double s0, double s1);
  // Lays the axes out for a view of width x height pixels so that one metre has the same length on both.
  void fitEqualAspect(int width, int height);
  // Metres per pixel along x and y of the current layout (equal after fitEqualAspect).
  double metresPerPixelX() const;
  double metresPerPixelY() const;

  vtkContextView* view() const { return view_; }
  vtkRenderer* renderer() const;

 private:
  void updateHighlight();
  vtkNew<vtkContextView> view_;
  vtkSmartPointer<vtkChartXY> chart_;
  vtkSmartPointer<vtkTable> line_, joints_, ends_, highlight_;
  RouteSamples route_;
  double highlight_s0_ = 0, highlight_s1_ = 0;
  int width_ = 800, height_ = 500;
};

// Curvature [1/km] and cant [mm] against s, one panel each, sharing the s range; joints as thin lines.
class RouteDiagramPlot {
 public:
  RouteDiagramPlot();
  ~RouteDiagramPlot();
  RouteDiagramPlot(const RouteDiagramPlot&) = delete;
  RouteDiagramPlot& operator=(const RouteDiagramPlot&) = delete;

  void setRoute(const RouteSamples& route);
  void clearRoute();
  void setHighlight(double s0, double s1);

  vtkContextView* view() const { return view_; }
  vtkRenderer* renderer() const;

 private:
  struct Panel {
    vtkSmartPointer<vtkChartXY> chart;
    vtkSmartPointer<vtkTable> line, highlight, joints;
  };
  void updateHighlight();
  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartMatrix> matrix_;
  Panel panels_[2];
  RouteSamples route_;
  double highlight_s0_ = 0, highlight_s1_ = 0;
};

}  // namespace railflex::scene
