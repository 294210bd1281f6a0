#include "ui/scene/track_geometry.h"

#include <array>
#include <cmath>
#include <vector>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace railflex::scene {

namespace {

using Point2 = std::array<double, 2>;  // (y, z) in a section

// Poly data with one normal per point, filled face by face: every face has its own corners, so edges
// are sharp and the shading flat (what the section's straight sides are).
class FlatFaces {
 public:
  FlatFaces() {
    normals_->SetNumberOfComponents(3);
    normals_->SetName("Normals");
  }
  // A planar convex polygon with the outward normal n; its corners are wound counter-clockwise seen
  // from outside whatever order they come in.
  void add(std::span<const std::array<double, 3>> corners, const std::array<double, 3>& n) {
    const auto& a = corners[0];
    const auto& b = corners[1];
    const auto& c = corners[2];
    const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - b[0], c[1] - b[1], c[2] - b[2]};
    const double turn =
        n[0] * (u[1] * v[2] - u[2] * v[1]) + n[1] * (u[2] * v[0] - u[0] * v[2]) + n[2] * (u[0] * v[1] - u[1] * v[0]);
    polys_->InsertNextCell(static_cast<vtkIdType>(corners.size()));
    for (size_t k = 0; k < corners.size(); ++k) {
      const auto& corner = turn >= 0 ? corners[k] : corners[corners.size() - 1 - k];
      polys_->InsertCellPoint(points_->InsertNextPoint(corner.data()));
      normals_->InsertNextTuple(n.data());
    }
  }
  void quad(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
            const std::array<double, 3>& d, const std::array<double, 3>& n) {
    const std::array<std::array<double, 3>, 4> corners{a, b, c, d};
    add(corners, n);
  }
  vtkSmartPointer<vtkPolyData> polyData() {
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points_);
    data->SetPolys(polys_);
    data->GetPointData()->SetNormals(normals_);
    return data;
  }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> polys_;
  vtkNew<vtkFloatArray> normals_;
};

// The section (y, z) swept along x through the stations: one quad per section side and station
// interval, its normal the side's (the section's points run counter-clockwise seen from +x, so the
// outward normal of side a->b is (dz, -dy) normalised). A closed section also joins its last point to its
// first.
void sweep(FlatFaces& faces, std::span<const Point2> section, std::span<const double> stations, double y, bool closed) {
  const size_t sides = closed ? section.size() : section.size() - 1;
  for (size_t k = 0; k < sides; ++k) {
    const Point2& a = section[k];
    const Point2& b = section[(k + 1) % section.size()];
    const double dy = b[0] - a[0], dz = b[1] - a[1], length = std::hypot(dy, dz);
    const std::array<double, 3> n{0.0, dz / length, -dy / length};
    for (size_t i = 0; i + 1 < stations.size(); ++i) {
      const double x0 = stations[i], x1 = stations[i + 1];
      faces.quad({x0, y + a[0], a[1]}, {x0, y + b[0], b[1]}, {x1, y + b[0], b[1]}, {x1, y + a[0], a[1]}, n);
    }
  }
}

// The end faces of a swept section, given as convex pieces (index lists into the section).
void endFaces(FlatFaces& faces, std::span<const Point2> section, std::span<const std::span<const int>> pieces,
              std::span<const double> stations, double y) {
  for (const double end : {-1.0, 1.0}) {
    const double x = end < 0 ? stations.front() : stations.back();
    for (const auto piece : pieces) {
      std::vector<std::array<double, 3>> corners;
      for (const int k : piece)
        corners.push_back({x, y + section[static_cast<size_t>(k)][0], section[static_cast<size_t>(k)][1]});
      faces.add(corners, {end, 0.0, 0.0});
    }
  }
}

void addBox(FlatFaces& f, double x0, double x1, double y0, double y1, double z0, double z1) {
  f.quad({x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}, {-1, 0, 0});
  f.quad({x1, y0, z0}, {x1, y0, z1}, {x1, y1, z1}, {x1, y1, z0}, {1, 0, 0});
  f.quad({x0, y0, z0}, {x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0}, {0, -1, 0});
  f.quad({x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}, {0, 1, 0});
  f.quad({x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}, {0, 0, -1});
  f.quad({x0, y0, z1}, {x0, y1, z1}, {x1, y1, z1}, {x1, y0, z1}, {0, 0, 1});
}

}  // namespace

vtkSmartPointer<vtkPolyData> railSurface(std::span<const double> stations, double y) {
  // Simplified UIC 60 section (y, z) [m], crown at z = 0, counter-clockwise seen from +x.
  static constexpr std::array<Point2, 16> kSection{{
      {-0.075, -0.172},
      {0.075, -0.172},
      {0.075, -0.160},
      {0.012, -0.145},
      {0.008, -0.125},
      {0.008, -0.055},
      {0.034, -0.045},
      {0.036, -0.012},
      {0.030, 0.000},
      {-0.030, 0.000},
      {-0.036, -0.012},
      {-0.034, -0.045},
      {-0.008, -0.055},
      {-0.008, -0.125},
      {-0.012, -0.145},
      {-0.075, -0.160},
  }};
  // Its end face in convex pieces: foot, web, head.
  static constexpr std::array<int, 6> kFoot{0, 1, 2, 3, 14, 15};
  static constexpr std::array<int, 6> kWeb{3, 4, 5, 12, 13, 14};
  static constexpr std::array<int, 8> kHead{5, 6, 7, 8, 9, 10, 11, 12};
  static constexpr std::array<std::span<const int>, 3> kEndPieces{kFoot, kWeb, kHead};
  FlatFaces faces;
  sweep(faces, kSection, stations, y, true);
  endFaces(faces, kSection, kEndPieces, stations, y);
  return faces.polyData();
}

vtkSmartPointer<vtkPolyData> ballastBed(std::span<const double> stations, double top_half_width,
                                        double bottom_half_width) {
  // From the right foot over the top to the left foot (counter-clockwise seen from +x): the upper side
  // is the outward one.
  const std::array<Point2, 4> section{{
      {bottom_half_width, kBallastBottom},
      {top_half_width, kBallastTop},
      {-top_half_width, kBallastTop},
      {-bottom_half_width, kBallastBottom},
  }};
  FlatFaces faces;
  sweep(faces, section, stations, 0.0, false);
  return faces.polyData();
}

vtkSmartPointer<vtkPolyData> sleepers(double x0, double x1, double spacing) {
  FlatFaces faces;
  for (double x = x0 + 0.5 * spacing; x < x1; x += spacing)
    addBox(faces, x - kSleeperHalfWidth, x + kSleeperHalfWidth, -kSleeperHalfLength, kSleeperHalfLength,
           kSleeperTop - kSleeperHeight, kSleeperTop);
  return faces.polyData();
}

vtkSmartPointer<vtkPolyData> railPads(double x0, double x1, double spacing, double half_gauge) {
  FlatFaces faces;
  for (double x = x0 + 0.5 * spacing; x < x1; x += spacing)
    for (const double side : {-1.0, 1.0}) {
      const double y = side * half_gauge;
      addBox(faces, x - 0.09, x + 0.09, y - 0.11, y + 0.11, kSleeperTop - 0.002, kSleeperTop + kPadThickness);
    }
  return faces.polyData();
}

}  // namespace railflex::scene
