#include "ui/widgets/scenario_tree.h"

#include <QHeaderView>
#include <QStyle>

#include "core/base/schema.h"
#include "core/model/scenario_schema.h"
#include "ui/widgets/object_specs.h"
#include "ui/widgets/property_editor.h"
#include "ui/widgets/scenario_document.h"

namespace railflex::widgets {

namespace {

constexpr int kPointerRole = Qt::UserRole + 1;
constexpr int kArrayRole = Qt::UserRole + 2;  // for array elements: the pointer of their array

std::string pointerOf(const QTreeWidgetItem* item) {
  return item->data(0, kPointerRole).toString().toStdString();
}

bool contains(const std::string& object_pointer, const std::string& pointer) {
  return object_pointer.empty() || pointer == object_pointer || pointer.rfind(object_pointer + "/", 0) == 0;
}

void addChildren(QTreeWidgetItem* parent, const schema::ObjectSpec& spec, const std::string& pointer,
                 const nlohmann::json& document) {
  for (const auto& f : spec.fields) {
    const std::string child = pointer + "/" + f.key;
    if (f.type == schema::ValueType::Object) {
      auto* item = new QTreeWidgetItem(parent, {fieldTitle(f.key)});
      item->setData(0, kPointerRole, QString::fromStdString(child));
      item->setToolTip(0, QString::fromStdString(f.description));
      addChildren(item, *f.object, child, document);
    } else if (f.type == schema::ValueType::ObjectArray || f.type == schema::ValueType::ExternalArray) {
      const nlohmann::json::json_pointer p(child);
      if (!document.contains(p) || !document.at(p).is_array()) continue;
      const auto& array = document.at(p);
      for (size_t i = 0; i < array.size(); ++i) {
        const schema::ObjectSpec* element_spec =
            f.type == schema::ValueType::ObjectArray ? f.object.get() : externalElementSpec(child, array[i]);
        const std::string element = child + "/" + std::to_string(i);
        const QString kind = QString::fromStdString(element_spec        ? element_spec->name
                                                    : f.choices.empty() ? std::string("item")
                                                                        : f.choices.front());
        QString title = kind + " " + QString::number(i + 1);
        if (array[i].is_object() && array[i].contains("name") && array[i]["name"].is_string())
          title = QString::fromStdString(array[i]["name"].get<std::string>());
        auto* item = new QTreeWidgetItem(parent, {title});
        item->setData(0, kPointerRole, QString::fromStdString(element));
        item->setData(0, kArrayRole, QString::fromStdString(child));
        item->setToolTip(0, element_spec ? QString::fromStdString(element_spec->description) : kind);
        if (element_spec) addChildren(item, *element_spec, element, document);
      }
    }
  }
}

}  // namespace

ScenarioTree::ScenarioTree(ScenarioDocument* document, QWidget* parent) : QTreeWidget(parent), document_(document) {
  setHeaderLabel(tr("Scenario"));
  setUniformRowHeights(true);
  connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* current, QTreeWidgetItem*) {
    if (current) emit objectSelected(QString::fromStdString(pointerOf(current)));
  });
}

void ScenarioTree::rebuild() {
  const std::string selected = selectedPointer();
  const auto issues = document_->issues();
  blockSignals(true);
  clear();
  const nlohmann::json& doc = document_->json();
  QString name = doc.contains("name") && doc["name"].is_string()
                     ? QString::fromStdString(doc["name"].get<std::string>())
                     : QString();
  auto* root = new QTreeWidgetItem(this, {name.isEmpty() ? tr("Scenario") : name});
  root->setData(0, kPointerRole, QString());
  addChildren(root, model::scenarioSchema(), "", doc);
  expandAll();

  // Mark the objects that hold a problem.
  const QIcon warning = style()->standardIcon(QStyle::SP_MessageBoxWarning);
  std::vector<QTreeWidgetItem*> stack{root};
  while (!stack.empty()) {
    QTreeWidgetItem* item = stack.back();
    stack.pop_back();
    const std::string p = pointerOf(item);
    int count = 0;
    for (const auto& issue : issues) count += contains(p, issue.location) ? 1 : 0;
    if (count) {
      item->setIcon(0, warning);
      item->setForeground(0, QColor(170, 20, 20));
    }
    for (int i = 0; i < item->childCount(); ++i) stack.push_back(item->child(i));
  }
  blockSignals(false);
  selectPointer(selected);
}

std::string ScenarioTree::selectedPointer() const {
  const auto* item = currentItem();
  return item ? pointerOf(item) : std::string();
}

void ScenarioTree::selectPointer(const std::string& pointer) {
  QTreeWidgetItem* best = topLevelItemCount() ? topLevelItem(0) : nullptr;
  size_t best_length = 0;
  for (QTreeWidgetItemIterator it(this); *it; ++it) {
    const std::string p = pointerOf(*it);
    if (contains(p, pointer) && p.size() >= best_length) {
      best = *it;
      best_length = p.size();
    }
  }
  if (best && best != currentItem())
    setCurrentItem(best);
  else if (best)
    emit objectSelected(QString::fromStdString(pointerOf(best)));
}

}  // namespace railflex::widgets
