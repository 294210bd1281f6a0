#pragma once
// What the GUI keeps between sessions in QSettings (docs/gui.md "Preferences and session"): the
// preferences of Edit > Preferences, the recent scenarios, and the main window's layout. One place for the
// keys, and every value read back checked (a missing or bad value gives the default).
#include <QByteArray>
#include <QString>
#include <QStringList>

#include "core/results/result_display.h"

namespace railflex::widgets {

struct Preferences {
  // Units of the result channels in the Results panel, the plot docks, their CSV export and the run's
  // plots. The property editor always shows the scenario's own SI units.
  results::UnitSystem units = results::UnitSystem::Engineering;
  double magnification = 10;          // of displacements, yaw and roll in the 3D view, set on start and when changed
  int max_recent_files = 8;           // File > Open Recent and the welcome page
  bool reopen_last_scenario = false;  // started without a file: reopen the last scenario, not the welcome page

  static constexpr double kMinMagnification = 1, kMaxMagnification = 1000;
  static constexpr int kMinRecentFiles = 1, kMaxRecentFiles = 30;

  static Preferences load();
  void save() const;
  bool operator==(const Preferences&) const = default;
};

// The recent scenarios, newest first, at most Preferences::max_recent_files of them.
QStringList recentFiles();
void addRecentFile(const QString& file);
// Keeps the first `max` (after the preference was lowered).
void trimRecentFiles(int max);

// The main window's layout: geometry, docks and toolbars, splitter positions by splitter name.
struct WindowSession {
  QByteArray geometry;
  QByteArray state;
  static WindowSession load();
  void save() const;
};
QByteArray splitterState(const QString& name);
void saveSplitterState(const QString& name, const QByteArray& state);

}  // namespace railflex::widgets
