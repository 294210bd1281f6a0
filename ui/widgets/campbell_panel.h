#pragma once
// The Campbell diagram of a reduced elastic body (engine::CampbellStudy, docs/methods/campbell.md) as a
// page of the GUI: frequency against spin speed for a speed range (from, to, points), in the rotating
// (wheelset) frame or the non-rotating one, drawn by scene::CampbellChart. The study (the engine's body and
// the nodal-diameter analysis) and each diagram are computed on a worker thread (BackgroundJob, Serial: a
// newer request waits for the running one and supersedes it), so the GUI never waits. Used in the wheelset
// editor (its Campbell tab, on the last reduction or any .rfmodal opened) and as the modal import wizard's
// last page.
#include <memory>
#include <optional>

#include <QWidget>

#include "core/engine/campbell_study.h"
#include "core/fe/rfmodal.h"
#include "ui/scene/campbell_chart.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace railflex::widgets {

class BackgroundJob;
class VtkOpenGLWidget;

class CampbellPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CampbellPanel(QWidget* parent = nullptr);
  ~CampbellPanel() override;

  // The body to study (null: none) and how the status line names it. Discards the previous diagram.
  void setBody(std::shared_ptr<const fe::ModalBody> body, const QString& source);
  const std::shared_ptr<const fe::ModalBody>& body() const { return body_; }
  // Reads an .rfmodal file on the worker and then computes; the error shows in the status line.
  void openFile(const QString& file);

  void setSpeedRange(double from, double to, int points);  // [rad/s]
  std::vector<double> speeds() const;
  void setFrame(mbs::CampbellFrame frame);
  mbs::CampbellFrame frame() const;
  void setMaxFrequency(double hz);  // 0: all curves

  // Starts the computation on the worker; false without a body or with a bad speed range (status says why).
  bool compute();
  bool isComputing() const;
  // The last diagram delivered (of the current body), or nullopt.
  const std::optional<mbs::CampbellDiagram>& diagram() const { return diagram_; }

  QString statusText() const;
  VtkOpenGLWidget* view() const { return view_; }
  const scene::CampbellChart& chart() const { return chart_; }

 signals:
  void computed();  // a diagram was delivered (and drawn)
  void failed(const QString& message);

 private:
  void setBusy(bool busy);
  void showStatus(const QString& html);

  BackgroundJob* job_;
  std::shared_ptr<const fe::ModalBody> body_;
  QString source_;
  std::shared_ptr<const engine::CampbellStudy> study_;  // of body_, once made
  int revision_ = 0;                                    // counts setBody, so that late results are dropped
  std::optional<mbs::CampbellDiagram> diagram_;
  scene::CampbellChart chart_;
  QComboBox* frame_;
  QDoubleSpinBox *from_, *to_, *max_hz_;
  QSpinBox* points_;
  QPushButton *compute_, *open_;
  QProgressBar* progress_;
  QLabel* status_;
  VtkOpenGLWidget* view_;
};

}  // namespace railflex::widgets
