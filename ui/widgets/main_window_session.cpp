// The main window's session, preferences and welcome page (docs/gui.md "Welcome page", "Preferences and
// session"): kept apart from main_window.cpp, which builds the editor itself.
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QToolBar>

#include "ui/widgets/main_window.h"
#include "ui/widgets/preferences_dialog.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_plot_panel.h"
#include "ui/widgets/vtk_opengl_widget.h"
#include "ui/widgets/welcome_page.h"

namespace railflex::widgets {

void MainWindow::showWelcomePage() {
  if (isWelcomePageShown()) return;
  updateRecentMenu();  // files may have gone since the list was made
  // The page takes the whole window: the docks go while it shows and come back with the editor. The layout
  // saved on close is the editor's.
  state_before_welcome_ = saveState();
  docks_hidden_by_welcome_.clear();
  for (auto* dock : findChildren<QDockWidget*>())
    if (dock->isVisibleTo(this) && !dock->isFloating()) {
      docks_hidden_by_welcome_.emplace_back(dock);
      dock->hide();
    }
  stack_->setCurrentWidget(welcome_);
  setWindowTitle(tr("Welcome - RailFlex"));
  setWindowModified(false);
}

bool MainWindow::isWelcomePageShown() const {
  return stack_->currentWidget() == welcome_;
}

void MainWindow::showEditor() {
  if (!isWelcomePageShown()) return;
  stack_->setCurrentWidget(editor_);
  for (const auto& dock : docks_hidden_by_welcome_)
    if (dock) dock->show();
  docks_hidden_by_welcome_.clear();
  state_before_welcome_.clear();
  updateTitle();
}

void MainWindow::openPreferences() {
  auto* dialog = new PreferencesDialog(preferences_, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &PreferencesDialog::applied, this, &MainWindow::applyPreferences);
  dialog->open();
}

void MainWindow::applyPreferences(const Preferences& p) {
  const bool units_changed = p.units != preferences_.units;
  preferences_ = p;
  scale_->setValue(p.magnification);
  browser_->setUnits(p.units);
  for (auto* plot : plots()) plot->setUnits(p.units);
  if (units_changed) configureRunPlot(run_plot_channels_, run_plot_wheelsets_, run_plot_end_time_);
  trimRecentFiles(p.max_recent_files);
  updateRecentMenu();
}

void MainWindow::configureRunPlot(const std::vector<engine::Channel>& channels,
                                  const std::vector<std::string>& wheelsets, double end_time) {
  run_plot_channels_ = channels;
  run_plot_wheelsets_ = wheelsets;
  run_plot_end_time_ = end_time;
  plot_.configure(scene::standardPanels(channels, wheelsets, preferences_.units), end_time);
  for (const auto& s : samples_) plot_.append(s.t, s.values);
  if (!samples_.empty()) plot_.refresh();
  plot_view_->render();
}

std::vector<QSplitter*> MainWindow::sessionSplitters() const {
  std::vector<QSplitter*> out;
  for (const char* name : {"main-split", "tree-split", "property-split"})
    if (auto* splitter = findChild<QSplitter*>(name)) out.push_back(splitter);
  return out;
}

void MainWindow::restoreSession() {
  const auto session = WindowSession::load();
  if (!session.geometry.isEmpty()) restoreGeometry(session.geometry);
  // Docks and toolbars by object name: the Results panel and Plot 1 (later plot docks are made on demand).
  if (!session.state.isEmpty()) restoreState(session.state);
  for (auto* splitter : sessionSplitters())
    if (const QByteArray state = splitterState(splitter->objectName()); !state.isEmpty()) splitter->restoreState(state);
}

void MainWindow::saveSession() const {
  WindowSession{saveGeometry(), isWelcomePageShown() ? state_before_welcome_ : saveState()}.save();
  for (auto* splitter : sessionSplitters()) saveSplitterState(splitter->objectName(), splitter->saveState());
}

}  // namespace railflex::widgets
