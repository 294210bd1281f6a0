// GUI tests of what the main window keeps between sessions and shows on start (docs/gui.md "Welcome page",
// "Preferences and session", "Toolbar icons"): the window icon, the session's layout restored, the
// preferences stored and applied at once, the welcome page's examples and recent files, the toolbar's own
// icons. Settings go to the test process's own folder (tests/ui/gui_test_support.h). Screenshots in
// build/screenshots/welcome_*.png, preferences_dialog.png, toolbar_*.png.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStyleFactory>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>

#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/model/scenario.h"
#include "test_support.h"
#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/action_icons.h"
#include "ui/widgets/app_settings.h"
#include "ui/widgets/example_catalog.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/preferences_dialog.h"
#include "ui/widgets/profile_window.h"
#include "ui/widgets/result_browser.h"
#include "ui/widgets/result_plot_panel.h"
#include "ui/widgets/scenario_document.h"
#include "ui/widgets/welcome_page.h"

namespace railflex {
namespace {

namespace fs = std::filesystem;
using testing::screenshotFolder;

QString qs(const fs::path& p) {
  return QString::fromStdString(p.string());
}

void start() {
  testing::guiApplication();
  QSettings().clear();  // each test from the defaults, also when several run in one process
}

// The scenario files of the source tree's examples/, read here on their own (not with listExamples).
std::vector<fs::path> exampleScenarios() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(RAILFLEX_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    if (nlohmann::json::parse(in).value("format", "") == "railflex-scenario") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool sameImage(const QIcon& icon, const QString& resource, int size) {
  const QImage shown = icon.pixmap(size, size).toImage().convertToFormat(QImage::Format_ARGB32);
  const QImage drawn = QImage(resource).convertToFormat(QImage::Format_ARGB32);
  return !drawn.isNull() && shown == drawn;
}

TEST(SessionGui, TestSettingsAreTheProcessOwnNotTheUsers) {
  start();
  const QString file = QSettings().fileName();
  EXPECT_TRUE(file.startsWith(qs(testing::settingsFolder()))) << file.toStdString();
  EXPECT_FALSE(file.startsWith(QDir::homePath() + "/.config")) << file.toStdString();
}

TEST(SessionGui, MainWindowShowsTheApplicationIcon) {
  start();
  QApplication::setWindowIcon(widgets::applicationIcon());  // as app/gui/main.cpp
  ASSERT_FALSE(QApplication::windowIcon().isNull());
  ASSERT_FALSE(QApplication::windowIcon().pixmap(48, 48).isNull()) << "the application icon is not compiled in";
  widgets::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  // No icon of the window's own (it used to set the style's computer icon over the application's).
  EXPECT_FALSE(window.testAttribute(Qt::WA_SetWindowIcon));
  EXPECT_EQ(window.windowIcon().cacheKey(), QApplication::windowIcon().cacheKey());
  EXPECT_EQ(window.windowIcon().pixmap(48, 48).toImage(), QApplication::windowIcon().pixmap(48, 48).toImage());
}

TEST(SessionGui, ToolbarActionsHaveTheirOwnIconsFromTheResources) {
  start();
  for (const QString& name : widgets::actionIconNames())
    for (int size : {16, 24, 32, 48}) {
      const QString resource = QString(":/icons/actions/%1-%2.png").arg(name).arg(size);
      const QImage image(resource);
      EXPECT_FALSE(image.isNull()) << resource.toStdString();
      EXPECT_EQ(image.size(), QSize(size, size)) << resource.toStdString();
    }
  EXPECT_TRUE(widgets::actionIcon("no-such-icon").isNull());

  widgets::MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* bar = window.findChild<QToolBar*>("main-toolbar");
  ASSERT_NE(bar, nullptr);
  std::vector<QAction*> actions;
  for (auto* a : bar->actions())
    if (!a->isSeparator() && !a->icon().isNull()) actions.push_back(a);
  const QStringList expected{"new",  "open", "open-result", "save", "undo",
                             "redo", "run",  "pause",       "stop", "reset-view"};
  ASSERT_EQ(actions.size(), static_cast<size_t>(expected.size()));
  for (size_t i = 0; i < actions.size(); ++i) {
    const QString& name = expected[static_cast<int>(i)];
    for (int size : {16, 24, 32})
      EXPECT_TRUE(sameImage(actions[i]->icon(), QString(":/icons/actions/%1-%2.png").arg(name).arg(size), size))
          << actions[i]->text().toStdString() << " does not show " << name.toStdString() << " at " << size;
  }
  const QImage shot = bar->grab().toImage();
  shot.save(qs(screenshotFolder() / "toolbar_light.png"));

  // The profile window's Open, Undo, Redo and Reset view are the same pictures.
  widgets::ProfileWindow profiles;
  auto* profile_bar = profiles.findChild<QToolBar*>("profile-toolbar");
  ASSERT_NE(profile_bar, nullptr);
  int own = 0;
  for (auto* a : profile_bar->actions())
    for (const char* name : {"open", "undo", "redo", "reset-view"})
      own += sameImage(a->icon(), QString(":/icons/actions/%1-24.png").arg(QLatin1String(name)), 24) ? 1 : 0;
  EXPECT_GE(own, 4) << "the profile window's toolbar does not use the RailFlex icons";
}

TEST(SessionGui, LayoutIsRestoredInTheNextSession) {
  start();
  std::vector<QList<int>> sizes;
  {
    widgets::MainWindow window;
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    window.resize(1180, 760);
    window.resultsDock()->hide();
    for (auto* splitter : window.sessionSplitters()) {
      QList<int> s = splitter->sizes();
      ASSERT_GE(s.size(), 2);
      const int moved = s[0] / 3;  // move the first handle by a third of the first part
      s[0] -= moved;
      s[1] += moved;
      splitter->setSizes(s);
    }
    QTest::qWait(50);
    ASSERT_EQ(window.sessionSplitters().size(), 3u);
    for (auto* splitter : window.sessionSplitters()) sizes.push_back(splitter->sizes());
    ASSERT_TRUE(window.close());
  }
  widgets::MainWindow next;
  next.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&next));
  QTest::qWait(50);
  EXPECT_EQ(next.size(), QSize(1180, 760));
  EXPECT_FALSE(next.resultsDock()->isVisible()) << "the hidden Results panel came back";
  const auto splitters = next.sessionSplitters();
  ASSERT_EQ(splitters.size(), sizes.size());
  for (size_t i = 0; i < splitters.size(); ++i)
    EXPECT_EQ(splitters[i]->sizes(), sizes[i]) << splitters[i]->objectName().toStdString();
}

TEST(SessionGui, PreferencesAreStoredAndTakenAtOnce) {
  start();
  // A short run's result, open in the Results panel and plotted, to see the units change.
  auto scenario = model::loadScenario(testing::exampleScenario());
  scenario.simulation.end_time = 0.2;
  const auto model = engine::Model::finalize(scenario);
  engine::RunObserver observer;
  const fs::path result = screenshotFolder() / "session-run" / "results.h5";
  fs::create_directories(result.parent_path());
  ASSERT_EQ(engine::runModel(*model, result, observer).status, engine::RunStatus::Completed);

  widgets::MainWindow window;
  ASSERT_TRUE(window.openFile(qs(testing::exampleScenario())));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.openResult(qs(result));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window.openResults().empty() && !window.isLoadingResults(); }, 20000));
  const int id = window.openResults().back()->id;
  window.plotChannel(id, "/wheelset1/y");
  auto* plot = window.currentPlot();
  ASSERT_NE(plot, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !plot->isBusy() && !plot->shownSpec().curves.empty(); }, 20000));
  auto* item = window.resultBrowser()->channelItem(id, "/wheelset1/y");
  ASSERT_NE(item, nullptr);
  EXPECT_EQ(item->text(1), "mm");
  EXPECT_EQ(plot->shownSpec().y_label, "value [mm]");
  const double y0_mm = plot->shownSpec().curves[0].y[0];
  EXPECT_NEAR(y0_mm, 1e3 * scenario.wheelsets[0].initial.y, 1e-9);
  EXPECT_EQ(window.magnificationField()->value(), 10);
  ASSERT_EQ(window.runPlot().panels().size(), 2u);
  EXPECT_EQ(window.runPlot().panels()[0].y_label, "y [mm]");
  EXPECT_EQ(window.runPlot().panels()[1].y_label, "N [kN]");

  // Edit > Preferences (Ctrl+,) as a user: SI units, magnification 25, 3 recent files, reopen on start.
  for (const char* f : {"a.json", "b.json", "c.json", "d.json"}) widgets::addRecentFile(qs(screenshotFolder() / f));
  ASSERT_EQ(widgets::recentFiles().size(), 5);  // and the example opened
  auto* open_preferences = window.findChild<QAction*>("preferences");
  ASSERT_NE(open_preferences, nullptr);
  EXPECT_EQ(open_preferences->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Comma));
  open_preferences->trigger();
  auto* dialog = window.findChild<widgets::PreferencesDialog*>();
  ASSERT_NE(dialog, nullptr) << "Edit > Preferences opened no dialog";
  ASSERT_TRUE(QTest::qWaitForWindowExposed(dialog));
  dialog->unitsField()->setCurrentIndex(dialog->unitsField()->findData(static_cast<int>(results::UnitSystem::SI)));
  dialog->magnificationField()->setValue(25);
  dialog->recentFilesField()->setValue(3);
  dialog->startField()->setCurrentIndex(1);
  dialog->grab().save(qs(screenshotFolder() / "preferences_dialog.png"));
  dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Apply)->click();

  // Taken at once ...
  EXPECT_EQ(window.magnificationField()->value(), 25);
  EXPECT_DOUBLE_EQ(window.scene().displacementScale(), 25);
  EXPECT_EQ(item->text(1), "m");
  ASSERT_TRUE(QTest::qWaitFor([&] { return !plot->isBusy(); }, 20000));
  EXPECT_EQ(plot->shownSpec().y_label, "value [m]");
  EXPECT_NEAR(plot->shownSpec().curves[0].y[0], y0_mm * 1e-3, 1e-12);
  EXPECT_EQ(window.runPlot().panels()[0].y_label, "y [m]");
  EXPECT_EQ(window.runPlot().panels()[1].y_label, "N [N]");
  EXPECT_DOUBLE_EQ(window.runPlot().panels()[1].series.at(0).scale, 1.0);
  EXPECT_EQ(window.recentMenu()->actions().size(), 3);
  EXPECT_EQ(widgets::recentFiles().size(), 3);
  // ... and stored: a new window (the next session) starts with them.
  const auto stored = widgets::Preferences::load();
  EXPECT_EQ(stored.units, results::UnitSystem::SI);
  EXPECT_EQ(stored.magnification, 25);
  EXPECT_EQ(stored.max_recent_files, 3);
  EXPECT_TRUE(stored.reopen_last_scenario);
  dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Cancel)->click();
  widgets::MainWindow next;
  EXPECT_EQ(next.magnificationField()->value(), 25);
  EXPECT_EQ(next.preferences(), stored);

  // Bad stored values give the defaults or the nearest allowed value, not a broken window.
  QSettings().setValue("preferences/magnification", "lots");
  QSettings().setValue("preferences/maxRecentFiles", 5000);
  const auto repaired = widgets::Preferences::load();
  EXPECT_EQ(repaired.magnification, widgets::Preferences{}.magnification);
  EXPECT_EQ(repaired.max_recent_files, widgets::Preferences::kMaxRecentFiles);
}

TEST(SessionGui, WelcomePageListsEveryExampleAndOpensOne) {
  start();
  const fs::path car = fs::canonical(fs::path(RAILFLEX_SOURCE_DIR) / "examples" / "two-bogie-car.json");
  widgets::addRecentFile(qs(screenshotFolder() / "gone.json"));  // a recent file since removed
  widgets::addRecentFile(qs(car));
  widgets::MainWindow window;
  window.newScenario();
  window.showWelcomePage();  // as app/gui/main.cpp does without a file
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.isWelcomePageShown());
  EXPECT_FALSE(window.resultsDock()->isVisible()) << "the docks stay beside the welcome page";

  const auto examples = exampleScenarios();
  ASSERT_GE(examples.size(), 10u);
  const auto cards = window.welcomePage()->exampleCards();
  ASSERT_EQ(cards.size(), examples.size());
  for (size_t i = 0; i < cards.size(); ++i) {
    EXPECT_EQ(fs::path(cards[i]->file().toStdString()), fs::canonical(examples[i]));
    EXPECT_FALSE(widgets::examplePicture(cards[i]->file()).isNull())
        << examples[i].filename() << " has no picture: run scripts/render-example-pictures.sh";
    EXPECT_TRUE(cards[i]->isVisible());
  }
  // The recent scenarios that still exist, the last one first.
  ASSERT_EQ(window.welcomePage()->recentList()->count(), 1);
  EXPECT_EQ(window.welcomePage()->recentList()->item(0)->data(Qt::UserRole).toString(), qs(car));
  // Descriptions and names come from the files.
  const auto listed = widgets::listExamples(qs(fs::path(RAILFLEX_SOURCE_DIR) / "examples"));
  ASSERT_EQ(listed.size(), examples.size());
  for (const auto& e : listed) {
    EXPECT_FALSE(e.description.isEmpty()) << e.file.toStdString();
    EXPECT_NE(e.name, QFileInfo(e.file).completeBaseName()) << e.file.toStdString() << " has no name";
  }
  // More than one column of cards at the window's width.
  ASSERT_GE(cards.size(), 2u);
  EXPECT_EQ(cards[0]->y(), cards[1]->y()) << "the cards are in one column";
  testing::windowPicture(window).save(qs(screenshotFolder() / "welcome_page.png"));

  // A click on the Klingel example opens it, in the editor with its docks.
  const fs::path klingel = fs::canonical(fs::path(RAILFLEX_SOURCE_DIR) / "examples" / "wheelset-klingel.json");
  widgets::ExampleCard* card = nullptr;
  for (auto* c : cards)
    if (fs::path(c->file().toStdString()) == klingel) card = c;
  ASSERT_NE(card, nullptr);
  window.welcomePage()->findChild<QScrollArea*>()->ensureWidgetVisible(card);
  QTest::mouseClick(card, Qt::LeftButton);
  EXPECT_FALSE(window.isWelcomePageShown());
  EXPECT_EQ(window.document()->file(), klingel);
  EXPECT_TRUE(window.resultsDock()->isVisible());

  // It is now the first recent scenario, on the welcome page too.
  window.document()->edit("/vehicle/wheelsets/0/mass", 1600.0, "test");
  QTest::qWait(50);
  window.showWelcomePage();
  ASSERT_GE(window.welcomePage()->recentList()->count(), 1);
  EXPECT_EQ(window.welcomePage()->recentList()->item(0)->data(Qt::UserRole).toString(), qs(klingel));
  // With an unsaved edit, choosing another example asks first; Cancel keeps the edited scenario.
  QString asked;
  QTimer::singleShot(300, [&] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      asked = box->text();
      box->button(QMessageBox::Cancel)->click();
    }
  });
  QTest::mouseClick(cards.front(), Qt::LeftButton);
  EXPECT_TRUE(asked.contains("unsaved")) << asked.toStdString();
  EXPECT_EQ(window.document()->file(), klingel);
  EXPECT_TRUE(window.document()->isModified());
  EXPECT_TRUE(window.isWelcomePageShown());
  window.document()->undoStack()->setClean();  // no question when the window goes
}

TEST(SessionGui, WelcomePageOnADarkPalette) {
  start();
  // The icons and the cards must read on a dark palette as on a light one (a look for the reader).
  QApplication::setStyle(QStyleFactory::create("Fusion"));
  QPalette dark;
  dark.setColor(QPalette::Window, QColor(53, 53, 53));
  dark.setColor(QPalette::WindowText, Qt::white);
  dark.setColor(QPalette::Base, QColor(35, 35, 35));
  dark.setColor(QPalette::Text, Qt::white);
  dark.setColor(QPalette::Button, QColor(53, 53, 53));
  dark.setColor(QPalette::ButtonText, Qt::white);
  dark.setColor(QPalette::PlaceholderText, QColor(160, 160, 160));
  dark.setColor(QPalette::Mid, QColor(90, 90, 90));
  QApplication::setPalette(dark);
  widgets::MainWindow window;
  window.newScenario();
  window.showWelcomePage();
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const QImage shot = testing::windowPicture(window);
  shot.save(qs(screenshotFolder() / "welcome_page_dark.png"));
  window.findChild<QToolBar*>("main-toolbar")->grab().save(qs(screenshotFolder() / "toolbar_dark.png"));
  EXPECT_GT(testing::pixelsNear(shot, QColor(53, 53, 53), 10), shot.width() * shot.height() / 4);
}

}  // namespace
}  // namespace railflex
