#pragma once
// The track layout editor (Tools > Track Layout... in the main window): the route elements in a table
// with undo/redo and validation messages naming row and field, the plan view and the curvature and cant
// diagrams, the irregularities with their PSD against the target, and the track model with its parameters
// and the elastic track in 3D. It edits a JSON object following track::trackSchema() (validated by
// track::readTrack): setTrack() loads one, trackEdited() reports every change, so the scenario document
// can take it over.
#include <filesystem>
#include <optional>

#include <QMainWindow>

#include <nlohmann/json.hpp>

#include "core/track/alignment.h"
#include "ui/scene/route_plots.h"

class QLabel;
class QListWidget;
class QTabWidget;

namespace railflex::widgets {

class TrackDocument;
class TrackIrregularityPanel;
class TrackPropertyPanel;
class TrackRouteTable;
class TrackStructurePanel;
class VtkOpenGLWidget;

class TrackLayoutEditor : public QMainWindow {
  Q_OBJECT
 public:
  explicit TrackLayoutEditor(QWidget* parent = nullptr);
  ~TrackLayoutEditor() override;

  // Loads a track object (clears the undo history); CSV files it names resolve against base_dir.
  void setTrack(const nlohmann::json& track, const std::filesystem::path& base_dir = {});
  const nlohmann::json& track() const;

  // The methods paper's route (straight 10 m, transition 50 m, R = 300 m curve of 200 m with 100 mm cant,
  // transition 50 m, straight 1000 m) with ORE B176 high irregularities on the elastic track.
  static nlohmann::json defaultTrack();
  // `track` if it is a valid track object (trackSchema()), else defaultTrack().
  static nlohmann::json trackOrDefault(const nlohmann::json& track, const std::filesystem::path& base_dir = {});

  // The end of the route as computed for the summary (nullopt while the track has problems).
  const std::optional<track::TrackPoint>& endPoint() const { return end_; }

  // For tests and the integrator.
  TrackDocument* document() const { return document_; }
  TrackRouteTable* routeTable() const { return table_; }
  QLabel* summaryLabel() const { return summary_; }
  QListWidget* problemList() const { return problems_; }
  QTabWidget* tabs() const { return tabs_; }
  VtkOpenGLWidget* planView() const { return plan_view_; }
  VtkOpenGLWidget* diagramView() const { return diagram_view_; }
  TrackIrregularityPanel* irregularityPanel() const { return irregularities_; }
  TrackStructurePanel* structurePanel() const { return structure_; }
  bool isBusy() const;  // a worker (irregularities, deflection) is still computing

 signals:
  void trackEdited(const nlohmann::json& track);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void createActions();
  void createLayout();
  void onChanged();
  void onElementSelected(int row);
  void updateSummary();

  TrackDocument* document_;
  TrackRouteTable* table_ = nullptr;
  TrackPropertyPanel* route_properties_ = nullptr;
  QLabel* route_help_ = nullptr;
  QLabel* summary_ = nullptr;
  QListWidget* problems_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  VtkOpenGLWidget* plan_view_ = nullptr;
  VtkOpenGLWidget* diagram_view_ = nullptr;
  TrackIrregularityPanel* irregularities_ = nullptr;
  TrackStructurePanel* structure_ = nullptr;
  scene::RoutePlanPlot plan_;
  scene::RouteDiagramPlot diagrams_;
  std::optional<track::Alignment> alignment_;
  std::optional<track::TrackPoint> end_;
};

}  // namespace railflex::widgets
