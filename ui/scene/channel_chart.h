#pragma once
// A publication chart of result channels (VTK charts, white background, axis titles with units, a legend):
// several curves against a common abscissa, linear axes for time series or log-log axes for spectra. Used
// by `railflex plot` (offscreen PNG) and by any view that wants the same picture.
#include <string>
#include <vector>

#include <vtkNew.h>

class vtkChartXY;
class vtkContextView;
class vtkRenderer;

namespace railflex::scene {

struct ChartCurve {
  std::string label;
  std::vector<double> x, y;
};

struct ChartSpec {
  std::string title;
  std::string x_label, y_label;  // with units, e.g. "time t [s]", "PSD [m^2/Hz]"
  bool log_x = false, log_y = false;
  std::vector<ChartCurve> curves;
};

class ChannelChart {
 public:
  ChannelChart();
  ~ChannelChart();
  ChannelChart(const ChannelChart&) = delete;
  ChannelChart& operator=(const ChannelChart&) = delete;

  // Replaces the chart's curves. On log axes the points with x <= 0 or y <= 0 are left out.
  void show(const ChartSpec& spec);
  vtkRenderer* renderer() const;

 private:
  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartXY> chart_;
};

}  // namespace railflex::scene
