#pragma once
// Charts of the track irregularities (VTK charts, no Qt): the four channels against s, and the PSD of
// one channel estimated by Welch's method (core/track/spectrum.h) against the target PSD on log-log
// axes. irregularityPlotData() does the synthesis and the spectral estimate; it can take a while on a
// long route, so the editor calls it on a worker thread and hands the result to setData().
#include <array>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/track/psd.h"
#include "core/track/track_description.h"

class vtkChartMatrix;
class vtkChartXY;
class vtkContextView;
class vtkRenderer;
class vtkTable;

namespace railflex::scene {

struct IrregularityChannelData {
  std::vector<double> omega;       // [rad/m], inside the band
  std::vector<double> psd_signal;  // Welch PSD of the signal [m^2/(rad/m)]
  std::vector<double> psd_target;  // target PSD at omega (empty without a target)
  double rms_signal = 0;           // [m]
  double rms_target = 0;           // sqrt of the band integral of the target [m]
};

struct IrregularityPlotData {
  std::vector<double> s;                     // [m]
  std::array<std::vector<double>, 4> value;  // by track::Channel [m]
  std::array<IrregularityChannelData, 4> channel;
  std::string spectrum;  // name of the target PSD, empty without one
  double length = 0;     // route length [m]
};

// Synthesizes (or reads) the irregularities of `description` along its route and estimates their
// PSDs. Empty data for source "none". At most about `max_points` samples are kept for the s plot (the
// spectra use every sample). Throws InputError (CSV files) or std::invalid_argument.
IrregularityPlotData irregularityPlotData(const track::TrackDescription& description, size_t max_points = 40000);

class RouteIrregularityPlot {
 public:
  RouteIrregularityPlot();
  ~RouteIrregularityPlot();
  RouteIrregularityPlot(const RouteIrregularityPlot&) = delete;
  RouteIrregularityPlot& operator=(const RouteIrregularityPlot&) = delete;

  void setData(const IrregularityPlotData& data);
  // The channel whose PSD the right panel shows.
  void setChannel(track::Channel channel);
  void clear();

  vtkContextView* view() const { return view_; }
  vtkRenderer* renderer() const;

 private:
  void updateSpectrum();
  vtkNew<vtkContextView> view_;
  vtkNew<vtkChartMatrix> matrix_;
  vtkSmartPointer<vtkChartXY> signal_chart_, psd_chart_;
  std::array<vtkSmartPointer<vtkTable>, 4> signal_;
  vtkSmartPointer<vtkTable> psd_signal_, psd_target_;
  IrregularityPlotData data_;
  track::Channel channel_ = track::Channel::Vertical;
};

}  // namespace railflex::scene
