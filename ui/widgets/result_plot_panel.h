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

#include "core/results/result_display.h"
#include "core/results/result_file.h"
#include "ui/scene/channel_chart.h"

class QAction;
class QLabel;

namespace railflex::widgets {

class BackgroundJob;
class VtkOpenGLWidget;

// An open result file. Immutable once loaded; shared by the browser, the plots and their workers (the
// HDF5 library here is built thread-safe, reads from workers are serialized inside it).
struct OpenResult {
  int id = 0;
  std::filesystem::path file;
  QString label;  // the run folder's name (or the file's), names the run in legends
  results::RunInfo info;
  std::vector<results::ChannelInfo> channels;
  std::vector<double> time;  // for the playback slider
  double steps = 0;          // solver steps (0 when the file has none yet)
  std::shared_ptr<const results::ResultFile> reader;

  bool isRunning() const { return info.status == "running"; }
};
// Reads a result file's channel list, run information and time (call on a worker: it touches the disk).
// Throws InputError when it is not a result file.
std::shared_ptr<OpenResult> loadResult(const std::filesystem::path& file, int id);

// MIME type of channels dragged from the browser: lines "<result id>\t<channel path>".
inline constexpr const char* kChannelMime = "application/x-railflex-channels";

struct PlotCurve {
  std::shared_ptr<const OpenResult> result;
  std::string path;
};
// The chart of `curves`: values in display units (results::displayUnit in `units`), each channel in its colour and
// each run in its line style; legend "<path> [unit]", prefixed by the run's label when the curves come
// from more than one run. psd: Welch PSD (results::welch, as `railflex psd`) on log-log axes, each label
// with its rms. max_points > 0 decimates every curve to about that many points (min/max per bucket).
// Reads the files: call on a worker. Throws InputError (e.g. a PSD of non-uniform samples).
scene::ChartSpec plotSpec(const std::vector<PlotCurve>& curves, bool psd, size_t max_points,
                          results::UnitSystem units = results::UnitSystem::Engineering);
// The spec's curves as CSV: one abscissa column when all curves share it, else an (x, y) pair per curve.
std::string chartCsv(const scene::ChartSpec& spec);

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
  bool isPsd() const { return psd_; }
  // The units the curves are shown and exported in (Edit > Preferences); redraws.
  void setUnits(results::UnitSystem units);
  results::UnitSystem units() const { return units_; }
  // Playback position [s]; NaN hides the marker (also hidden in the PSD view).
  void setTimeMarker(double t);
  void resetZoom();
  // The picture as shown (PNG, the view's size). Returns an error text, empty on success.
  QString exportPng(const QString& file);
  // The plotted data at full resolution, read and written on the worker; csvExported reports the end.
  void exportCsv(const QString& file);
  // Drops curves of a result that is closed.
  void removeResult(int result_id);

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

  std::function<std::shared_ptr<const OpenResult>(int)> resolver_;
  std::vector<PlotCurve> curves_;
  bool psd_ = false;
  results::UnitSystem units_ = results::UnitSystem::Engineering;
  double marker_ = 0;
  bool has_marker_ = false;
  scene::ChannelChart chart_;
  scene::ChartSpec shown_;
  VtkOpenGLWidget* view_;
  QLabel* message_;
  BackgroundJob* job_;
  BackgroundJob* export_job_;
};

}  // namespace railflex::widgets
