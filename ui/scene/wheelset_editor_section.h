#pragma once
// The wheelset editor's section view: the half cross-section outline (fe::wheelsetOutline, axial y /
// radial r) as a VTK chart, with the running surfaces on the rims highlighted, next to a detail of the
// left wheel (hub, web, rim) with the profile points as markers. Axes in mm at equal scale. VTK only, no Qt.
#include <string>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/fe/wheelset_mesh.h"

class vtkChartMatrix;
class vtkChartXY;
class vtkContextView;
class vtkRenderer;
class vtkTable;

namespace railflex::scene {

class WheelsetSectionPlot {
 public:
  WheelsetSectionPlot();
  ~WheelsetSectionPlot();
  WheelsetSectionPlot(const WheelsetSectionPlot&) = delete;
  WheelsetSectionPlot& operator=(const WheelsetSectionPlot&) = delete;

  // Draws the outline; `nominal_radius` [m] and `tape_distance` [m] place the taping-line marks.
  void setOutline(const fe::SectionOutline& outline, double nominal_radius, double tape_distance);
  // Empties the curves and shows `message` as the title (e.g. "invalid geometry: see Problems").
  void clear(const std::string& message);
  // Sets the axis ranges for equal scale in a view of this size [px].
  void fitAxes(int width_px, int height_px);

  vtkContextView* view() const { return view_; }
  vtkRenderer* renderer() const;
  int outlinePointCount() const;  // points of the drawn outline (0 when cleared)
  int profilePointCount() const;  // highlighted running-surface points (both wheels)

 private:
  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartMatrix> matrix_;
  vtkSmartPointer<vtkChartXY> section_chart_, wheel_chart_;
  vtkNew<vtkTable> outline_, profile_left_, profile_right_, taping_;
  double bounds_[4] = {-1, 1, 0, 0.5};  // y_min, y_max, r_min, r_max [mm] of the whole section
  double detail_[4] = {-1, 0, 0, 0.5};  // the same for the left wheel
};

}  // namespace railflex::scene
