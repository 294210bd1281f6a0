#include "ui/widgets/track_route_table.h"

#include <cmath>

#include <QComboBox>
#include <QHeaderView>

#include "ui/widgets/track_document.h"

namespace railflex::widgets {

namespace {

bool appliesTo(int column, const std::string& type) {
  switch (column) {
    case TrackRouteTable::kRadius:
    case TrackRouteTable::kDirection:
    case TrackRouteTable::kCant:
    case TrackRouteTable::kWidening:
      return type == "curve";
    default:
      return true;
  }
}

QString number(const nlohmann::json& v) {
  return v.is_number() ? QString::number(v.get<double>(), 'g', 10) : QString();
}

bool problemAt(const Issue& issue, const std::string& pointer) {
  return issue.location == pointer || issue.location.rfind(pointer + "/", 0) == 0;
}

}  // namespace

const char* TrackRouteTable::columnKey(int column) {
  static const char* keys[kColumns] = {"type", "length",         "radius",   "direction",
                                       "cant", "gauge_widening", "gradient", ""};
  return column >= 0 && column < kColumns ? keys[column] : "";
}

nlohmann::json TrackRouteTable::newElement(const std::string& type) {
  if (type == "curve") return {{"type", "curve"}, {"length", 100.0}, {"radius", 500.0}, {"direction", "left"}};
  if (type == "transition") return {{"type", "transition"}, {"length", 50.0}};
  return {{"type", "straight"}, {"length", 100.0}};
}

TrackRouteTable::TrackRouteTable(TrackDocument* document, QWidget* parent)
    : QTableWidget(0, kColumns, parent), document_(document) {
  setHorizontalHeaderLabels({tr("Type"), tr("Length\n[m]"), tr("Radius\n[m]"), tr("Direction"), tr("Cant\n[m]"),
                             tr("Widening\n[m]"), tr("Gradient\n[-]"), tr("Start s\n[m]")});
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  horizontalHeader()->setSectionResizeMode(kType, QHeaderView::ResizeToContents);
  horizontalHeader()->setSectionResizeMode(kDirection, QHeaderView::ResizeToContents);
  horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
  verticalHeader()->setDefaultSectionSize(26);
  setAlternatingRowColors(true);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                  QAbstractItemView::AnyKeyPressed | QAbstractItemView::SelectedClicked);
  const QString tips[kColumns] = {
      tr("Kind of element: straight, transition (clothoid ramping curvature, cant and widening) or curve"),
      tr("Length along the centre line [m], > 0"),
      tr("Radius of a curve [m], > 0"),
      tr("Direction the curve turns, seen in the direction of travel"),
      tr("Superelevation of the outer rail on a curve [m], 0 .. 0.3"),
      tr("Gauge widening on a curve [m], 0 .. 0.05"),
      tr("Vertical gradient dz/ds of the element [-], -0.2 .. 0.2"),
      tr("Distance along the route where the element starts [m] (computed)")};
  for (int c = 0; c < kColumns; ++c) horizontalHeaderItem(c)->setToolTip(tips[c]);
  connect(this, &QTableWidget::itemChanged, this, &TrackRouteTable::onItemChanged);
  connect(this, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) { emit elementSelected(row); });
}

void TrackRouteTable::refresh() {
  updating_ = true;
  const nlohmann::json elements = document_->elements();
  const auto& issues = document_->issues();
  const int current = currentRow();
  clearContents();
  setRowCount(static_cast<int>(elements.size()));
  double s = 0;
  const QColor grey(150, 150, 150), problem(255, 205, 205);
  for (int row = 0; row < rowCount(); ++row) {
    const nlohmann::json& e = elements[static_cast<size_t>(row)];
    const std::string type = e.value("type", std::string());
    const std::string at = "/route/elements/" + std::to_string(row);
    for (int c = 0; c < kColumns; ++c) {
      auto* item = new QTableWidgetItem();
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      const std::string key = columnKey(c);
      const nlohmann::json v = key.empty() ? nlohmann::json() : e.value(key, nlohmann::json());
      if (c == kStart) {
        item->setText(std::isfinite(s) ? QString::number(s, 'f', 2) : QString::fromUtf8("\u2013"));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        item->setForeground(QColor(90, 90, 90));
      } else if (!appliesTo(c, type) && v.is_null()) {
        const bool ramp = type == "transition" && (c == kCant || c == kWidening);
        item->setText(ramp ? tr("ramp") : QString::fromUtf8("\u2013"));
        item->setTextAlignment(Qt::AlignCenter);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        item->setForeground(grey);
        item->setToolTip(ramp ? tr("A transition ramps linearly between its neighbours' values")
                              : tr("Only curves take this value"));
      } else if (v.is_string()) {
        item->setText(QString::fromStdString(v.get<std::string>()));
      } else if (v.is_null()) {
        // Absent: the default applies (grey italics), or a required value is missing.
        static const nlohmann::json defaults = {
            {"direction", "left"}, {"cant", 0.0}, {"gauge_widening", 0.0}, {"gradient", 0.0}};
        if (defaults.contains(key)) {
          const auto& d = defaults[key];
          item->setText(d.is_string() ? QString::fromStdString(d.get<std::string>()) : number(d));
          QFont italic = item->font();
          italic.setItalic(true);
          item->setFont(italic);
          item->setForeground(grey);
        }
      } else {
        item->setText(v.is_number() ? number(v) : QString::fromStdString(v.dump()));
      }
      // Problems of this cell (or of the whole element, shown on its type cell).
      QStringList messages;
      for (const auto& issue : issues)
        if ((!key.empty() && problemAt(issue, at + "/" + key)) || (c == kType && issue.location == at))
          messages << QString::fromStdString(issue.message);
      if (!messages.isEmpty()) {
        item->setBackground(problem);
        item->setToolTip(describeTrackPointer(document_->json(), at + "/" + key) + ": " + messages.join("\n"));
      }
      setItem(row, c, item);
    }
    // Choices as combo boxes.
    for (const int c : {static_cast<int>(kType), static_cast<int>(kDirection)}) {
      if (c == kDirection && type != "curve") continue;
      auto* combo = new QComboBox(this);
      combo->setFrame(false);
      if (c == kType)
        combo->addItems({"straight", "transition", "curve"});
      else
        combo->addItems({"left", "right"});
      combo->setCurrentText(item(row, c)->text());
      combo->setToolTip(item(row, c)->toolTip());
      if (item(row, c)->background().color() == problem) combo->setStyleSheet("background: #ffcdcd");
      connect(combo, &QComboBox::currentTextChanged, this,
              [this, row, c](const QString& text) { commitCell(row, c, text); });
      setCellWidget(row, c, combo);
    }
    // After an invalid length the start of the following elements is unknown.
    const nlohmann::json length = e.value("length", nlohmann::json());
    s = length.is_number() && length.get<double>() > 0 ? s + length.get<double>() : NAN;
  }
  const int select = pending_row_ >= 0 ? pending_row_ : current;
  pending_row_ = -1;
  if (select >= 0 && select < rowCount()) setCurrentCell(select, std::max(int(kLength), currentColumn()));
  updating_ = false;
  emit elementSelected(currentRow());
}

void TrackRouteTable::onItemChanged(QTableWidgetItem* item) {
  if (updating_) return;
  commitCell(item->row(), item->column(), item->text());
}

void TrackRouteTable::commitCell(int row, int column, const QString& raw) {
  if (updating_) return;
  const nlohmann::json elements = document_->elements();
  if (row < 0 || row >= static_cast<int>(elements.size()) || column == kStart) return;
  const std::string key = columnKey(column);
  const std::string pointer = "/route/elements/" + std::to_string(row) + "/" + key;
  const QString text = raw.trimmed();
  const QString field = describeTrackPointer(document_->json(), pointer);
  if (column == kType) {
    // A new type keeps only the fields it takes (a curve keeps its radius if it had one).
    nlohmann::json e = elements[static_cast<size_t>(row)];
    const std::string type = text.toStdString();
    if (type == e.value("type", std::string())) return;
    nlohmann::json changed = {{"type", type}};
    for (const char* k : {"length", "gradient"})
      if (e.contains(k)) changed[k] = e[k];
    if (type == "curve")
      for (const char* k : {"radius", "direction", "cant", "gauge_widening"})
        if (e.contains(k)) changed[k] = e[k];
    document_->edit("/route/elements/" + std::to_string(row), changed, tr("Row %1: type %2").arg(row + 1).arg(text));
    return;
  }
  if (column == kDirection) {
    document_->edit(pointer, text.toStdString(), tr("%1 = %2").arg(field, text));
    return;
  }
  if (text.isEmpty()) {
    document_->edit(pointer, nullptr, tr("%1: default").arg(field));
    return;
  }
  bool ok = false;
  const double v = text.toDouble(&ok);
  if (!ok) {
    emit statusMessage(tr("%1: \"%2\" is not a number").arg(field, text));
    refresh();  // back to the document's value
    return;
  }
  document_->edit(pointer, v, tr("%1 = %2").arg(field, text));
}

void TrackRouteTable::setElements(const nlohmann::json& elements, const QString& label, int select_row) {
  pending_row_ = select_row;  // selected when the rows are reloaded
  document_->edit("/route/elements", elements, label);
}

void TrackRouteTable::appendElement(const std::string& type) {
  insertElement(rowCount(), type);
}

void TrackRouteTable::insertElement(int row, const std::string& type) {
  nlohmann::json e = document_->elements();
  row = std::clamp(row, 0, static_cast<int>(e.size()));
  e.insert(e.begin() + row, newElement(type));
  setElements(e, tr("Insert %1 at row %2").arg(QString::fromStdString(type)).arg(row + 1), row);
}

void TrackRouteTable::removeElement(int row) {
  nlohmann::json e = document_->elements();
  if (row < 0 || row >= static_cast<int>(e.size())) return;
  e.erase(e.begin() + row);
  setElements(e, tr("Delete row %1").arg(row + 1), std::min(row, static_cast<int>(e.size()) - 1));
}

void TrackRouteTable::moveElement(int row, int delta) {
  nlohmann::json e = document_->elements();
  const int to = row + delta;
  if (row < 0 || row >= static_cast<int>(e.size()) || to < 0 || to >= static_cast<int>(e.size())) return;
  std::swap(e[static_cast<size_t>(row)], e[static_cast<size_t>(to)]);
  setElements(e, tr("Move row %1 to %2").arg(row + 1).arg(to + 1), to);
}

}  // namespace railflex::widgets
