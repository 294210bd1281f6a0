#pragma once
// The irregularities page of the track layout editor: source, spectrum, band, seed ... in a property tree,
// and the synthesized irregularities against s with the PSD of one channel (Welch) against its target on
// log-log axes. The synthesis of a long route takes a while, so it runs on a worker thread; the GUI thread
// never waits for it and stale results (the track changed meanwhile) are dropped.
#include <memory>
#include <string>

#include <QTimer>
#include <QWidget>

#include "ui/scene/route_irregularity_plot.h"

class QComboBox;
class QLabel;

namespace railflex::widgets {

class BackgroundJob;
class TrackDocument;
class TrackPropertyPanel;
class VtkOpenGLWidget;

class TrackIrregularityPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TrackIrregularityPanel(TrackDocument* document, QWidget* parent = nullptr);
  ~TrackIrregularityPanel() override;

  void refresh();  // after a document change: properties now, plots soon (debounced, off the GUI thread)
  bool isBusy() const { return busy_ || timer_.isActive(); }
  const scene::IrregularityPlotData& data() const { return data_; }
  TrackPropertyPanel* properties() const { return properties_; }
  VtkOpenGLWidget* plotView() const { return view_; }
  QLabel* statusLabel() const { return status_; }

 signals:
  void statusMessage(const QString& text);
  void updated();  // new plot data arrived (or the source is none)

 private:
  struct Result;
  void start();
  void onResult(const std::shared_ptr<Result>& result);

  TrackDocument* document_;
  TrackPropertyPanel* properties_;
  QComboBox* channel_;
  QLabel* status_;
  QLabel* help_;
  VtkOpenGLWidget* view_;
  scene::RouteIrregularityPlot plot_;
  scene::IrregularityPlotData data_;
  QTimer timer_;
  BackgroundJob* job_;  // one synthesis at a time; a newer one supersedes it
  std::string computed_key_;
  bool busy_ = false;
};

}  // namespace railflex::widgets
