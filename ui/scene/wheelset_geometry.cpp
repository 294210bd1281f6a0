#include "ui/scene/wheelset_geometry.h"

#include <array>
#include <vector>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCylinderSource.h>
#include <vtkLinearExtrusionFilter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkRotationalExtrusionFilter.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

namespace railflex::scene {

namespace {

struct ProfilePoint {
  double a;  // axial coordinate from the contact point, positive outwards (away from the track centre)
  double r;  // radius
};

// Smooth normals but keep the sharp edges between faces of the section.
vtkSmartPointer<vtkPolyData> withNormals(vtkPolyData* input, double feature_angle) {
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(input);
  normals->SetFeatureAngle(feature_angle);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->Update();
  return normals->GetOutput();
}

vtkSmartPointer<vtkPolyData> transformed(vtkPolyData* input, vtkTransform* transform) {
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetInputData(input);
  filter->SetTransform(transform);
  filter->Update();
  return filter->GetOutput();
}

// Half section of a wheel (rim with tread and flange, web, hub) as a closed outline in (a, r).
std::vector<ProfilePoint> wheelSection(double r0, double conicity) {
  const double axle_r = 0.085;
  auto tread = [&](double a) { return ProfilePoint{a, r0 - conicity * a}; };
  return {
      {-0.095, axle_r},  // hub, inner face
      {0.045, axle_r},   // hub, outer face
      {0.045, 0.125},
      {0.005, 0.150},  // web, outer side
      {0.005, r0 - 0.060},
      {0.065, r0 - 0.060},  // rim, outer face
      {0.065, r0 - conicity * 0.060 - 0.006},
      tread(0.060),  // outer chamfer
      tread(0.030),
      tread(0.0),     // contact point
      tread(-0.025),  // flange root
      {-0.035, r0 + 0.006},
      {-0.043, r0 + 0.018},
      {-0.050, r0 + 0.026},  // flange tip
      {-0.056, r0 + 0.028},
      {-0.062, r0 + 0.025},
      {-0.068, r0 + 0.014},
      {-0.070, r0 + 0.002},  // back of flange
      {-0.070, r0 - 0.060},  // rim, inner face
      {-0.025, r0 - 0.060},
      {-0.025, 0.150},  // web, inner side
      {-0.060, 0.135},
      {-0.095, 0.120},
  };
}

}  // namespace

vtkSmartPointer<vtkPolyData> wheelSurface(double r0, double conicity, double y_contact, bool left) {
  // The section lies in the x-z plane (x = radius, z = axial) and is swept about z.
  const auto section = wheelSection(r0, conicity);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const auto n = static_cast<vtkIdType>(section.size());
  for (const auto& p : section) points->InsertNextPoint(p.r, 0.0, p.a);
  lines->InsertNextCell(n + 1);
  for (vtkIdType i = 0; i < n; ++i) lines->InsertCellPoint(i);
  lines->InsertCellPoint(0);
  vtkNew<vtkPolyData> outline;
  outline->SetPoints(points);
  outline->SetLines(lines);

  vtkNew<vtkRotationalExtrusionFilter> sweep;
  sweep->SetInputData(outline);
  sweep->SetResolution(96);
  sweep->SetAngle(360.0);
  sweep->CappingOff();
  sweep->Update();

  // Axial z to the wheelset's y: outwards is +y for the left wheel, -y for the right one.
  vtkNew<vtkTransform> place;
  place->PostMultiply();
  place->RotateX(left ? -90.0 : 90.0);
  place->Translate(0.0, left ? y_contact : -y_contact, 0.0);
  auto surface = transformed(sweep->GetOutput(), place);
  return withNormals(surface, 40.0);
}

vtkSmartPointer<vtkPolyData> axleSurface(double length) {
  vtkNew<vtkAppendPolyData> parts;
  auto add = [&](double radius, double height, double y) {
    vtkNew<vtkCylinderSource> cylinder;  // along y, centred at the origin
    cylinder->SetRadius(radius);
    cylinder->SetHeight(height);
    cylinder->SetResolution(48);
    cylinder->SetCenter(0.0, y, 0.0);
    cylinder->Update();
    parts->AddInputData(cylinder->GetOutput());
  };
  add(0.080, length, 0.0);
  const double journal = 0.19;
  add(0.065, journal, 0.5 * (length + journal));
  add(0.065, journal, -0.5 * (length + journal));
  parts->Update();
  return withNormals(parts->GetOutput(), 60.0);
}

}  // namespace railflex::scene
