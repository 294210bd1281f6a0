#pragma once
// A publication chart of result channels (VTK charts, white background, axis titles with units, a legend):
// several curves against a common abscissa, linear axes for time series or log-log axes for spectra. Used
// by `railflex plot` (offscreen PNG) and by any view that wants the same picture.
#include <array>
#include <string>
#include <vector>

#include <vtkNew.h>

class vtkChartXY;
class vtkContextView;
class vtkRenderer;

namespace railflex::scene {

enum class LineStyle { Solid, Dash, Dot, DashDot };

struct ChartCurve {
  std::string label;
  std::vector<double> x, y;
  int colour = -1;  // palette index; < 0: the curve's own index
  LineStyle style = LineStyle::Solid;
};

struct ChartSpec {
  std::string title;
  std::string x_label, y_label;  // with units, e.g. "time t [s]", "PSD [m^2/Hz]"
  bool log_x = false, log_y = false;
  std::vector<ChartCurve> curves;
};

// The colour a curve is drawn in (its palette index, or its own index k when it has none): the chart's and the
// SVG export's (chart_svg.h).
std::array<unsigned char, 3> curveColour(const ChartCurve& curve, size_t k);

class ChannelChart {
 public:
  ChannelChart();
  ~ChannelChart();
  ChannelChart(const ChannelChart&) = delete;
  ChannelChart& operator=(const ChannelChart&) = delete;

  // Replaces the chart's curves. On log axes the points with x <= 0 or y <= 0 are left out.
  void show(const ChartSpec& spec);
  // A vertical line at abscissa x over the value range (a playback time); NaN hides it. Kept across show().
  void setMarker(double x);
  // Plotted curves (those with at least two points on the chart's axes).
  int curveCount() const;
  vtkRenderer* renderer() const;
  vtkContextView* view() const { return view_; }
  vtkChartXY* chart() const { return chart_; }

 private:
  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartXY> chart_;
  double marker_ = 0;
  bool has_marker_ = false;
  int curves_ = 0;
};

}  // namespace railflex::scene
