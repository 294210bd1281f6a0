#include "ui/widgets/vehicle_editor_actions.h"

#include <QAction>
#include <QMenu>
#include <QMessageBox>
#include <QMetaObject>
#include <QStringList>
#include <QWidget>

#include "core/engine/scenario_fields.h"
#include "ui/widgets/property_editor.h"
#include "ui/widgets/scenario_document.h"
#include "ui/widgets/scenario_tree.h"
#include "ui/widgets/vehicle_editing.h"

namespace railflex::widgets {

namespace {

QString itemTitle(VehicleItemKind kind) {
  switch (kind) {
    case VehicleItemKind::Wheelset:
      return QObject::tr("wheelset");
    case VehicleItemKind::Body:
      return QObject::tr("body");
    case VehicleItemKind::Joint:
      return QObject::tr("joint");
    case VehicleItemKind::ForceElement:
      return QObject::tr("force element");
  }
  return {};
}

}  // namespace

VehicleEditorActions::VehicleEditorActions(ScenarioDocument* document, ScenarioTree* tree, QWidget* dialog_parent)
    : QObject(dialog_parent), document_(document), tree_(tree), dialog_parent_(dialog_parent) {
  menu_ = new QMenu(tr("&Vehicle"), dialog_parent);
  auto* add_menu = menu_->addMenu(tr("&Add"));
  add_menu->addAction(tr("&Wheelset"), this, [this] { add(static_cast<int>(VehicleItemKind::Wheelset)); });
  add_body_ = add_menu->addAction(tr("&Body"), this, [this] { add(static_cast<int>(VehicleItemKind::Body)); });
  add_body_->setShortcut(QKeySequence(tr("Ctrl+Shift+B")));
  add_menu->addAction(tr("&Joint"), this, [this] { add(static_cast<int>(VehicleItemKind::Joint)); });
  auto* elements = add_menu->addMenu(tr("&Force element"));
  for (const auto& type : engine::forceElementTypes()) {
    const QString t = QString::fromStdString(type);
    elements->addAction(fieldTitle(type), this, [this, t] { add(static_cast<int>(VehicleItemKind::ForceElement), t); });
  }
  duplicate_ = menu_->addAction(tr("D&uplicate"), this, &VehicleEditorActions::duplicateSelected);
  duplicate_->setShortcut(QKeySequence(tr("Ctrl+D")));
  delete_ = menu_->addAction(tr("&Delete"), this, &VehicleEditorActions::deleteSelected);
  delete_->setShortcut(QKeySequence::Delete);
  // Delete acts on the tree only, so the key keeps its meaning in the property editor.
  delete_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  tree_->addAction(delete_);
  tree_->addActions({add_menu->menuAction(), duplicate_});
  tree_->setContextMenuPolicy(Qt::ActionsContextMenu);
  connect(tree_, &ScenarioTree::objectSelected, this, [this] { updateEnabled(); });
  updateEnabled();
}

void VehicleEditorActions::updateEnabled() {
  VehicleItemKind kind{};
  size_t index = 0;
  const bool on_item = vehicleItemAt(tree_->selectedPointer(), kind, index);
  duplicate_->setEnabled(on_item);
  delete_->setEnabled(on_item);
}

void VehicleEditorActions::selectLater(const std::string& pointer) {
  // The tree is rebuilt from a queued signal of the edit; select once that has run.
  QMetaObject::invokeMethod(
      this, [this, pointer] { tree_->selectPointer(pointer); }, Qt::QueuedConnection);
}

void VehicleEditorActions::add(int kind_value, const QString& force_element_type) {
  const auto kind = static_cast<VehicleItemKind>(kind_value);
  const nlohmann::json& doc = document_->json();
  nlohmann::json item = newVehicleItem(kind, doc, force_element_type.toStdString());
  const QString name = QString::fromStdString(item["name"].get<std::string>());
  const std::string array = arrayPointer(kind);
  const size_t index = document_->value(array).is_array() ? document_->value(array).size() : 0;
  document_->edit(array, withAppended(doc, array, std::move(item)), tr("Add %1 %2").arg(itemTitle(kind), name));
  selectLater(array + "/" + std::to_string(index));
}

void VehicleEditorActions::duplicateSelected() {
  VehicleItemKind kind{};
  size_t index = 0;
  if (!vehicleItemAt(tree_->selectedPointer(), kind, index)) return;
  const std::string array = arrayPointer(kind);
  const nlohmann::json& doc = document_->json();
  const nlohmann::json original = document_->value(array + "/" + std::to_string(index));
  if (original.is_null()) return;
  nlohmann::json copy = duplicatedVehicleItem(kind, original, doc);
  const QString name = QString::fromStdString(copy["name"].get<std::string>());
  const size_t new_index = document_->value(array).size();
  document_->edit(array, withAppended(doc, array, std::move(copy)),
                  tr("Duplicate %1 as %2").arg(itemTitle(kind), name));
  selectLater(array + "/" + std::to_string(new_index));
}

void VehicleEditorActions::deleteSelected() {
  VehicleItemKind kind{};
  size_t index = 0;
  if (!vehicleItemAt(tree_->selectedPointer(), kind, index)) return;
  const std::string array = arrayPointer(kind);
  const nlohmann::json item = document_->value(array + "/" + std::to_string(index));
  const std::string name = item.is_object() ? item.value("name", std::string()) : std::string();
  if (kind == VehicleItemKind::Wheelset && document_->value(array).size() <= 1) {
    QMessageBox::information(dialog_parent_, tr("Delete wheelset"), tr("A vehicle needs at least one wheelset."));
    return;
  }
  const auto refs = referencesTo(document_->json(), name);
  if (confirm_deletes_ && !refs.empty()) {
    QStringList names;
    for (const auto& r : refs) names << QString::fromStdString(r);
    const auto answer = QMessageBox::question(
        dialog_parent_, tr("Delete %1").arg(QString::fromStdString(name)),
        tr("%1 is used by %2. Delete it anyway? They are marked as problems until you change them.")
            .arg(QString::fromStdString(name), names.join(", ")));
    if (answer != QMessageBox::Yes) return;
  }
  document_->edit(array, withRemoved(document_->json(), array, index),
                  tr("Delete %1 %2").arg(itemTitle(kind), QString::fromStdString(name)));
  const size_t remaining = document_->value(array).size();
  selectLater(remaining ? array + "/" + std::to_string(std::min(index, remaining - 1)) : "/vehicle");
}

}  // namespace railflex::widgets
