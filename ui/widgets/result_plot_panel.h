#pragma once
// Results in the GUI (docs/gui.md "Results"): an open result file as the browser and the plots see it,
// and a plot panel of any channels of any open results against time or as their PSD (log axes), in
// display units, with a legend naming channel and run, a playback time marker, and export of the picture
// (PNG) and of the plotted data (CSV). The channels' data stay in the files: every redraw reads what it
// shows on a worker thread (BackgroundJob) and keeps only the decimated curves the chart draws.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <QString>
#include <QWidget>

#include "ui/widgets/plot_spec.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace railflex::widgets {

class BackgroundJob;
class VtkOpenGLWidget;

class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotPanel(QWidget* parent = nullptr);
  ~PlotPanel() override;

  void addChannel(std::shared_ptr<const OpenResult> result, const std::string& path);
  // How a dropped channel's result id becomes its open result (the main window's list).
  void setResolver(std::function<std::shared_ptr<const OpenResult>(int)> resolver) { resolver_ = std::move(resolver); }
  void clear();
  void setPsd(bool psd);
  bool isPsd() const { return options_.psd; }
  // The units the curves are shown and exported in (Edit > Preferences); redraws.
  void setUnits(results::UnitSystem units);
  results::UnitSystem units() const { return options_.units; }
  // The abscissa of the time view (PlotOptions::x_axis: "", "s" or a channel path; the panel's x choice);
  // redraws.
  void setXAxis(const std::string& x_axis);
  const std::string& xAxis() const { return options_.x_axis; }
  // Everything at once (a restored plot layout); redraws.
  void setOptions(const PlotOptions& options);
  const PlotOptions& options() const { return options_; }
  QComboBox* xAxisChoice() const { return x_choice_; }
  // The PSD settings above the chart (shown in the PSD view): wanted resolution [Hz] (0: automatic), window,
  // frequency range [Hz] (f max 0: up to fs/2).
  QDoubleSpinBox* psdResolutionField() const { return psd_resolution_; }
  QComboBox* psdWindowChoice() const { return psd_window_; }
  QDoubleSpinBox* psdMinField() const { return psd_f_min_; }
  QDoubleSpinBox* psdMaxField() const { return psd_f_max_; }
  // Playback position [s]; NaN hides the marker (also hidden in the PSD view and against another abscissa).
  void setTimeMarker(double t);
  void resetZoom();
  // The picture as shown (PNG, the view's size). Returns an error text, empty on success.
  QString exportPng(const QString& file);
  // The chart as an SVG drawing of the view's size and axis ranges (scene::chartSvg: the curves shown, axes,
  // labels, legend). Returns an error text, empty on success.
  QString exportSvg(const QString& file);
  // The plotted data at full resolution, read and written on the worker; csvExported reports the end.
  void exportCsv(const QString& file);
  // Drops curves of a result that is closed.
  void removeResult(int result_id);
  // A newer read of an open result (same id: a run still writing it): its curves take it and redraw.
  void replaceResult(const std::shared_ptr<const OpenResult>& result);

  const std::vector<PlotCurve>& curves() const { return curves_; }
  const scene::ChartSpec& shownSpec() const { return shown_; }  // what the chart draws (decimated)
  const scene::ChannelChart& chart() const { return chart_; }
  VtkOpenGLWidget* view() const { return view_; }
  bool isBusy() const;  // a redraw or an export is being computed
  QString message() const;

  static constexpr size_t kDisplayPoints = 4000;

 signals:
  void updated();  // the chart shows the current curves
  void csvExported(const QString& file, const QString& error);
  void activated();  // the user worked in this panel: it is the current plot

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void redraw();
  void updateXChoices();   // time, s and the channels of the plotted results
  void updatePsdFields();  // the PSD settings shown as options_ has them
  void takePsdFields();    // options_ from the PSD settings, then a redraw
  void showMarker();

  std::function<std::shared_ptr<const OpenResult>(int)> resolver_;
  std::vector<PlotCurve> curves_;
  PlotOptions options_;
  double marker_ = 0;
  bool has_marker_ = false;
  scene::ChannelChart chart_;
  scene::ChartSpec shown_;
  VtkOpenGLWidget* view_;
  QLabel* message_;
  QComboBox* x_choice_;
  QWidget* psd_bar_;
  QDoubleSpinBox* psd_resolution_;
  QComboBox* psd_window_;
  QDoubleSpinBox* psd_f_min_;
  QDoubleSpinBox* psd_f_max_;
  BackgroundJob* job_;
  BackgroundJob* export_job_;
};

}  // namespace railflex::widgets
