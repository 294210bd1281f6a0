#include "ui/widgets/result_browser.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>

#include <QDateTime>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

namespace railflex::widgets {

namespace {
constexpr int kResultRole = Qt::UserRole;
constexpr int kPathRole = Qt::UserRole + 1;
constexpr int kSiUnitRole = Qt::UserRole + 2;  // the channel's unit in the file, for the unit column

QString statusText(const std::string& status) {
  if (status == "running") return QObject::tr("running (still being written, or the run was killed)");
  return QString::fromStdString(status);
}
}  // namespace

// The channel tree: drags carry "<result id>\t<path>" lines (kChannelMime) to the plot panels.
class ChannelTree : public QTreeWidget {
 public:
  using QTreeWidget::QTreeWidget;

 protected:
  QStringList mimeTypes() const override { return {kChannelMime}; }
  QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override {
    QString text;
    for (const auto* item : items)
      if (item->data(0, kPathRole).isValid())
        text += QString::number(item->data(0, kResultRole).toInt()) + '\t' + item->data(0, kPathRole).toString() + '\n';
    if (text.isEmpty()) return nullptr;
    auto* mime = new QMimeData;
    mime->setData(kChannelMime, text.toUtf8());
    return mime;
  }
};

ResultBrowser::ResultBrowser(QWidget* parent) : QTabWidget(parent) {
  auto* channels = new QWidget(this);
  auto* channels_layout = new QVBoxLayout(channels);
  channels_layout->setContentsMargins(4, 4, 4, 4);
  filter_ = new QLineEdit(channels);
  filter_->setPlaceholderText(tr("Filter channels (e.g. contact/left/fn)"));
  filter_->setClearButtonEnabled(true);
  tree_ = new ChannelTree(channels);
  tree_->setColumnCount(3);
  tree_->setHeaderLabels({tr("Channel"), tr("Unit"), tr("Description")});
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  tree_->setDragEnabled(true);
  tree_->setDragDropMode(QAbstractItemView::DragOnly);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Interactive);
  tree_->setColumnWidth(0, 200);
  tree_->setColumnWidth(1, 60);
  tree_->setToolTip(tr("Double-click a channel, or drag it onto a plot, to plot it"));
  close_ = new QPushButton(tr("Close Result"), channels);
  close_->setToolTip(tr("Close the selected result file: its curves leave the plots, the file is released"));
  close_->setEnabled(false);
  channels_layout->addWidget(filter_);
  channels_layout->addWidget(tree_, 1);
  channels_layout->addWidget(close_, 0, Qt::AlignRight);
  connect(close_, &QPushButton::clicked, this, [this] {
    if (const int id = currentResultId(); id >= 0) emit closeRequested(id);
  });
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(tree_, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
    const auto* item = tree_->itemAt(at);
    if (!item) return;
    const int id = item->data(0, kResultRole).toInt();
    QMenu menu(this);
    if (const QString path = item->data(0, kPathRole).toString(); !path.isEmpty()) {
      menu.addAction(tr("Plot"), this, [this, id, path] { emit channelActivated(id, path); });
      menu.addAction(tr("Use as X Axis of the Current Plot"), this, [this, path] { emit xAxisRequested(path); });
      menu.addSeparator();
    }
    menu.addAction(tr("Close Result"), this, [this, id] { emit closeRequested(id); });
    menu.exec(tree_->viewport()->mapToGlobal(at));
  });
  addTab(channels, tr("Channels"));
  connect(filter_, &QLineEdit::textChanged, this, &ResultBrowser::applyFilter);
  connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
    if (item->data(0, kPathRole).isValid())
      emit channelActivated(item->data(0, kResultRole).toInt(), item->data(0, kPathRole).toString());
  });
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!item) return;
    const int id = item->data(0, kResultRole).toInt();
    for (const auto& r : results_)
      if (r->id == id) showInfo(r.get());
  });

  auto* runs = new QWidget(this);
  auto* runs_layout = new QVBoxLayout(runs);
  runs_layout->setContentsMargins(4, 4, 4, 4);
  runs_title_ = new QLabel(tr("No scenario file: its runs are listed once it is saved"), runs);
  runs_title_->setWordWrap(true);
  runs_ = new QTreeWidget(runs);
  runs_->setColumnCount(5);
  runs_->setHeaderLabels({tr("Run"), tr("Status"), tr("Date"), tr("Wall [s]"), tr("Steps")});
  runs_->setRootIsDecorated(false);
  runs_->setToolTip(tr("Double-click a run to open its results"));
  auto* refresh = new QPushButton(tr("Refresh"), runs);
  runs_layout->addWidget(runs_title_);
  runs_layout->addWidget(runs_, 1);
  runs_layout->addWidget(refresh, 0, Qt::AlignRight);
  addTab(runs, tr("Runs"));
  connect(refresh, &QPushButton::clicked, this, &ResultBrowser::refreshRunsRequested);
  connect(runs_, &QTreeWidget::itemDoubleClicked, this,
          [this](QTreeWidgetItem* item) { emit runOpenRequested(item->data(0, kPathRole).toString()); });

  auto* info = new QWidget(this);
  auto* info_layout = new QVBoxLayout(info);
  info_layout->setContentsMargins(4, 4, 4, 4);
  info_ = new QLabel(tr("No result open: File > Open Result... (Ctrl+Shift+O)"), info);
  info_->setWordWrap(true);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  scenario_ = new QPlainTextEdit(info);
  scenario_->setReadOnly(true);
  scenario_->setLineWrapMode(QPlainTextEdit::NoWrap);
  scenario_->setPlaceholderText(tr("The scenario the run used (from the file, /run/scenario), read-only"));
  info_layout->addWidget(info_);
  info_layout->addWidget(scenario_, 1);
  addTab(info, tr("Run"));
}

QTreeWidget* ResultBrowser::channelTree() const {
  return tree_;
}

void ResultBrowser::addResult(std::shared_ptr<const OpenResult> result) {
  auto* top = new QTreeWidgetItem(tree_);
  top->setText(0, result->label);
  top->setText(2, statusText(result->info.status));
  top->setToolTip(0, QString::fromStdString(result->file.string()));
  top->setData(0, kResultRole, result->id);
  top->setFlags(top->flags() & ~Qt::ItemIsDragEnabled);
  // Groups as in the file: every path component but the last is a folder.
  std::map<QString, QTreeWidgetItem*> groups;
  for (const auto& c : result->channels) {
    const QString path = QString::fromStdString(c.path);
    const QStringList parts = path.split('/', Qt::SkipEmptyParts);
    QTreeWidgetItem* parent = top;
    QString prefix;
    for (int i = 0; i + 1 < parts.size(); ++i) {
      prefix += '/' + parts[i];
      auto& group = groups[prefix];
      if (!group) {
        group = new QTreeWidgetItem(parent);
        group->setText(0, parts[i]);
        group->setData(0, kResultRole, result->id);
        group->setFlags(group->flags() & ~Qt::ItemIsDragEnabled);
      }
      parent = group;
    }
    auto* item = new QTreeWidgetItem(parent);
    item->setText(0, parts.isEmpty() ? path : parts.back());
    item->setText(1, QString::fromStdString(results::displayUnit(c.unit, units_).unit));
    item->setData(1, kSiUnitRole, QString::fromStdString(c.unit));
    item->setText(2, QString::fromStdString(c.description));
    item->setToolTip(0, path);
    item->setToolTip(2, QString::fromStdString(c.description));
    item->setData(0, kResultRole, result->id);
    item->setData(0, kPathRole, path);
  }
  top->setExpanded(true);
  for (int i = 0; i < top->childCount(); ++i) top->child(i)->setExpanded(result->channels.size() < 200);
  results_.push_back(result);
  close_->setEnabled(true);
  showInfo(result.get());
  applyFilter(filter_->text());
}

void ResultBrowser::removeResult(int result_id) {
  for (int i = tree_->topLevelItemCount() - 1; i >= 0; --i)
    if (tree_->topLevelItem(i)->data(0, kResultRole).toInt() == result_id) delete tree_->takeTopLevelItem(i);
  std::erase_if(results_, [&](const auto& r) { return r->id == result_id; });
  close_->setEnabled(!results_.empty());
  if (!results_.empty()) {
    showInfo(results_.back().get());
  } else {
    info_->setText(tr("No result open: File > Open Result... (Ctrl+Shift+O)"));
    scenario_->clear();
  }
}

void ResultBrowser::updateResult(std::shared_ptr<const OpenResult> result) {
  for (auto& r : results_)
    if (r->id == result->id) r = result;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (auto* top = tree_->topLevelItem(i); top->data(0, kResultRole).toInt() == result->id)
      top->setText(2, statusText(result->info.status));
  if (currentResultId() == result->id) showInfo(result.get());
}

int ResultBrowser::currentResultId() const {
  if (const auto* item = tree_->currentItem(); item && item->data(0, kResultRole).isValid())
    return item->data(0, kResultRole).toInt();
  return results_.empty() ? -1 : results_.back()->id;
}

void ResultBrowser::setRuns(const std::vector<results::RunEntry>& runs, const QString& scenario_name) {
  runs_->clear();
  runs_title_->setText(scenario_name.isEmpty() ? tr("No scenario file: its runs are listed once it is saved")
                                               : tr("Last runs of %1 (newest first)").arg(scenario_name));
  for (const auto& run : runs) {
    auto* item = new QTreeWidgetItem(runs_);
    item->setText(0, QString::fromStdString(run.folder));
    item->setText(1, statusText(run.status));
    const auto written = std::chrono::file_clock::to_sys(run.written);
    item->setText(
        2,
        QDateTime::fromSecsSinceEpoch(std::chrono::system_clock::to_time_t(written)).toString("yyyy-MM-dd hh:mm:ss"));
    item->setText(3, QString::number(run.wall_seconds, 'f', 2));
    item->setText(4, QString::number(static_cast<long long>(run.steps)));
    item->setData(0, kPathRole, QString::fromStdString(run.result.string()));
    item->setToolTip(0, QString::fromStdString(run.result.string()));
  }
  for (int c = 0; c < 5; ++c) runs_->resizeColumnToContents(c);
}

void ResultBrowser::setUnits(results::UnitSystem units) {
  units_ = units;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if (const QVariant si = (*it)->data(1, kSiUnitRole); si.isValid())
      (*it)->setText(1, QString::fromStdString(results::displayUnit(si.toString().toStdString(), units).unit));
}

QTreeWidgetItem* ResultBrowser::channelItem(int result_id, const QString& path) const {
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if ((*it)->data(0, kResultRole).toInt() == result_id && (*it)->data(0, kPathRole).toString() == path) return *it;
  return nullptr;
}

int ResultBrowser::visibleChannelCount() const {
  int n = 0;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if ((*it)->data(0, kPathRole).isValid() && !(*it)->isHidden()) ++n;
  return n;
}

void ResultBrowser::applyFilter(const QString& text) {
  // A channel shows when its path or description holds every word typed; its groups show with it.
  const QStringList words = text.split(' ', Qt::SkipEmptyParts);
  std::function<bool(QTreeWidgetItem*)> visit = [&](QTreeWidgetItem* item) {
    bool any = false;
    if (item->data(0, kPathRole).isValid()) {
      const QString hay = item->data(0, kPathRole).toString() + ' ' + item->text(2);
      any = std::all_of(words.begin(), words.end(),
                        [&](const QString& w) { return hay.contains(w, Qt::CaseInsensitive); });
    }
    for (int i = 0; i < item->childCount(); ++i) any = visit(item->child(i)) || any;
    item->setHidden(!any);
    if (any && !words.isEmpty() && item->childCount() > 0) item->setExpanded(true);
    return any;
  };
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    visit(tree_->topLevelItem(i));
    tree_->topLevelItem(i)->setHidden(false);  // the run stays, even with nothing matching
  }
}

QString ResultBrowser::runInfoText() const {
  return info_->text();
}

void ResultBrowser::showInfo(const OpenResult* r) {
  QString text = tr("<b>%1</b><br>%2<br>Status: <b>%3</b>")
                     .arg(r->label.toHtmlEscaped(), QString::fromStdString(r->file.string()).toHtmlEscaped(),
                          statusText(r->info.status).toHtmlEscaped());
  if (!r->info.message.empty()) text += "<br>" + QString::fromStdString(r->info.message).toHtmlEscaped();
  text += tr("<br>%1 channels, %2 samples to t = %3 s; wall time %4 s, %5 solver steps; RailFlex %6")
              .arg(r->channels.size())
              .arg(r->time.size())
              .arg(r->time.empty() ? 0.0 : r->time.back(), 0, 'f', 3)
              .arg(r->info.wall_seconds, 0, 'f', 2)
              .arg(static_cast<long long>(r->steps))
              .arg(QString::fromStdString(r->info.program_version).toHtmlEscaped());
  info_->setText(text);
  QString scenario = QString::fromStdString(r->info.scenario);
  try {
    scenario = QString::fromStdString(nlohmann::json::parse(r->info.scenario).dump(2));
  } catch (const std::exception&) {
  }
  scenario_->setPlainText(scenario);
}

}  // namespace railflex::widgets
