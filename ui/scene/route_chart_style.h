#pragma once
// Shared look and small helpers of the route and irregularity charts (VTK charts): axis and title style,
// the palette, and two-column tables fed from vectors.
#include <array>
#include <vector>

#include <vtkSmartPointer.h>

class vtkAxis;
class vtkChartXY;
class vtkPlot;
class vtkTable;

namespace railflex::scene {

using Rgb = std::array<unsigned char, 3>;
inline constexpr Rgb kRouteBlue{31, 119, 180};
inline constexpr Rgb kRouteRed{214, 39, 40};
inline constexpr Rgb kRouteGreen{44, 160, 44};
inline constexpr Rgb kRouteOrange{255, 127, 14};
inline constexpr Rgb kRoutePurple{148, 103, 189};
inline constexpr Rgb kRouteBlack{30, 30, 30};

void styleChartAxis(vtkAxis* axis, const char* title);
void styleChartTitle(vtkChartXY* chart);

// A table of two double columns named x_name and y_name.
vtkSmartPointer<vtkTable> makeXYTable(const char* x_name, const char* y_name);
// Replaces the content of a two-column table (x and y of equal length).
void setXY(vtkTable* table, const std::vector<double>& x, const std::vector<double>& y);

vtkPlot* addLine(vtkChartXY* chart, vtkTable* table, Rgb colour, float width);
// marker_style: vtkPlotPoints::CIRCLE, DIAMOND, ...
vtkPlot* addMarkers(vtkChartXY* chart, vtkTable* table, Rgb colour, int marker_style, float size);

}  // namespace railflex::scene
