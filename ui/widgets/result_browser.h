#pragma once
// The Results panel (docs/gui.md "Results"): the channel browser of every open result file (a tree grouped
// as in the file: wheelset, contact/left, elastic/<point>, bodies, force elements; units and descriptions;
// a filter), the Runs list of the scenario (status, date, wall time, solver steps; each openable), and the
// run information of the selected result with its scenario, read-only.
#include <filesystem>
#include <memory>
#include <vector>

#include <QTabWidget>

#include "core/results/result_display.h"
#include "ui/widgets/result_plot_panel.h"

class QLabel;
class QPushButton;
class QLineEdit;
class QPlainTextEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace railflex::widgets {

class ChannelTree;

class ResultBrowser : public QTabWidget {
  Q_OBJECT
 public:
  explicit ResultBrowser(QWidget* parent = nullptr);

  void addResult(std::shared_ptr<const OpenResult> result);
  void removeResult(int result_id);
  // A newer read of an open result (same id, same channels): its status and run information.
  void updateResult(std::shared_ptr<const OpenResult> result);
  // The result of the current channel-tree item, else the newest open one; -1 when none is open.
  int currentResultId() const;
  void setRuns(const std::vector<results::RunEntry>& runs, const QString& scenario_name);
  // The units of the channel list's unit column (Edit > Preferences).
  void setUnits(results::UnitSystem units);

  QLineEdit* filter() const { return filter_; }
  QTreeWidget* channelTree() const;
  QTreeWidget* runList() const { return runs_; }
  QPushButton* closeButton() const { return close_; }
  QPlainTextEdit* scenarioText() const { return scenario_; }
  QString runInfoText() const;
  // The item of a channel (nullptr when absent): for tests and scripting.
  QTreeWidgetItem* channelItem(int result_id, const QString& path) const;
  int visibleChannelCount() const;  // channels not hidden by the filter

 signals:
  void channelActivated(int result_id, const QString& path);  // double-click
  void runOpenRequested(const QString& file);
  void refreshRunsRequested();
  void closeRequested(int result_id);
  void xAxisRequested(const QString& path);  // context menu: plot the current plot against this channel  // Close
                                             // Result: its context menu or the button under the tree

 private:
  void applyFilter(const QString& text);
  void showInfo(const OpenResult* result);

  ChannelTree* tree_;
  QLineEdit* filter_;
  QPushButton* close_;
  QTreeWidget* runs_;
  QLabel* runs_title_;
  QLabel* info_;
  QPlainTextEdit* scenario_;
  std::vector<std::shared_ptr<const OpenResult>> results_;
  results::UnitSystem units_ = results::UnitSystem::Engineering;
};

}  // namespace railflex::widgets
