#include "ui/widgets/track_property_panel.h"

#include <QComboBox>
#include <QHeaderView>
#include <QMenu>
#include <QToolButton>

#include "core/base/schema.h"
#include "ui/widgets/json_document.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/property_editor.h"
#include "ui/widgets/track_document.h"

namespace railflex::widgets {

using schema::ValueType;

namespace {

enum Column { kName = 0, kValue = 1, kUnit = 2 };
constexpr int kPointerRole = Qt::UserRole + 1;
constexpr int kArrayRole = Qt::UserRole + 2;  // 1: an array group, 2: an element of an array

// "/a/b/3" -> ("/a/b", 3); index -1 when the last token is not a number.
std::pair<std::string, int> splitIndex(const std::string& pointer) {
  const auto slash = pointer.rfind('/');
  if (slash == std::string::npos) return {pointer, -1};
  bool ok = false;
  const int index = QString::fromStdString(pointer.substr(slash + 1)).toInt(&ok);
  return ok ? std::pair{pointer.substr(0, slash), index} : std::pair{pointer, -1};
}

QString titleOf(const std::string& key) {
  QString t = QString::fromStdString(key).replace('_', ' ');
  if (!t.isEmpty()) t[0] = t[0].toUpper();
  return t;
}

bool problemAt(const Issue& issue, const std::string& pointer) {
  return issue.location == pointer || issue.location.rfind(pointer + "/", 0) == 0;
}

}  // namespace

TrackPropertyPanel::TrackPropertyPanel(TrackDocument* document, std::string pointer, const schema::ObjectSpec& spec,
                                       QWidget* parent)
    : TrackPropertyPanel(
          document, [document]() -> const std::vector<Issue>& { return document->issues(); },
          [document](const std::string& p) { return describeTrackPointer(document->json(), p); }, std::move(pointer),
          spec, parent) {
  setBaseFolder([document] { return document->baseDir(); });
}

TrackPropertyPanel::TrackPropertyPanel(JsonDocument* document, IssueSource issues, PointerName describe,
                                       std::string pointer, const schema::ObjectSpec& spec, QWidget* parent)
    : QTreeWidget(parent),
      document_(document),
      issues_(std::move(issues)),
      describe_(std::move(describe)),
      pointer_(std::move(pointer)),
      spec_(spec) {
  setColumnCount(3);
  setHeaderLabels({tr("Property"), tr("Value"), tr("Unit")});
  header()->setSectionResizeMode(kName, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(kValue, QHeaderView::Stretch);
  header()->setSectionResizeMode(kUnit, QHeaderView::ResizeToContents);
  header()->setStretchLastSection(false);
  setAlternatingRowColors(true);
  setUniformRowHeights(true);
  setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                  QAbstractItemView::AnyKeyPressed | QAbstractItemView::SelectedClicked);
  connect(this, &QTreeWidget::itemChanged, this, &TrackPropertyPanel::onItemChanged);
  connect(this, &QTreeWidget::currentItemChanged, this,
          [this](QTreeWidgetItem* item, QTreeWidgetItem*) { emitHelp(item); });
}

void TrackPropertyPanel::refresh() {
  updating_ = true;
  const QString current = currentItem() ? currentItem()->data(0, kPointerRole).toString() : QString();
  clear();
  addObject(invisibleRootItem(), pointer_, spec_);
  expandAll();
  for (QTreeWidgetItem* item : collapsed_) item->setExpanded(false);
  collapsed_.clear();
  if (auto* item = itemOf(current.toStdString())) setCurrentItem(item);
  updating_ = false;
}

void TrackPropertyPanel::addObject(QTreeWidgetItem* parent, const std::string& pointer,
                                   const schema::ObjectSpec& spec) {
  const auto& issues = issues_();
  for (const auto& f : spec.fields) {
    if (f.type == ValueType::ObjectArray && show_arrays_ && f.object && (!filter_ || filter_(pointer, f.key))) {
      addArray(parent, pointer + "/" + f.key, f);
      continue;
    }
    if (f.type == ValueType::ObjectArray || f.type == ValueType::ExternalArray) continue;
    if (filter_ && !filter_(pointer, f.key)) continue;
    const std::string at = pointer + "/" + f.key;
    auto* item = new QTreeWidgetItem(parent);
    item->setText(kName, titleOf(f.key));
    item->setData(0, kPointerRole, QString::fromStdString(at));
    QString tip = QString::fromStdString(f.description);
    QStringList problems;
    for (const auto& issue : issues)
      if (problemAt(issue, at)) problems << QString::fromStdString(issue.message);
    if (f.type == ValueType::Object) {
      QFont bold = item->font(kName);
      bold.setBold(true);
      item->setFont(kName, bold);
      item->setFirstColumnSpanned(true);
      item->setToolTip(kName, tip);
      item->setFlags(Qt::ItemIsEnabled);
      if (f.object) addObject(item, at, *f.object);
      continue;
    }
    tip += "\n" + tr("Expected: ") + QString::fromStdString(schema::describeType(f));
    if (!f.default_value.is_null()) tip += "\n" + tr("Default: ") + valueText(f.default_value);
    if (!problems.isEmpty()) tip += "\n\n" + tr("Problem: ") + problems.join("\n");
    const nlohmann::json v = document_->value(at);
    QString shown = valueText(v.is_null() ? f.default_value : v);
    if (v.is_null() && f.default_value.is_null() && hint_) shown = hint_(at);
    item->setText(kValue, shown);
    item->setText(kUnit, QString::fromStdString(f.unit));
    if (v.is_null()) {
      QFont italic = item->font(kValue);
      italic.setItalic(true);
      item->setFont(kValue, italic);
      item->setForeground(kValue, QColor(120, 120, 120));
    }
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
    for (int c = 0; c < 3; ++c) {
      item->setToolTip(c, tip);
      if (!problems.isEmpty()) item->setBackground(c, QColor(255, 205, 205));
    }
    if (f.type == ValueType::Enum || f.type == ValueType::Boolean) {
      item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
      auto* combo = new QComboBox(this);
      QStringList choices;
      if (f.type == ValueType::Boolean)
        choices << "true"
                << "false";
      for (const auto& c : f.choices) choices << QString::fromStdString(c);
      combo->addItems(choices);
      combo->setCurrentText(item->text(kValue));
      combo->setToolTip(tip);
      connect(combo, &QComboBox::currentTextChanged, this, [this, at](const QString& text) { commit(at, text); });
      setItemWidget(item, kValue, combo);
    }
    if (f.namesFile()) {
      setItemWidget(item, kUnit,
                    makeBrowseButton(
                        this, f, base_folder_, [item] { return item->text(kValue); },
                        [this, at](const QString& text) { commit(at, text); }));
    }
  }
}

void TrackPropertyPanel::addArray(QTreeWidgetItem* parent, const std::string& pointer, const schema::Field& f) {
  const nlohmann::json array = document_->value(pointer);
  const int count = array.is_array() ? static_cast<int>(array.size()) : 0;
  auto* group = new QTreeWidgetItem(parent);
  group->setText(kName, tr("%1 (%2)").arg(titleOf(f.key)).arg(count));
  group->setData(0, kPointerRole, QString::fromStdString(pointer));
  QFont bold = group->font(kName);
  bold.setBold(true);
  group->setFont(kName, bold);
  group->setFirstColumnSpanned(true);
  group->setToolTip(kName, QString::fromStdString(f.description));
  group->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  group->setData(0, kArrayRole, 1);
  for (const auto& issue : issues_())
    if (issue.location == pointer) group->setBackground(kName, QColor(255, 205, 205));
  if (count > collapse_above_) collapsed_.push_back(group);
  for (int i = 0; i < count; ++i) {
    const std::string at = pointer + "/" + std::to_string(i);
    auto* element = new QTreeWidgetItem(group);
    QString label = tr("%1 %2").arg(QString::fromStdString(f.object->name)).arg(i + 1);
    if (array[i].is_object() && array[i].contains("name") && array[i]["name"].is_string())
      label += ": " + QString::fromStdString(array[i]["name"].get<std::string>());
    element->setText(kName, label);
    element->setData(0, kPointerRole, QString::fromStdString(at));
    element->setFirstColumnSpanned(true);
    element->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    element->setData(0, kArrayRole, 2);
    for (const auto& issue : issues_())
      if (issue.location == at) element->setBackground(kName, QColor(255, 205, 205));
    addObject(element, at, *f.object);
  }
}

void TrackPropertyPanel::setShowObjectArrays(bool on, int collapse_above) {
  show_arrays_ = on;
  collapse_above_ = collapse_above;
  setContextMenuPolicy(on ? Qt::CustomContextMenu : Qt::DefaultContextMenu);
  disconnect(this, &QWidget::customContextMenuRequested, this, nullptr);
  if (on) connect(this, &QWidget::customContextMenuRequested, this, &TrackPropertyPanel::showContextMenu);
}

void TrackPropertyPanel::showContextMenu(const QPoint& at) {
  QTreeWidgetItem* item = itemAt(at);
  if (!item) return;
  const int kind = item->data(0, kArrayRole).toInt();
  if (kind == 0) return;
  const std::string pointer = item->data(0, kPointerRole).toString().toStdString();
  QMenu menu(this);
  if (kind == 1) {
    menu.addAction(tr("Append a copy of the last element"), this, [this, pointer] { duplicateArrayElement(pointer); });
  } else {
    menu.addAction(tr("Duplicate"), this, [this, pointer] { duplicateArrayElement(pointer); });
    menu.addAction(tr("Remove"), this, [this, pointer] { removeArrayElement(pointer); });
  }
  menu.exec(viewport()->mapToGlobal(at));
}

bool TrackPropertyPanel::duplicateArrayElement(const std::string& pointer) {
  nlohmann::json direct = document_->value(pointer);
  auto [array_pointer, index] = direct.is_array() ? std::pair{pointer, -1} : splitIndex(pointer);
  nlohmann::json array = document_->value(array_pointer);
  if (!array.is_array()) return false;
  if (index < 0) index = static_cast<int>(array.size()) - 1;
  const nlohmann::json copy =
      index >= 0 && index < static_cast<int>(array.size()) ? array[index] : nlohmann::json::object();
  array.insert(array.begin() + (index + 1), copy);
  document_->edit(array_pointer, array, tr("%1: add element").arg(describe_(array_pointer)));
  return true;
}

bool TrackPropertyPanel::removeArrayElement(const std::string& element_pointer) {
  const auto [array_pointer, index] = splitIndex(element_pointer);
  nlohmann::json array = document_->value(array_pointer);
  if (!array.is_array() || index < 0 || index >= static_cast<int>(array.size())) return false;
  array.erase(array.begin() + index);
  document_->edit(array_pointer, array, tr("%1: remove element %2").arg(describe_(array_pointer)).arg(index + 1));
  return true;
}

QTreeWidgetItem* TrackPropertyPanel::itemOf(const std::string& pointer) const {
  const QString p = QString::fromStdString(pointer);
  for (QTreeWidgetItemIterator it(const_cast<TrackPropertyPanel*>(this)); *it; ++it)
    if ((*it)->data(0, kPointerRole).toString() == p) return *it;
  return nullptr;
}

void TrackPropertyPanel::onItemChanged(QTreeWidgetItem* item, int column) {
  if (updating_ || column != kValue) return;
  commit(item->data(0, kPointerRole).toString().toStdString(), item->text(kValue));
}

void TrackPropertyPanel::commit(const std::string& pointer, const QString& raw) {
  // Find the field of this pointer in the schema, below the panel's object.
  if (pointer.rfind(pointer_ + "/", 0) != 0) return;
  const schema::ObjectSpec* spec = &spec_;
  const schema::Field* field = nullptr;
  for (const QString& key : QString::fromStdString(pointer.substr(pointer_.size())).split('/', Qt::SkipEmptyParts)) {
    bool is_index = false;
    key.toInt(&is_index);
    if (is_index && field && field->type == ValueType::ObjectArray) continue;  // element of an object array
    if (!spec) return;
    field = spec->find(key.toStdString());
    if (!field) return;
    spec = field->object.get();
  }
  if (!field) return;
  const schema::Field& f = *field;
  const QString text = raw.trimmed();
  nlohmann::json v;
  const bool ok = parseFieldText(f, text, v);
  const QString name = describe_(pointer);
  if (!ok) {
    emit statusMessage(tr("%1: \"%2\" is not %3").arg(name, text, QString::fromStdString(schema::describeType(f))));
    refresh();
    return;
  }
  document_->edit(pointer, v, tr("%1 = %2").arg(name, text.isEmpty() ? tr("default") : text));
}

void TrackPropertyPanel::emitHelp(QTreeWidgetItem* item) {
  if (!item) return;
  const std::string pointer = item->data(0, kPointerRole).toString().toStdString();
  QString html = "<b>" + item->text(kName).toHtmlEscaped() + "</b>";
  if (!item->text(kUnit).isEmpty()) html += " [" + item->text(kUnit).toHtmlEscaped() + "]";
  html += "<br>" + item->toolTip(kName).toHtmlEscaped().replace("\n", "<br>");
  html += "<br><span style='color:#666'>" + QString::fromStdString(pointer).toHtmlEscaped() + "</span>";
  emit fieldHelp(html);
}

}  // namespace railflex::widgets
