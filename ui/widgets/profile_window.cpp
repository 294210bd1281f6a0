#include "ui/widgets/profile_window.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>

#include "core/base/error.h"
#include "core/profile/profile_edit.h"
#include "core/profile/profile_io.h"
#include "core/profile/standard_profiles.h"
#include "ui/widgets/action_icons.h"
#include "ui/widgets/background_job.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::widgets {

using profile::Profile;
using profile::ProfileSide;

namespace {

// 2D navigation of the cross-section panes: left or middle drag pans, right drag and wheel zoom; no rotation.
class PanZoomStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static PanZoomStyle* New();
  vtkTypeMacro(PanZoomStyle, vtkInteractorStyleTrackballCamera) void OnLeftButtonDown() override {
    vtkInteractorStyleTrackballCamera::OnMiddleButtonDown();
  }
  void OnLeftButtonUp() override { vtkInteractorStyleTrackballCamera::OnMiddleButtonUp(); }
};
vtkStandardNewMacro(PanZoomStyle);

// One edit of a profile: the profile before and after (a few hundred points: snapshots are cheap and
// make undo exact), and the rail inclination choice when the edit changed it.
class ProfileCommand : public QUndoCommand {
 public:
  ProfileCommand(ProfileWindow* window, ProfileSide side, Profile before, Profile after, const QString& text)
      : QUndoCommand(text), window_(window), side_(side), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override { window_->setProfile(side_, after_); }
  void undo() override { window_->setProfile(side_, before_); }

 private:
  ProfileWindow* window_;
  ProfileSide side_;
  Profile before_, after_;
};

constexpr int kSliderSteps = 240;          // slider positions either side of the centre
constexpr double kSliderStep = 5e-5;       // [m] per position: +-12 mm in 0.05 mm steps
constexpr double kFlangeAngle = 0.785398;  // contacts steeper than 45 degrees are flange contacts

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, double value, int decimals, double step,
                     const QString& suffix, const QString& tip) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSingleStep(step);
  s->setValue(value);
  s->setSuffix(suffix);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  return s;
}

const char* kProfileFilter =
    "All profiles (*.prw *.prr *.ban *.txt *.csv *.dat);;Simpack wheel (*.prw);;Simpack rail (*.prr);;"
    "MiniProf (*.ban);;Table y z (*.txt *.csv *.dat);;All files (*)";

QString issuesText(const InputError& e) {
  QString text;
  for (const auto& issue : e.issues()) text += QString::fromStdString(issue.toString()) + "\n";
  return text.trimmed();
}

}  // namespace

ProfileWindow::ProfileWindow(QWidget* parent) : QMainWindow(parent, Qt::Window), undo_(new QUndoStack(this)) {
  setWindowTitle(tr("Profile View - RailFlex"));
  setObjectName("profile-window");
  scene_view_ = new VtkOpenGLWidget(this);
  plot_view_ = new VtkOpenGLWidget(this);
  scene_.addTo(scene_view_->renderWindow());
  scene_view_->setInteractorStyle(vtkSmartPointer<PanZoomStyle>::New());
  scene_view_->setToolTip(tr("Left or middle drag: pan    Wheel or right drag: zoom    View > Reset view: fit"));
  scene_view_->installEventFilter(this);
  plot_.view()->SetRenderWindow(plot_view_->renderWindow());
  auto chart_style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  chart_style->SetScene(plot_.view()->GetScene());
  plot_view_->setInteractorStyle(chart_style);

  // Shift and yaw bar under the cross-section.
  auto* view_panel = new QWidget(this);
  auto* view_layout = new QVBoxLayout(view_panel);
  view_layout->setContentsMargins(0, 0, 0, 0);
  view_layout->setSpacing(2);
  view_layout->addWidget(scene_view_, 1);
  auto* bar = new QHBoxLayout();
  bar->setContentsMargins(8, 2, 8, 4);
  bar->addWidget(new QLabel(tr("Lateral shift"), this));
  shift_slider_ = new QSlider(Qt::Horizontal, this);
  shift_slider_->setRange(-kSliderSteps, kSliderSteps);
  shift_slider_->setTickPosition(QSlider::TicksBelow);
  shift_slider_->setTickInterval(20);
  shift_slider_->setToolTip(tr("Lateral shift y of the wheelset, positive to the left [-12 .. 12 mm]"));
  shift_label_ = new QLabel(this);
  shift_label_->setMinimumWidth(100);
  bar->addWidget(shift_slider_, 1);
  bar->addWidget(shift_label_);
  bar->addSpacing(12);
  bar->addWidget(new QLabel(tr("Yaw"), this));
  yaw_ = spin(this, -50, 50, 0, 2, 0.5, tr(" mrad"), tr("Yaw angle of the wheelset [mrad]"));
  bar->addWidget(yaw_);
  view_layout->addLayout(bar);

  patch_table_ = new QTableWidget(0, 7, this);
  // Two-line headers keep the table narrow enough to sit beside the plots.
  patch_table_->setHorizontalHeaderLabels({tr("Patch"), tr("fn\n[kN]"), tr("Angle\n[\u00b0]"), tr("r\n[mm]"),
                                           tr("pmax\n[MPa]"), tr("Area\n[mm\u00b2]"), tr("a \u00d7 b\n[mm]")});
  patch_table_->horizontalHeaderItem(2)->setToolTip(tr("Contact angle, positive toward the flange"));
  patch_table_->horizontalHeaderItem(3)->setToolTip(tr("Rolling radius"));
  patch_table_->horizontalHeaderItem(6)->setToolTip(tr("Semi-axes of the equivalent ellipse (rolling, lateral)"));
  patch_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  patch_table_->verticalHeader()->hide();
  patch_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  patch_table_->horizontalHeader()->setStretchLastSection(true);
  patch_table_->setAlternatingRowColors(true);
  patch_table_->setSelectionBehavior(QAbstractItemView::SelectRows);

  auto* bottom = new QSplitter(Qt::Horizontal, this);
  bottom->addWidget(plot_view_);
  bottom->addWidget(patch_table_);
  bottom->setStretchFactor(0, 3);
  bottom->setStretchFactor(1, 2);
  bottom->setSizes({560, 540});
  auto* centre = new QSplitter(Qt::Vertical, this);
  centre->addWidget(view_panel);
  centre->addWidget(bottom);
  centre->setStretchFactor(0, 3);
  centre->setStretchFactor(1, 2);
  centre->setSizes({560, 300});

  auto* tabs = new QTabWidget(this);
  tabs->addTab(createSetupPanel(), tr("Set-up"));
  tabs->addTab(createEditPanel(), tr("Edit profile"));
  tabs->setMinimumWidth(300);
  auto* main = new QSplitter(Qt::Horizontal, this);
  main->addWidget(tabs);
  main->addWidget(centre);
  main->setStretchFactor(0, 0);
  main->setStretchFactor(1, 1);
  main->setSizes({310, 1130});
  setCentralWidget(main);

  contact_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(contact_label_);
  sweep_job_ = new BackgroundJob(this, BackgroundJob::Overlap::Serial);
  createActions();

  connect(shift_slider_, &QSlider::valueChanged, this, [this] { scheduleContact(); });
  connect(yaw_, &QDoubleSpinBox::valueChanged, this, [this] { scheduleContact(); });

  wheel_ = profile::s1002Wheel(nominal_radius_);
  rail_ = profile::rail60E1(profile::RailInclination::None);
  updateProfileLabels();
  fillPointTable();
  rebuildPair();
  // 1440 x 920, or less on a smaller screen.
  const QRect screen = QApplication::primaryScreen() ? QApplication::primaryScreen()->availableGeometry() : QRect();
  resize(screen.isValid() ? std::min(1440, screen.width() - 40) : 1440,
         screen.isValid() ? std::min(920, screen.height() - 60) : 920);
}

ProfileWindow::~ProfileWindow() {
  scene_.removeFrom(scene_view_->renderWindow());
}

QWidget* ProfileWindow::createSetupPanel() {
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);

  auto* profiles = new QGroupBox(tr("Profiles"), panel);
  auto* pl = new QVBoxLayout(profiles);
  wheel_label_ = new QLabel(profiles);
  rail_label_ = new QLabel(profiles);
  for (QLabel* l : {wheel_label_, rail_label_}) {
    l->setWordWrap(true);
    l->setTextFormat(Qt::RichText);
  }
  auto* wheel_buttons = new QHBoxLayout();
  auto* open_wheel = new QPushButton(actionIcon("open"), tr("Open..."), profiles);
  auto* s1002 = new QPushButton(tr("S1002"), profiles);
  s1002->setToolTip(tr("Generate the S1002 wheel profile (EN 13715) for the nominal radius below"));
  wheel_buttons->addWidget(open_wheel);
  wheel_buttons->addWidget(s1002);
  auto* rail_buttons = new QHBoxLayout();
  auto* open_rail = new QPushButton(actionIcon("open"), tr("Open..."), profiles);
  auto* uic60 = new QPushButton(tr("60E1"), profiles);
  uic60->setToolTip(tr("Generate the 60E1 (UIC60) rail head; the rail inclination below turns it"));
  rail_buttons->addWidget(open_rail);
  rail_buttons->addWidget(uic60);
  pl->addWidget(wheel_label_);
  pl->addLayout(wheel_buttons);
  pl->addSpacing(6);
  pl->addWidget(rail_label_);
  pl->addLayout(rail_buttons);
  connect(open_wheel, &QPushButton::clicked, this, [this] { openProfileDialog(ProfileSide::Wheel); });
  connect(open_rail, &QPushButton::clicked, this, [this] { openProfileDialog(ProfileSide::Rail); });
  connect(s1002, &QPushButton::clicked, this, &ProfileWindow::generateS1002);
  connect(uic60, &QPushButton::clicked, this, &ProfileWindow::generate60E1);
  layout->addWidget(profiles);

  auto* track = new QGroupBox(tr("Wheelset and track"), panel);
  auto* form = new QFormLayout(track);
  radius_ = spin(track, 150, 1000, 460, 1, 5, tr(" mm"), tr("Nominal rolling radius at the taping line"));
  inclination_ = new QComboBox(track);
  inclination_->addItems({tr("none"), tr("1:40"), tr("1:20")});
  inclination_->setCurrentIndex(1);
  inclination_->setToolTip(tr("Rail inclination applied to the rail profile (a rail file keeps its own: none)"));
  gauge_ = spin(track, 1000, 1700, 1435, 1, 1, tr(" mm"), tr("Track gauge, measured at the gauge height"));
  gauge_height_ = spin(track, 0, 30, 14, 1, 1, tr(" mm"), tr("Gauge point below the top of rail"));
  flange_back_ = spin(track, 900, 1700, 1360, 1, 1, tr(" mm"), tr("Distance between the wheels' back faces"));
  load_ = spin(track, 1, 500, 50, 1, 5, tr(" kN"), tr("Vertical load on each wheel"));
  form->addRow(tr("Nominal radius"), radius_);
  form->addRow(tr("Rail inclination"), inclination_);
  form->addRow(tr("Gauge"), gauge_);
  form->addRow(tr("Gauge height"), gauge_height_);
  form->addRow(tr("Flange-back distance"), flange_back_);
  form->addRow(tr("Wheel load Fz"), load_);
  layout->addWidget(track);
  connect(radius_, &QDoubleSpinBox::valueChanged, this, [this](double mm) {
    nominal_radius_ = mm * 1e-3;
    rebuildPair();
  });
  connect(inclination_, &QComboBox::currentIndexChanged, this, [this] { rebuildPair(); });
  for (QDoubleSpinBox* s : {gauge_, gauge_height_, flange_back_})
    connect(s, &QDoubleSpinBox::valueChanged, this, [this] { rebuildPair(); });
  connect(load_, &QDoubleSpinBox::valueChanged, this, [this] { scheduleContact(); });

  auto* conicity = new QGroupBox(tr("Equivalent conicity (EN 15302)"), panel);
  auto* cl = new QFormLayout(conicity);
  amplitude_ = spin(conicity, 0.5, 10, 3, 1, 0.5, tr(" mm"), tr("Amplitude of the kinematic oscillation"));
  conicity_label_ = new QLabel(conicity);
  conicity_label_->setTextFormat(Qt::RichText);
  cl->addRow(tr("Amplitude"), amplitude_);
  cl->addRow(conicity_label_);
  connect(amplitude_, &QDoubleSpinBox::valueChanged, this, [this] { updateConicity(); });
  layout->addWidget(conicity);
  layout->addStretch(1);
  return panel;
}

QWidget* ProfileWindow::createEditPanel() {
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  auto* form = new QFormLayout();
  edit_target_ = new QComboBox(panel);
  edit_target_->addItems({tr("Wheel"), tr("Rail")});
  units_ = new QComboBox(panel);
  units_->addItems({tr("mm"), tr("m")});
  units_->setToolTip(tr("Units of the point table and of text / CSV profile files (read and written)"));
  form->addRow(tr("Profile"), edit_target_);
  form->addRow(tr("Units"), units_);
  layout->addLayout(form);
  connect(edit_target_, &QComboBox::currentIndexChanged, this, [this] {
    point_table_->setCurrentCell(-1, -1);
    fillPointTable();
  });
  connect(units_, &QComboBox::currentIndexChanged, this, [this] { fillPointTable(); });

  auto* ops = new QGroupBox(tr("Operations"), panel);
  auto* grid = new QFormLayout(ops);
  auto* mirror = new QPushButton(tr("Mirror (y to -y)"), ops);
  mirror->setToolTip(tr("Mirror about the profile's y = 0: turns a right-side profile into the left-side one"));
  grid->addRow(mirror);
  shift_y_ = spin(ops, -100, 100, 0, 3, 0.1, tr(" mm"), tr("Lateral shift of the profile (y outward)"));
  shift_z_ = spin(ops, -100, 100, 0, 3, 0.1, tr(" mm"), tr("Vertical shift of the profile (z up)"));
  auto* shift = new QPushButton(tr("Shift"), ops);
  auto* shift_row = new QHBoxLayout();
  shift_row->addWidget(shift_z_, 1);
  shift_row->addWidget(shift);
  grid->addRow(tr("Shift y"), shift_y_);
  grid->addRow(tr("Shift z"), shift_row);
  smoothing_ = spin(ops, 0, 1e6, 0.1, 3, 0.1, tr(" mm\u00b3"),
                    tr("Reinsch smoothing parameter lambda (0 interpolates): larger values smooth more"));
  auto* smooth_row = new QHBoxLayout();
  smooth_row->addWidget(smoothing_);
  auto* smooth = new QPushButton(tr("Smooth"), ops);
  smooth_row->addWidget(smooth);
  grid->addRow(tr("Smoothing"), smooth_row);
  layout->addWidget(ops);
  connect(mirror, &QPushButton::clicked, this,
          [this] { applyOperation(tr("Mirror"), [](const Profile& p) { return profile::mirrored(p); }); });
  connect(shift, &QPushButton::clicked, this, [this] {
    const double dy = shift_y_->value() * 1e-3, dz = shift_z_->value() * 1e-3;
    applyOperation(tr("Shift"), [dy, dz](const Profile& p) { return profile::shifted(p, dy, dz); });
  });
  connect(smooth, &QPushButton::clicked, this, [this] {
    const double lambda = smoothing_->value() * 1e-9;
    applyOperation(tr("Smooth"), [lambda](const Profile& p) { return profile::smoothed(p, lambda); });
  });

  point_table_ = new QTableWidget(0, 2, panel);
  point_table_->verticalHeader()->setDefaultSectionSize(20);
  point_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  point_table_->setToolTip(tr("Profile points (y outward, z up); edit a value to move a point"));
  layout->addWidget(point_table_, 1);
  connect(point_table_, &QTableWidget::cellChanged, this, &ProfileWindow::onPointEdited);
  connect(point_table_, &QTableWidget::currentCellChanged, this, [this](int row) {
    scene_.setHighlight(editedSide() == ProfileSide::Wheel, row);
    if (!study_.ready()) return;
    scene_.update(*study_.pair(), nominal_radius_, study_.result());
    scene_view_->render();
  });

  auto* save = new QPushButton(actionIcon("save"), tr("Save As..."), panel);
  save->setToolTip(tr("Save the profile: .prw / .prr (Simpack), .ban (MiniProf), .txt / .csv (table)"));
  connect(save, &QPushButton::clicked, this, [this] { saveProfileDialog(editedSide()); });
  layout->addWidget(save);
  return panel;
}

void ProfileWindow::createActions() {
  auto* file = menuBar()->addMenu(tr("&File"));
  auto* open_wheel = file->addAction(actionIcon("open"), tr("Open &Wheel..."), this,
                                     [this] { openProfileDialog(ProfileSide::Wheel); });
  auto* open_rail =
      file->addAction(actionIcon("open"), tr("Open &Rail..."), this, [this] { openProfileDialog(ProfileSide::Rail); });
  file->addSeparator();
  file->addAction(tr("Save Wheel &As..."), this, [this] { saveProfileDialog(ProfileSide::Wheel); });
  file->addAction(tr("Save Rail A&s..."), this, [this] { saveProfileDialog(ProfileSide::Rail); });
  file->addSeparator();
  file->addAction(tr("&Close"), this, &QWidget::close)->setShortcut(QKeySequence::Close);

  auto* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(actionIcon("undo"));
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
  redo->setIcon(actionIcon("redo"));
  edit->addAction(undo);
  edit->addAction(redo);

  auto* generate = menuBar()->addMenu(tr("&Generate"));
  auto* s1002 = generate->addAction(tr("&S1002 wheel"), this, &ProfileWindow::generateS1002);
  auto* uic60 = generate->addAction(tr("&60E1 rail"), this, &ProfileWindow::generate60E1);

  auto* view = menuBar()->addMenu(tr("&View"));
  auto* reset = view->addAction(actionIcon("reset-view"), tr("&Reset view"), this, [this] {
    scene_.resetCameras();
    scene_view_->render();
  });
  reset->setShortcut(Qt::Key_R | Qt::CTRL);

  auto* tools = addToolBar(tr("Profiles"));
  tools->setObjectName("profile-toolbar");
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  open_wheel->setIconText(tr("Wheel..."));
  open_rail->setIconText(tr("Rail..."));
  tools->addAction(open_wheel);
  tools->addAction(open_rail);
  tools->addAction(s1002);
  tools->addAction(uic60);
  tools->addSeparator();
  tools->addAction(undo);
  tools->addAction(redo);
  tools->addSeparator();
  tools->addAction(reset);
}

const Profile& ProfileWindow::profileOf(ProfileSide side) const {
  return side == ProfileSide::Wheel ? wheel_ : rail_;
}

ProfileSide ProfileWindow::editedSide() const {
  return edit_target_->currentIndex() == 0 ? ProfileSide::Wheel : ProfileSide::Rail;
}

double ProfileWindow::tableUnitsPerMetre() const {
  return units_->currentIndex() == 0 ? 1000.0 : 1.0;
}

double ProfileWindow::lateralShift() const {
  return shift_slider_->value() * kSliderStep;
}

void ProfileWindow::showError(const QString& title, const QString& text) {
  last_error_ = text;
  statusBar()->showMessage(title, 8000);
  QMessageBox::critical(this, title, text);
}

bool ProfileWindow::loadProfile(ProfileSide side, const QString& file) {
  const std::string path = file.toStdString();
  const QString what = side == ProfileSide::Wheel ? tr("wheel") : tr("rail");
  try {
    const QString ext = QFileInfo(file).suffix().toLower();
    Profile p;
    if (ext == "prw" || ext == "prr" || ext == "ban") {
      p = profile::readProfileFile(path, side);
    } else {
      profile::TableOptions options;
      options.units_per_metre = tableUnitsPerMetre();
      p = profile::readTableProfile(path, side, options);
    }
    if (p.side() != side)
      throw InputError(path, "header",
                       QString("the file holds a %1 profile; open it as the %1")
                           .arg(p.side() == ProfileSide::Wheel ? "wheel" : "rail")
                           .toStdString());
    editProfile(side, std::move(p), tr("Open %1").arg(QFileInfo(file).fileName()));
    // A rail file is taken as it is (its own inclination), as `railflex contact` does.
    if (side == ProfileSide::Rail) inclination_->setCurrentIndex(0);
    const Profile& loaded = profileOf(side);
    if (!loaded.warnings.empty())
      statusBar()->showMessage(QString::fromStdString(loaded.name() + ": " + loaded.warnings.front()), 10000);
    return true;
  } catch (const InputError& e) {
    showError(tr("Cannot read the %1 profile").arg(what), issuesText(e));
  } catch (const std::exception& e) {
    showError(tr("Cannot read the %1 profile").arg(what), file + ":\n" + QString::fromUtf8(e.what()));
  }
  return false;
}

bool ProfileWindow::saveProfile(ProfileSide side, const QString& file) {
  try {
    profile::writeProfileFile(profileOf(side), file.toStdString(), tableUnitsPerMetre());
    statusBar()->showMessage(tr("Saved %1").arg(file), 6000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot save the profile"), file + ":\n" + QString::fromUtf8(e.what()));
  }
  return false;
}

void ProfileWindow::openProfileDialog(ProfileSide side) {
  const QString file = QFileDialog::getOpenFileName(
      this, side == ProfileSide::Wheel ? tr("Open wheel profile") : tr("Open rail profile"), QString(),
      tr(kProfileFilter));
  if (!file.isEmpty()) loadProfile(side, file);
}

void ProfileWindow::saveProfileDialog(ProfileSide side) {
  const bool wheel = side == ProfileSide::Wheel;
  QString selected = wheel ? tr("Simpack wheel (*.prw)") : tr("Simpack rail (*.prr)");
  QString file = QFileDialog::getSaveFileName(this, wheel ? tr("Save wheel profile") : tr("Save rail profile"),
                                              QString(), tr(kProfileFilter), &selected);
  if (file.isEmpty()) return;
  if (QFileInfo(file).suffix().isEmpty()) file += wheel ? ".prw" : ".prr";
  saveProfile(side, file);
}

void ProfileWindow::generateS1002() {
  editProfile(ProfileSide::Wheel, profile::s1002Wheel(nominal_radius_), tr("Generate S1002"));
}

void ProfileWindow::generate60E1() {
  editProfile(ProfileSide::Rail, profile::rail60E1(profile::RailInclination::None), tr("Generate 60E1"));
  if (inclination_->currentIndex() == 0) inclination_->setCurrentIndex(1);  // 60E1 is laid at 1:40 by default
}

bool ProfileWindow::applyOperation(const QString& what, const std::function<Profile(const Profile&)>& operation) {
  const ProfileSide side = editedSide();
  try {
    editProfile(side, operation(profileOf(side)), what);
    return true;
  } catch (const std::exception& e) {  // e.g. smoothing that would make y turn back at a vertical face
    const QString text = tr("%1 refused: %2").arg(what, QString::fromUtf8(e.what()));
    last_error_ = text;
    statusBar()->showMessage(text, 8000);
    return false;
  }
}

void ProfileWindow::editProfile(ProfileSide side, Profile changed, const QString& what) {
  undo_->push(new ProfileCommand(this, side, profileOf(side), std::move(changed), what));
}

void ProfileWindow::setProfile(ProfileSide side, const Profile& p) {
  (side == ProfileSide::Wheel ? wheel_ : rail_) = p;
  if (side == ProfileSide::Wheel && p.nominal_radius) {
    const QSignalBlocker block(radius_);
    nominal_radius_ = *p.nominal_radius;
    radius_->setValue(nominal_radius_ * 1e3);
  }
  updateProfileLabels();
  fillPointTable();
  rebuildPair();
}

void ProfileWindow::updateProfileLabels() {
  auto describe = [](const QString& role, const Profile& p) {
    return QString("<b>%1:</b> %2<br><span style='color:#555'>%3 points, y %4 .. %5 mm</span>")
        .arg(role, QString::fromStdString(p.name()).toHtmlEscaped())
        .arg(p.points().size())
        .arg(p.yMin() * 1e3, 0, 'f', 1)
        .arg(p.yMax() * 1e3, 0, 'f', 1);
  };
  wheel_label_->setText(describe(tr("Wheel"), wheel_));
  rail_label_->setText(describe(tr("Rail"), rail_));
}

void ProfileWindow::fillPointTable() {
  const Profile& p = profileOf(editedSide());
  const double k = tableUnitsPerMetre();
  const QString unit = k == 1000.0 ? "mm" : "m";
  filling_table_ = true;
  point_table_->setHorizontalHeaderLabels({QString("y [%1]").arg(unit), QString("z [%1]").arg(unit)});
  point_table_->setRowCount(static_cast<int>(p.points().size()));
  const int decimals = k == 1000.0 ? 4 : 7;
  for (int i = 0; i < point_table_->rowCount(); ++i) {
    const auto& q = p.points()[static_cast<size_t>(i)];
    for (int c = 0; c < 2; ++c) {
      auto* item = point_table_->item(i, c);
      if (!item) {
        item = new QTableWidgetItem();
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        point_table_->setItem(i, c, item);
      }
      item->setText(QString::number((c == 0 ? q.y : q.z) * k, 'f', decimals));
    }
  }
  filling_table_ = false;
}

void ProfileWindow::onPointEdited(int row, int column) {
  if (filling_table_) return;
  const ProfileSide side = editedSide();
  const Profile& p = profileOf(side);
  bool ok = false;
  const double value = point_table_->item(row, column)->text().trimmed().toDouble(&ok) / tableUnitsPerMetre();
  QString problem;
  if (!ok || !std::isfinite(value)) {
    problem = tr("Point %1: '%2' is not a number").arg(row + 1).arg(point_table_->item(row, column)->text());
  } else {
    std::vector<profile::ProfilePoint> pts = p.points();
    (column == 0 ? pts[static_cast<size_t>(row)].y : pts[static_cast<size_t>(row)].z) = value;
    try {
      editProfile(side, profile::withPoints(p, std::move(pts)), tr("Edit point %1").arg(row + 1));
      return;
    } catch (const std::invalid_argument& e) {
      problem = tr("Point %1 refused: %2").arg(row + 1).arg(QString::fromUtf8(e.what()));
    }
  }
  statusBar()->showMessage(problem, 8000);
  last_error_ = problem;
  fillPointTable();  // back to the profile's values
}

void ProfileWindow::rebuildPair() {
  contact::PairSetup setup;
  setup.nominal_radius = nominal_radius_;
  setup.gauge = gauge_->value() * 1e-3;
  setup.gauge_height = gauge_height_->value() * 1e-3;
  setup.rail_inclination = inclination_->currentIndex() == 0 ? 0.0
                           : inclination_->currentIndex() == 1
                               ? profile::inclinationAngle(profile::RailInclination::OneIn40)
                               : profile::inclinationAngle(profile::RailInclination::OneIn20);
  setup.flange_back = flange_back_->value() * 1e-3;
  QElapsedTimer clock;
  clock.start();
  try {
    study_.setUp(wheel_, rail_, setup);
    scene_.setMessage("");
  } catch (const std::exception& e) {
    study_.clear();
    sweep_job_->cancel();  // a sweep still running belongs to the old pair
    const QString text = tr("Cannot place the pair: %1").arg(QString::fromUtf8(e.what()));
    last_error_ = text;
    scene_.setMessage(text.toStdString());
    contact_label_->setText(text);
    plot_.clear();
    conicity_label_->setText(tr("-"));
    scene_view_->render();
    plot_view_->render();
    return;
  }
  statusBar()->showMessage(tr("Wheel / rail pair set up in %1 ms").arg(clock.nsecsElapsed() * 1e-6, 0, 'f', 1), 4000);
  evaluateContact();
  requestSweep();
}

void ProfileWindow::requestSweep() {
  if (!study_.ready()) {
    sweep_job_->cancel();
    return;
  }
  conicity_label_->setText(tr("<span style='color:#666'>computing...</span>"));
  // The worker reads only the pair (shared and immutable); the result comes back in the delivery.
  sweep_job_->start([this, pair = study_.pair()]() -> BackgroundJob::Delivery {
    const auto start = std::chrono::steady_clock::now();
    contact::ContactGeometryFunctions f;
    std::string error;
    try {
      f = contact::PairStudy::functionsOf(*pair);
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return [this, f = std::move(f), error, seconds]() mutable { onSweep(std::move(f), error, seconds); };
  });
}

bool ProfileWindow::geometryPending() const {
  return sweep_job_->isRunning();
}

void ProfileWindow::onSweep(contact::ContactGeometryFunctions functions, const std::string& error, double seconds) {
  study_.setFunctions(std::move(functions));
  if (!error.empty()) last_error_ = QString::fromStdString(error);
  statusBar()->showMessage(tr("Contact-geometry functions: %1 shifts in %2 ms (worker thread)")
                               .arg(study_.functions().points.size())
                               .arg(seconds * 1e3, 0, 'f', 0),
                           5000);
  updateConicity();
}

void ProfileWindow::updateConicity() {
  if (!study_.ready() || geometryPending() || study_.functions().points.empty()) return;
  conicity_ = study_.equivalentConicity(amplitude_->value() * 1e-3);
  conicity_label_->setText(
      tr("<span style='font-size:15pt'>tan \u03b3<sub>e</sub> = <b>%1</b></span>").arg(conicity_, 0, 'f', 4));
  plot_.setFunctions(study_.functions(), QString("equivalent conicity %1 at %2 mm")
                                             .arg(conicity_, 0, 'f', 3)
                                             .arg(amplitude_->value(), 0, 'f', 1)
                                             .toStdString());
  plot_.setMarker(lateralShift());
  plot_view_->render();
}

void ProfileWindow::scheduleContact() {
  shift_label_->setText(QString("y = %1 mm").arg(lateralShift() * 1e3, 0, 'f', 2));
  if (contact_pending_) return;
  // Slider drags send many values: evaluate once the queue is empty, with the latest one.
  contact_pending_ = true;
  QTimer::singleShot(0, this, [this] {
    contact_pending_ = false;
    evaluateContact();
  });
}

void ProfileWindow::evaluateContact() {
  shift_label_->setText(QString("y = %1 mm").arg(lateralShift() * 1e3, 0, 'f', 2));
  if (!study_.ready()) return;
  QElapsedTimer clock;
  clock.start();
  try {
    study_.evaluate(lateralShift(), yaw_->value() * 1e-3, load_->value() * 1e3);
    scene_.setMessage("");
  } catch (const std::exception& e) {
    scene_.setMessage(tr("No contact solution at this shift: %1").arg(QString::fromUtf8(e.what())).toStdString());
  }
  const double ms = clock.nsecsElapsed() * 1e-6;
  const auto& result = study_.result();
  scene_.update(*study_.pair(), nominal_radius_, result);
  plot_.setMarker(lateralShift());
  updatePatchTable();
  int flange = 0;
  for (const auto& p : scene::scenePatches(result)) flange += std::abs(p.patch->contact_angle) > kFlangeAngle;
  contact_label_->setText(tr("y = %1 mm, yaw = %2 mrad, roll = %3 mrad: %4 patches%5   (contact %6 ms)")
                              .arg(lateralShift() * 1e3, 0, 'f', 2)
                              .arg(yaw_->value(), 0, 'f', 2)
                              .arg(result.pose.roll * 1e3, 0, 'f', 3)
                              .arg(result.left.count + result.right.count)
                              .arg(flange ? tr(", flange contact") : QString())
                              .arg(ms, 0, 'f', 2));
  scene_view_->render();
  plot_view_->render();
}

void ProfileWindow::updatePatchTable() {
  const auto patches = scene::scenePatches(study_.result());
  patch_table_->setRowCount(static_cast<int>(patches.size()));
  for (int i = 0; i < static_cast<int>(patches.size()); ++i) {
    const auto& sp = patches[static_cast<size_t>(i)];
    const auto& p = *sp.patch;
    const QStringList cells = {
        QString::fromStdString(scene::patchLabel(sp)),
        QString::number(p.normal.normal_force * 1e-3, 'f', 2),
        QString::number(p.contact_angle * 180 / M_PI, 'f', 2),
        QString::number(p.rolling_radius * 1e3, 'f', 3),
        QString::number(p.normal.p_max * 1e-6, 'f', 0),
        QString::number(p.normal.area * 1e6, 'f', 1),
        QString("%1 \u00d7 %2").arg(p.normal.a * 1e3, 0, 'f', 2).arg(p.normal.b * 1e3, 0, 'f', 2)};
    const QString tip = tr("approach %1 \u00b5m, lead of the contact point (yaw) %5 mm, creepage: longitudinal %2, "
                           "lateral %3, spin %4 1/m")
                            .arg(p.approach * 1e6, 0, 'f', 1)
                            .arg(p.creepage.longitudinal, 0, 'e', 2)
                            .arg(p.creepage.lateral, 0, 'e', 2)
                            .arg(p.creepage.spin, 0, 'f', 4)
                            .arg(p.yaw_shift * 1e3, 0, 'f', 2);
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(c == 0 ? Qt::AlignLeft | Qt::AlignVCenter : Qt::AlignRight | Qt::AlignVCenter);
      item->setToolTip(tip);
      patch_table_->setItem(i, c, item);
    }
  }
}

bool ProfileWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched == scene_view_ && event->type() == QEvent::Resize && scene_view_->height() > 0)
    scene_.setViewAspect(static_cast<double>(scene_view_->width()) / scene_view_->height());
  return QMainWindow::eventFilter(watched, event);
}

}  // namespace railflex::widgets
