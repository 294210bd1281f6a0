#pragma once
// Contact-geometry functions of a wheel / rail pair as VTK charts: rolling radius difference
// Delta r = r_left - r_right [mm] and the contact angles of both wheels [deg] against the lateral shift
// of the wheelset [mm], with a marker at the shift shown in the profile view. VTK only, no Qt.
#include <string>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/contact/conicity.h"

class vtkChartMatrix;
class vtkChartXY;
class vtkContextView;
class vtkRenderer;
class vtkTable;

namespace railflex::scene {

class ProfileGeometryPlot {
 public:
  ProfileGeometryPlot();
  ~ProfileGeometryPlot();
  ProfileGeometryPlot(const ProfileGeometryPlot&) = delete;
  ProfileGeometryPlot& operator=(const ProfileGeometryPlot&) = delete;

  // Replaces the curves. `subtitle` goes into the Delta r panel's title (e.g. the equivalent conicity).
  void setFunctions(const contact::ContactGeometryFunctions& f, const std::string& subtitle);
  void clear();
  // Vertical marker at lateral shift y [m].
  void setMarker(double y);

  vtkContextView* view() const { return view_; }
  vtkRenderer* renderer() const;
  int pointCount() const;

 private:
  void placeMarker(vtkChartXY* chart, vtkTable* marker, double y_mm);

  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartMatrix> matrix_;
  vtkSmartPointer<vtkChartXY> delta_r_chart_, angle_chart_;
  vtkNew<vtkTable> delta_r_, angle_, delta_r_marker_, angle_marker_;
  double marker_y_ = 0;
};

}  // namespace railflex::scene
