#include "ui/widgets/property_editor.h"

#include <QComboBox>
#include <QHeaderView>
#include <QRegularExpression>
#include <QToolButton>

#include "core/base/schema.h"
#include "core/model/scenario_schema.h"
#include "ui/widgets/object_specs.h"
#include "ui/widgets/path_field.h"
#include "ui/widgets/scenario_document.h"

namespace railflex::widgets {

using schema::ValueType;

namespace {

enum Column { kName = 0, kValue = 1, kUnit = 2 };

bool isProblemAt(const Issue& issue, const std::string& field_pointer) {
  return issue.location == field_pointer || issue.location.rfind(field_pointer + "/", 0) == 0;
}

}  // namespace

QString fieldTitle(const std::string& key) {
  QString t = QString::fromStdString(key).replace('_', ' ');
  if (t.size() > 1 || (t.size() == 1 && t[0].isLower())) t[0] = t[0].toUpper();
  return t;
}

QString valueText(const nlohmann::json& v) {
  if (v.is_null()) return {};
  if (v.is_string()) return QString::fromStdString(v.get<std::string>());
  if (v.is_number_float()) return QString::number(v.get<double>(), 'g', 10);
  if (v.is_array()) {
    QStringList parts;
    for (const auto& e : v) parts << valueText(e);
    return parts.join(", ");
  }
  return QString::fromStdString(v.dump());
}

bool parseFieldText(const schema::Field& f, const QString& text, nlohmann::json& value) {
  if (text.isEmpty()) {
    value = nullptr;
    return true;
  }
  bool ok = true;
  switch (f.type) {
    case ValueType::Number:
      value = text.toDouble(&ok);
      return ok;
    case ValueType::Integer:
      value = text.toLongLong(&ok);
      return ok;
    case ValueType::Boolean:
      value = text == "true";
      return text == "true" || text == "false";
    case ValueType::Vector: {
      nlohmann::json array = nlohmann::json::array();
      for (const QString& part : text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts)) {
        bool part_ok = false;
        array.push_back(part.toDouble(&part_ok));
        ok = ok && part_ok;
      }
      value = array;
      return ok && !array.empty();
    }
    default:
      value = text.toStdString();
      return true;
  }
}

PropertyEditor::PropertyEditor(ScenarioDocument* document, QWidget* parent)
    : QTableWidget(0, 3, parent), document_(document) {
  setHorizontalHeaderLabels({tr("Property"), tr("Value"), tr("Unit")});
  horizontalHeader()->setSectionResizeMode(kName, QHeaderView::ResizeToContents);
  horizontalHeader()->setSectionResizeMode(kValue, QHeaderView::Stretch);
  horizontalHeader()->setSectionResizeMode(kUnit, QHeaderView::ResizeToContents);
  verticalHeader()->hide();
  setAlternatingRowColors(true);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                  QAbstractItemView::AnyKeyPressed | QAbstractItemView::SelectedClicked);
  connect(this, &QTableWidget::itemChanged, this, &PropertyEditor::onItemChanged);
  connect(this, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) { emitHelp(row); });
}

void PropertyEditor::emitHelp(int row) {
  if (row < 0 || row >= static_cast<int>(fields_.size())) {
    emit fieldHelp(spec_ ? "<b>" + QString::fromStdString(spec_->name).toHtmlEscaped() + "</b><br>" +
                               QString::fromStdString(spec_->description).toHtmlEscaped()
                         : QString());
    return;
  }
  const schema::Field& f = *fields_[static_cast<size_t>(row)];
  const std::string field_pointer = pointer_ + "/" + f.key;
  QString html = "<b>" + fieldTitle(f.key).toHtmlEscaped() + "</b>" +
                 (f.unit.empty() ? QString() : " [" + QString::fromStdString(f.unit).toHtmlEscaped() + "]") + "<br>" +
                 QString::fromStdString(f.description).toHtmlEscaped() + "<br><i>" + tr("Expected: ") +
                 QString::fromStdString(schema::describeType(f)).toHtmlEscaped() + "</i>";
  if (!f.default_value.is_null()) html += "<br>" + tr("Default: ") + valueText(f.default_value).toHtmlEscaped();
  html += "<br><span style='color:#666'>" + QString::fromStdString(field_pointer).toHtmlEscaped() + "</span>";
  for (const auto& issue : document_->issues())
    if (isProblemAt(issue, field_pointer))
      html += "<br><span style='color:#b00000'>" + QString::fromStdString(issue.message).toHtmlEscaped() + "</span>";
  emit fieldHelp(html);
}

void PropertyEditor::showObject(const std::string& pointer) {
  pointer_ = pointer;
  spec_ = objectSpecAt(document_->json(), pointer);
  fields_.clear();
  if (spec_) {
    for (const auto& f : spec_->fields) {
      if (f.type == ValueType::Object || f.type == ValueType::ObjectArray || f.type == ValueType::ExternalArray)
        continue;
      if (pointer.empty() && (f.key == "format" || f.key == "version")) continue;
      fields_.push_back(&f);
    }
  }
  refresh();
}

int PropertyEditor::rowOf(const std::string& field_pointer) const {
  for (int row = 0; row < static_cast<int>(fields_.size()); ++row)
    if (isProblemAt(Issue{"", field_pointer, ""}, pointer_ + "/" + fields_[static_cast<size_t>(row)]->key)) return row;
  return -1;
}

void PropertyEditor::refresh() {
  updating_ = true;
  const auto issues = document_->issues();
  clearContents();
  setRowCount(static_cast<int>(fields_.size()));
  for (int row = 0; row < rowCount(); ++row) {
    const schema::Field& f = *fields_[static_cast<size_t>(row)];
    const std::string field_pointer = pointer_ + "/" + f.key;
    const nlohmann::json v = document_->value(field_pointer);

    QString tip = QString::fromStdString(f.description) + "\n" + tr("Expected: ") +
                  QString::fromStdString(schema::describeType(f));
    if (!f.default_value.is_null()) tip += "\n" + tr("Default: ") + valueText(f.default_value);
    if (f.required) tip += "\n" + tr("Required.");
    QStringList problems;
    for (const auto& issue : issues)
      if (isProblemAt(issue, field_pointer)) problems << QString::fromStdString(issue.message);
    if (!problems.isEmpty()) tip += "\n\n" + tr("Problem: ") + problems.join("\n");

    auto* name = new QTableWidgetItem(fieldTitle(f.key));
    name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    auto* value = new QTableWidgetItem(valueText(v.is_null() ? f.default_value : v));
    if (v.is_null()) {
      QFont italic = value->font();
      italic.setItalic(true);
      value->setFont(italic);
      value->setForeground(QColor(120, 120, 120));
    }
    auto* unit = new QTableWidgetItem(QString::fromStdString(f.unit));
    unit->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    for (auto* item : {name, value, unit}) {
      item->setToolTip(tip);
      if (!problems.isEmpty()) item->setBackground(QColor(255, 205, 205));
    }
    setItem(row, kName, name);
    setItem(row, kValue, value);
    setItem(row, kUnit, unit);

    if (f.type == ValueType::Enum || f.type == ValueType::Boolean) {
      auto* combo = new QComboBox(this);
      QStringList choices;
      if (f.type == ValueType::Boolean)
        choices << "true"
                << "false";
      for (const auto& c : f.choices) choices << QString::fromStdString(c);
      combo->addItems(choices);
      combo->setCurrentText(value->text());
      combo->setToolTip(tip);
      connect(combo, &QComboBox::currentTextChanged, this, [this, row](const QString& text) { commit(row, text); });
      setCellWidget(row, kValue, combo);
    }
    if (f.namesFile()) {
      setCellWidget(row, kUnit,
                    makeBrowseButton(
                        this, f, [this] { return document_->file().parent_path(); },
                        [this, row] {
                          auto* shown = item(row, kValue);
                          return shown ? shown->text() : QString();
                        },
                        [this, row](const QString& text) { commit(row, text); }));
    }
  }
  updating_ = false;
  emitHelp(currentRow());
}

bool PropertyEditor::selectField(const std::string& pointer) {
  const int row = rowOf(pointer);
  if (row < 0) return false;
  setCurrentCell(row, kValue);
  scrollToItem(item(row, kValue));
  setFocus();
  return true;
}

void PropertyEditor::onItemChanged(QTableWidgetItem* item) {
  if (updating_ || item->column() != kValue) return;
  commit(item->row(), item->text());
}

void PropertyEditor::commit(int row, const QString& raw) {
  if (updating_ || row < 0 || row >= static_cast<int>(fields_.size())) return;
  const schema::Field& f = *fields_[static_cast<size_t>(row)];
  const std::string field_pointer = pointer_ + "/" + f.key;
  const QString text = raw.trimmed();
  nlohmann::json v;
  const bool ok = parseFieldText(f, text, v);
  if (!ok) {
    emit statusMessage(
        tr("%1: \"%2\" is not %3").arg(fieldTitle(f.key), text, QString::fromStdString(schema::describeType(f))));
    refresh();  // back to the document's value
    return;
  }
  document_->edit(field_pointer, v, tr("Set %1 = %2").arg(fieldTitle(f.key), text));
}

}  // namespace railflex::widgets
