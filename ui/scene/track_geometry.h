#pragma once
// Surface geometry of the track in the developed frame (x along the track, y to the left, z up from the
// rail crown), as VTK poly data that a route then warps (RouteMap::warp): rails and ballast are swept
// along stations (a route bends them there), sleepers and pads are boxes. Each part of a whole track is
// one poly data written directly (no VTK source per piece): a 100 m track is built in a few milliseconds,
// since the 3D view rebuilds it on the GUI thread on every edit.
#include <span>

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace railflex::scene {

// The section heights of the drawn track [m]: rail (crown to foot), pad, sleeper and ballast levels.
inline constexpr double kRailHeight = 0.172;
inline constexpr double kPadThickness = 0.01;
inline constexpr double kSleeperTop = -kRailHeight - kPadThickness;
inline constexpr double kBallastTop = kSleeperTop - 0.16;
inline constexpr double kBallastBottom = -0.75;
inline constexpr double kSleeperHeight = 0.22;
inline constexpr double kSleeperHalfLength = 1.3;
inline constexpr double kSleeperHalfWidth = 0.13;

// A rail (simplified UIC 60 section, end faces closed) centred at lateral position y, through the
// increasing `stations` x (at least two).
vtkSmartPointer<vtkPolyData> railSurface(std::span<const double> stations, double y);

// The trapezoidal ballast bed (top and both slopes) through `stations`.
vtkSmartPointer<vtkPolyData> ballastBed(std::span<const double> stations, double top_half_width,
                                        double bottom_half_width);

// The sleepers from x0 to x1 at `spacing` (the first half a spacing after x0).
vtkSmartPointer<vtkPolyData> sleepers(double x0, double x1, double spacing);

// The rail pads on those sleepers under both rails (at +-half_gauge).
vtkSmartPointer<vtkPolyData> railPads(double x0, double x1, double spacing, double half_gauge);

}  // namespace railflex::scene
