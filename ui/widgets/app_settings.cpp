#include "ui/widgets/app_settings.h"

#include <algorithm>
#include <cmath>

#include <QSettings>

namespace railflex::widgets {

namespace {
const char* const kUnitsKey = "preferences/units";
const char* const kMagnificationKey = "preferences/magnification";
const char* const kMaxRecentKey = "preferences/maxRecentFiles";
const char* const kReopenKey = "preferences/reopenLastScenario";
const char* const kRecentKey = "recentFiles";  // the key of earlier versions, kept so their list stays
const char* const kGeometryKey = "session/geometry";
const char* const kStateKey = "session/windowState";

QString splitterKey(const QString& name) {
  return "session/splitters/" + name;
}
}  // namespace

Preferences Preferences::load() {
  const QSettings settings;
  Preferences p;
  p.units = settings.value(kUnitsKey).toString() == "si" ? results::UnitSystem::SI : results::UnitSystem::Engineering;
  bool ok = false;
  const double k = settings.value(kMagnificationKey).toDouble(&ok);
  if (ok && std::isfinite(k)) p.magnification = std::clamp(k, kMinMagnification, kMaxMagnification);
  const int n = settings.value(kMaxRecentKey).toInt(&ok);
  if (ok) p.max_recent_files = std::clamp(n, kMinRecentFiles, kMaxRecentFiles);
  p.reopen_last_scenario = settings.value(kReopenKey, false).toBool();
  return p;
}

void Preferences::save() const {
  QSettings settings;
  settings.setValue(kUnitsKey, units == results::UnitSystem::SI ? "si" : "engineering");
  settings.setValue(kMagnificationKey, magnification);
  settings.setValue(kMaxRecentKey, max_recent_files);
  settings.setValue(kReopenKey, reopen_last_scenario);
}

QStringList recentFiles() {
  QStringList files = QSettings().value(kRecentKey).toStringList();
  files.removeAll(QString());
  const int max = Preferences::load().max_recent_files;
  while (files.size() > max) files.removeLast();
  return files;
}

void addRecentFile(const QString& file) {
  QStringList files = QSettings().value(kRecentKey).toStringList();
  files.removeAll(file);
  files.prepend(file);
  QSettings().setValue(kRecentKey, files);
  trimRecentFiles(Preferences::load().max_recent_files);
}

void trimRecentFiles(int max) {
  QSettings settings;
  QStringList files = settings.value(kRecentKey).toStringList();
  if (files.size() <= max) return;
  while (files.size() > max) files.removeLast();
  settings.setValue(kRecentKey, files);
}

WindowSession WindowSession::load() {
  const QSettings settings;
  return {settings.value(kGeometryKey).toByteArray(), settings.value(kStateKey).toByteArray()};
}

void WindowSession::save() const {
  QSettings settings;
  settings.setValue(kGeometryKey, geometry);
  settings.setValue(kStateKey, state);
}

QByteArray splitterState(const QString& name) {
  return QSettings().value(splitterKey(name)).toByteArray();
}

void saveSplitterState(const QString& name, const QByteArray& state) {
  QSettings().setValue(splitterKey(name), state);
}

}  // namespace railflex::widgets
