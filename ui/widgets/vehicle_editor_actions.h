#pragma once
// The vehicle editor's commands on the scenario tree: add a wheelset, body, joint or force element (of
// any type), duplicate and delete the selected one. Each is one undoable edit of the document; the new
// item is selected so its properties can be filled in at once.
#include <string>

#include <QObject>

class QAction;
class QMenu;
class QWidget;

namespace railflex::widgets {

class ScenarioDocument;
class ScenarioTree;

class VehicleEditorActions : public QObject {
  Q_OBJECT
 public:
  // `dialog_parent` owns the confirmation dialogs.
  VehicleEditorActions(ScenarioDocument* document, ScenarioTree* tree, QWidget* dialog_parent);

  // The "Vehicle" menu: Add submenu, Duplicate, Delete.
  QMenu* menu() const { return menu_; }
  QAction* duplicateAction() const { return duplicate_; }
  QAction* deleteAction() const { return delete_; }
  QAction* addBodyAction() const { return add_body_; }
  // Deleting an item that joints or force elements refer to asks first (tests turn it off).
  void setConfirmDeletes(bool confirm) { confirm_deletes_ = confirm; }

  // Enables Duplicate / Delete when the selection is a vehicle item.
  void updateEnabled();

 private:
  void add(int kind, const QString& force_element_type = {});
  void duplicateSelected();
  void deleteSelected();
  void selectLater(const std::string& pointer);

  ScenarioDocument* document_;
  ScenarioTree* tree_;
  QWidget* dialog_parent_;
  QMenu* menu_;
  QAction* add_body_ = nullptr;
  QAction* duplicate_ = nullptr;
  QAction* delete_ = nullptr;
  bool confirm_deletes_ = true;
};

}  // namespace railflex::widgets
