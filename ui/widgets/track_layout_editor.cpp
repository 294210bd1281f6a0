#include "ui/widgets/track_layout_editor.h"

#include <cmath>
#include <numbers>

#include <QAction>
#include <QEvent>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QResizeEvent>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "core/track/track_schema.h"
#include "ui/widgets/track_document.h"
#include "ui/widgets/track_irregularity_panel.h"
#include "ui/widgets/track_property_panel.h"
#include "ui/widgets/track_route_table.h"
#include "ui/widgets/track_structure_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

namespace {

void bindChart(VtkOpenGLWidget* widget, vtkContextView* view) {
  view->SetRenderWindow(widget->renderWindow());
  auto style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  style->SetScene(view->GetScene());
  widget->setInteractorStyle(style);
}

QLabel* helpLabel(QWidget* parent) {
  auto* help = new QLabel(parent);
  help->setWordWrap(true);
  help->setTextFormat(Qt::RichText);
  help->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  help->setFrameShape(QFrame::StyledPanel);
  help->setMargin(6);
  help->setMinimumHeight(64);
  help->setText(
      QObject::tr("<span style='color:#666'>Select a field to see its description, expected type and "
                  "default.</span>"));
  return help;
}

}  // namespace

nlohmann::json TrackLayoutEditor::defaultTrack() {
  return {{"route",
           {{"elements",
             {{{"type", "straight"}, {"length", 10.0}},
              {{"type", "transition"}, {"length", 50.0}},
              {{"type", "curve"}, {"length", 200.0}, {"radius", 300.0}, {"direction", "left"}, {"cant", 0.1}},
              {{"type", "transition"}, {"length", 50.0}},
              {{"type", "straight"}, {"length", 1000.0}}}}}},
          {"irregularities",
           {{"source", "psd"}, {"spectrum", "ore_b176_high"}, {"wavelength_min", 1.0}, {"wavelength_max", 120.0}}},
          {"model", {{"type", "elastic"}}}};
}

nlohmann::json TrackLayoutEditor::trackOrDefault(const nlohmann::json& track, const std::filesystem::path& base_dir) {
  if (!track.is_object()) return defaultTrack();
  try {
    track::readTrack(track, base_dir, "track");
    return track;
  } catch (const std::exception&) {
    return defaultTrack();
  }
}

TrackLayoutEditor::TrackLayoutEditor(QWidget* parent) : QMainWindow(parent), document_(new TrackDocument(this)) {
  setWindowTitle(tr("Track Layout - RailFlex"));
  createLayout();
  createActions();
  // Queued: an edit arrives from inside a table cell's own signal; rebuild the rows after it returns.
  connect(document_, &TrackDocument::changed, this, &TrackLayoutEditor::onChanged, Qt::QueuedConnection);
  connect(document_, &TrackDocument::edited, this, [this] { emit trackEdited(document_->json()); });
  resize(1500, 940);
  document_->reset(defaultTrack());
}

TrackLayoutEditor::~TrackLayoutEditor() {
  plan_view_->renderWindow()->RemoveRenderer(plan_.renderer());
  diagram_view_->renderWindow()->RemoveRenderer(diagrams_.renderer());
}

void TrackLayoutEditor::setTrack(const nlohmann::json& track, const std::filesystem::path& base_dir) {
  document_->reset(track, base_dir);
}

const nlohmann::json& TrackLayoutEditor::track() const {
  return document_->json();
}

bool TrackLayoutEditor::isBusy() const {
  return irregularities_->isBusy() || structure_->isBusy();
}

void TrackLayoutEditor::createLayout() {
  table_ = new TrackRouteTable(document_, this);
  const schema::Field* route_field = track::trackSchema().find("route");
  route_properties_ = new TrackPropertyPanel(document_, "/route", *route_field->object, this);
  route_help_ = helpLabel(this);
  connect(route_properties_, &TrackPropertyPanel::fieldHelp, route_help_, &QLabel::setText);
  summary_ = new QLabel(this);
  summary_->setTextFormat(Qt::RichText);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setMargin(4);
  problems_ = new QListWidget(this);
  problems_->setMaximumHeight(110);
  problems_->setToolTip(tr("Problems of the track; click one to select its row"));

  auto* elements_box = new QGroupBox(tr("Route elements"), this);
  auto* elements_layout = new QVBoxLayout(elements_box);
  elements_layout->setContentsMargins(4, 6, 4, 4);
  elements_layout->addWidget(table_, 1);
  elements_layout->addWidget(summary_);
  auto* settings_box = new QGroupBox(tr("Route settings"), this);
  auto* settings_layout = new QVBoxLayout(settings_box);
  settings_layout->setContentsMargins(4, 6, 4, 4);
  settings_layout->addWidget(route_properties_, 1);
  settings_layout->addWidget(route_help_);
  auto* problems_box = new QGroupBox(tr("Problems"), this);
  auto* problems_layout = new QVBoxLayout(problems_box);
  problems_layout->setContentsMargins(4, 6, 4, 4);
  problems_layout->addWidget(problems_);
  auto* left = new QSplitter(Qt::Vertical, this);
  left->addWidget(elements_box);
  left->addWidget(settings_box);
  left->addWidget(problems_box);
  left->setStretchFactor(0, 3);
  left->setStretchFactor(1, 2);
  left->setStretchFactor(2, 0);
  left->setSizes({430, 300, 130});

  plan_view_ = new VtkOpenGLWidget(this);
  diagram_view_ = new VtkOpenGLWidget(this);
  bindChart(plan_view_, plan_.view());
  bindChart(diagram_view_, diagrams_.view());
  plan_view_->installEventFilter(this);
  auto* alignment_page = new QSplitter(Qt::Vertical, this);
  alignment_page->addWidget(plan_view_);
  alignment_page->addWidget(diagram_view_);
  alignment_page->setSizes({470, 380});
  irregularities_ = new TrackIrregularityPanel(document_, this);
  structure_ = new TrackStructurePanel(document_, this);
  tabs_ = new QTabWidget(this);
  tabs_->addTab(alignment_page, tr("Alignment"));
  tabs_->addTab(irregularities_, tr("Irregularities"));
  tabs_->addTab(structure_, tr("Track model"));

  auto* main = new QSplitter(Qt::Horizontal, this);
  main->addWidget(left);
  main->addWidget(tabs_);
  main->setStretchFactor(0, 0);
  main->setStretchFactor(1, 1);
  main->setSizes({600, 900});
  setCentralWidget(main);

  auto status = [this](const QString& text) { statusBar()->showMessage(text, 8000); };
  connect(table_, &TrackRouteTable::statusMessage, this, status);
  connect(route_properties_, &TrackPropertyPanel::statusMessage, this, status);
  connect(irregularities_, &TrackIrregularityPanel::statusMessage, this, status);
  connect(structure_, &TrackStructurePanel::statusMessage, this, status);
  connect(table_, &TrackRouteTable::elementSelected, this, &TrackLayoutEditor::onElementSelected);
  connect(problems_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int row = item->data(Qt::UserRole).toInt();
    if (row >= 0 && row < table_->rowCount()) table_->setCurrentCell(row, TrackRouteTable::kLength);
  });
}

void TrackLayoutEditor::createActions() {
  auto* bar = addToolBar(tr("Route"));
  bar->setObjectName("track-layout-toolbar");
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  const auto icon = [this](QStyle::StandardPixmap p) { return style()->standardIcon(p); };
  for (const char* type : {"straight", "transition", "curve"}) {
    auto* add = bar->addAction(icon(QStyle::SP_FileDialogNewFolder), tr("Add %1").arg(type), this,
                               [this, type] { table_->appendElement(type); });
    add->setToolTip(tr("Append a %1 at the end of the route").arg(type));
  }
  auto* insert_menu = new QMenu(this);
  for (const char* type : {"straight", "transition", "curve"})
    insert_menu->addAction(tr("Insert %1 above").arg(type), this,
                           [this, type] { table_->insertElement(std::max(0, table_->currentRow()), type); });
  auto* insert = new QToolButton(this);
  insert->setText(tr("Insert"));
  insert->setIcon(icon(QStyle::SP_FileDialogDetailedView));
  insert->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  insert->setPopupMode(QToolButton::InstantPopup);
  insert->setMenu(insert_menu);
  insert->setToolTip(tr("Insert an element above the selected row"));
  bar->addWidget(insert);
  auto* remove = bar->addAction(icon(QStyle::SP_TrashIcon), tr("Delete"), this,
                                [this] { table_->removeElement(table_->currentRow()); });
  remove->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Delete));
  remove->setToolTip(tr("Delete the selected row (Ctrl+Del)"));
  auto* up = bar->addAction(icon(QStyle::SP_ArrowUp), tr("Up"), this,
                            [this] { table_->moveElement(table_->currentRow(), -1); });
  up->setToolTip(tr("Move the selected row up"));
  auto* down = bar->addAction(icon(QStyle::SP_ArrowDown), tr("Down"), this,
                              [this] { table_->moveElement(table_->currentRow(), +1); });
  down->setToolTip(tr("Move the selected row down"));
  bar->addSeparator();
  // Fixed button texts; what would be undone or redone is in the tooltip.
  QUndoStack* stack = document_->undoStack();
  auto* undo = new QAction(icon(QStyle::SP_ArrowBack), tr("Undo"), this);
  undo->setShortcut(QKeySequence::Undo);
  connect(undo, &QAction::triggered, stack, &QUndoStack::undo);
  auto* redo = new QAction(icon(QStyle::SP_ArrowForward), tr("Redo"), this);
  redo->setShortcut(QKeySequence::Redo);
  connect(redo, &QAction::triggered, stack, &QUndoStack::redo);
  const auto update = [stack, undo, redo] {
    undo->setEnabled(stack->canUndo());
    redo->setEnabled(stack->canRedo());
    undo->setToolTip(stack->canUndo() ? tr("Undo: %1 (Ctrl+Z)").arg(stack->undoText()) : tr("Nothing to undo"));
    redo->setToolTip(stack->canRedo() ? tr("Redo: %1 (Ctrl+Shift+Z)").arg(stack->redoText()) : tr("Nothing to redo"));
  };
  connect(stack, &QUndoStack::indexChanged, this, update);
  connect(stack, &QUndoStack::cleanChanged, this, update);
  update();
  bar->addAction(undo);
  bar->addAction(redo);
  addAction(undo);
  addAction(redo);
}

bool TrackLayoutEditor::eventFilter(QObject* watched, QEvent* event) {
  if (watched == plan_view_ && event->type() == QEvent::Resize) {
    const auto* resize = static_cast<QResizeEvent*>(event);
    const qreal ratio = plan_view_->devicePixelRatioF();
    plan_.fitEqualAspect(static_cast<int>(resize->size().width() * ratio),
                         static_cast<int>(resize->size().height() * ratio));
  }
  return QMainWindow::eventFilter(watched, event);
}

void TrackLayoutEditor::onChanged() {
  table_->refresh();
  route_properties_->refresh();
  const auto& issues = document_->issues();
  problems_->clear();
  for (const auto& issue : issues) {
    const QString where = issue.location.rfind("/", 0) == 0
                              ? describeTrackPointer(document_->json(), issue.location)
                              : QString::fromStdString(issue.location.empty() ? issue.file : issue.location);
    auto* item = new QListWidgetItem(style()->standardIcon(QStyle::SP_MessageBoxWarning),
                                     where + ": " + QString::fromStdString(issue.message), problems_);
    item->setToolTip(QString::fromStdString(issue.toString()));
    int row = -1;
    const std::string prefix = "/route/elements/";
    if (issue.location.rfind(prefix, 0) == 0) row = std::atoi(issue.location.c_str() + prefix.size());
    item->setData(Qt::UserRole, row);
  }
  if (issues.empty()) {
    auto* ok =
        new QListWidgetItem(style()->standardIcon(QStyle::SP_DialogApplyButton), tr("The track is valid."), problems_);
    ok->setData(Qt::UserRole, -1);
  }
  const auto& description = document_->description();
  if (description) {
    try {
      alignment_ = track::buildAlignment(description->route);
    } catch (const std::exception& e) {
      alignment_.reset();
      statusBar()->showMessage(QString::fromUtf8(e.what()), 8000);
    }
  }
  // While the track has problems the plots keep the last valid route (greyed summary says so).
  if (description && alignment_) {
    const auto samples = scene::sampleRoute(*alignment_);
    plan_.setRoute(samples);
    diagrams_.setRoute(samples);
    end_ = samples.end;
  } else {
    end_.reset();
  }
  updateSummary();
  onElementSelected(table_->currentRow());
  irregularities_->refresh();
  structure_->refresh();
  if (issues.empty() && statusBar()->currentMessage().contains(tr("problem(s)"))) statusBar()->clearMessage();
  if (!issues.empty())
    statusBar()->showMessage(
        tr("%n problem(s): %1", "", static_cast<int>(issues.size())).arg(problems_->item(0)->text()), 8000);
}

void TrackLayoutEditor::updateSummary() {
  // A route given as a table of curvature and cant has no elements to edit here.
  const nlohmann::json table_file = document_->value("/route/table_file");
  table_->setEnabled(!table_file.is_string());
  if (table_file.is_string() && end_) {
    summary_->setText(tr("<b>Route from the table</b> %1 (clear Route settings > Table file to edit elements). "
                         "<b>Length</b> %2 m, <b>end</b> x = %3 m, y = %4 m, heading = %5 rad")
                          .arg(QString::fromStdString(table_file.get<std::string>()).toHtmlEscaped())
                          .arg(end_->s, 0, 'f', 3)
                          .arg(end_->x, 0, 'f', 4)
                          .arg(end_->y, 0, 'f', 4)
                          .arg(end_->heading, 0, 'f', 6));
    return;
  }
  if (!end_) {
    summary_->setText(
        tr("<span style='color:#b00000'>The route has problems (see below); the plots show the last "
           "valid route.</span>"));
    return;
  }
  const auto& p = *end_;
  summary_->setText(tr("<b>Length</b> %1 m &nbsp;&nbsp; <b>End</b> x = %2 m, y = %3 m, heading = %4 rad (%5&deg;)")
                        .arg(p.s, 0, 'f', 3)
                        .arg(p.x, 0, 'f', 4)
                        .arg(p.y, 0, 'f', 4)
                        .arg(p.heading, 0, 'f', 6)
                        .arg(p.heading * 180 / std::numbers::pi, 0, 'f', 4));
}

void TrackLayoutEditor::onElementSelected(int row) {
  double s0 = 0, s1 = 0;
  if (alignment_ && row >= 0 && static_cast<size_t>(row) < alignment_->segments().size() &&
      document_->elements().size() == alignment_->segments().size()) {
    s0 = alignment_->segmentStart(static_cast<size_t>(row));
    s1 = s0 + alignment_->segments()[static_cast<size_t>(row)].length;
  }
  plan_.setHighlight(s0, s1);
  diagrams_.setHighlight(s0, s1);
  plan_view_->render();
  diagram_view_->render();
}

}  // namespace railflex::widgets
