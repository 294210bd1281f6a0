#include "ui/scene/vehicle_glyphs.h"

#include <cmath>
#include <numbers>

#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <Eigen/Geometry>

namespace railflex::scene {

namespace {

constexpr int kCoilPoints = 160;       // points of a coil polyline
constexpr double kCoilTurns = 7.0;     // turns between the straight end pieces
constexpr double kCoilRadius = 0.045;  // [m]
constexpr double kEndShare = 0.12;     // straight share at each end of a coil

// Two unit vectors perpendicular to the unit vector e.
void perpendiculars(const Eigen::Vector3d& e, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d helper = std::abs(e.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  u = e.cross(helper).normalized();
  v = e.cross(u);
}

int pointCount(GlyphShape shape) {
  switch (shape) {
    case GlyphShape::Coil:
      return kCoilPoints;
    case GlyphShape::Damper:
      return 2;
    case GlyphShape::CoilAndDamper:
      return kCoilPoints + 2;
    default:
      return 0;
  }
}

// Coil from a to b over points [first, first + count).
void setCoil(const Eigen::Vector3d& a, const Eigen::Vector3d& b, vtkPoints* points, int first, int count) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  const Eigen::Vector3d e = length > 1e-9 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d u, v;
  perpendiculars(e, u, v);
  for (int i = 0; i < count; ++i) {
    const double s = static_cast<double>(i) / (count - 1);
    Eigen::Vector3d p = a + s * d;
    if (s > kEndShare && s < 1.0 - kEndShare) {
      const double phase = 2.0 * std::numbers::pi * kCoilTurns * (s - kEndShare) / (1.0 - 2.0 * kEndShare);
      p += kCoilRadius * (std::cos(phase) * u + std::sin(phase) * v);
    }
    points->SetPoint(first + i, p.x(), p.y(), p.z());
  }
}

}  // namespace

GlyphShape forceElementShape(const std::string& type, double stiffness, double damping) {
  if (type == "point_to_point") return stiffness == 0.0 && damping > 0.0 ? GlyphShape::Damper : GlyphShape::Coil;
  if (type == "series_spring_damper") return GlyphShape::CoilAndDamper;
  if (type == "bushing") return GlyphShape::Cube;
  return GlyphShape::Block;  // friction damper, bump stop, types added later
}

bool isLineGlyph(GlyphShape shape) {
  return pointCount(shape) > 0;
}

vtkSmartPointer<vtkPolyData> makeLineGlyph(GlyphShape shape) {
  const int n = pointCount(shape);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(n);
  for (int i = 0; i < n; ++i) points->SetPoint(i, 0, 0, 0);
  vtkNew<vtkCellArray> lines;
  const int coil = shape == GlyphShape::Damper ? 0 : kCoilPoints;
  if (coil) {
    lines->InsertNextCell(coil);
    for (int i = 0; i < coil; ++i) lines->InsertCellPoint(i);
  }
  if (shape != GlyphShape::Coil) {
    lines->InsertNextCell(2);
    lines->InsertCellPoint(coil);
    lines->InsertCellPoint(coil + 1);
  }
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

void poseLineGlyph(GlyphShape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, vtkPolyData* glyph) {
  vtkPoints* points = glyph->GetPoints();
  switch (shape) {
    case GlyphShape::Coil:
      setCoil(a, b, points, 0, kCoilPoints);
      break;
    case GlyphShape::Damper:
      points->SetPoint(0, a.x(), a.y(), a.z());
      points->SetPoint(1, b.x(), b.y(), b.z());
      break;
    case GlyphShape::CoilAndDamper: {
      // Spring on the first half, damper body on the second.
      const Eigen::Vector3d m = 0.5 * (a + b);
      setCoil(a, m, points, 0, kCoilPoints);
      points->SetPoint(kCoilPoints, m.x(), m.y(), m.z());
      points->SetPoint(kCoilPoints + 1, b.x(), b.y(), b.z());
      break;
    }
    default:
      return;
  }
  points->Modified();
}

vtkSmartPointer<vtkPolyData> makeMarkerGlyph(GlyphShape shape) {
  if (shape == GlyphShape::Ball) {
    vtkNew<vtkSphereSource> ball;
    ball->SetRadius(0.045);
    ball->SetThetaResolution(20);
    ball->SetPhiResolution(14);
    ball->Update();
    return ball->GetOutput();
  }
  vtkNew<vtkCubeSource> cube;
  if (shape == GlyphShape::Cube)
    cube->SetBounds(-0.045, 0.045, -0.045, 0.045, -0.045, 0.045);
  else
    cube->SetBounds(-0.06, 0.06, -0.035, 0.035, -0.08, 0.08);
  cube->Update();
  return cube->GetOutput();
}

}  // namespace railflex::scene
