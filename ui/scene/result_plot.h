#pragma once
// Time plots of run channels (VTK charts): one chart per panel, channels plotted against time in
// display units (mm, kN). Fed sample by sample while a run goes, or all at once for playback.
#include <span>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/engine/channel.h"
#include "core/results/result_display.h"

class vtkChartMatrix;
class vtkChartXY;
class vtkContextView;
class vtkDoubleArray;
class vtkPlot;
class vtkRenderer;
class vtkTable;

namespace railflex::scene {

struct PlotSeries {
  std::string label;
  int channel = -1;    // index in the model's channels
  double scale = 1.0;  // SI value times scale = plotted value
};

struct PlotPanel {
  std::string title;
  std::string y_label;  // with unit, e.g. "y [mm]"
  std::vector<PlotSeries> series;
};

// The standard panels of a run: lateral displacement of every wheelset and the wheel-rail normal forces,
// in `units` (mm and kN, or m and N). Series whose channel is missing are left out.
std::vector<PlotPanel> standardPanels(const std::vector<engine::Channel>& channels,
                                      const std::vector<std::string>& wheelset_names,
                                      results::UnitSystem units = results::UnitSystem::Engineering);

class ResultPlot {
 public:
  ResultPlot();
  ~ResultPlot();
  ResultPlot(const ResultPlot&) = delete;
  ResultPlot& operator=(const ResultPlot&) = delete;

  // Replaces the panels; the time axis spans [0, end_time].
  void configure(std::vector<PlotPanel> panels, double end_time);
  void clear();  // removes the data, keeps the panels
  void append(double t, std::span<const double> values);
  // Marks the data modified and rescales the value axes; call after a batch of appends.
  void refresh();
  // A vertical line at time t (playback position); t < 0 hides it (-2: keep the current one).
  void setTimeMarker(double t);

  size_t sampleCount() const;
  std::vector<PlotPanel> panels() const;  // as configured
  vtkContextView* view() const { return view_; }
  vtkRenderer* renderer() const;

 private:
  struct Panel {
    PlotPanel spec;
    vtkSmartPointer<vtkChartXY> chart;
    vtkSmartPointer<vtkTable> table;
    std::vector<vtkDoubleArray*> columns;  // owned by the table; [0] is time
    vtkSmartPointer<vtkTable> marker;
  };
  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartMatrix> matrix_;
  std::vector<Panel> panels_;
  double end_time_ = 1.0;
  double marker_time_ = -1;  // playback marker position, < 0 hidden
};

}  // namespace railflex::scene
