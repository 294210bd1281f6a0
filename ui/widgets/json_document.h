#pragma once
// A JSON document under edit with undo and redo. Every edit is one command holding a JSON pointer and the
// value before and after it (null: the field is absent, its default applies), so undo restores exactly
// what was there. The scenario document and the track layout editor's document are both this.
#include <string>

#include <QObject>
#include <QUndoStack>

#include <nlohmann/json.hpp>

namespace railflex::widgets {

class JsonDocument : public QObject {
  Q_OBJECT
 public:
  const nlohmann::json& json() const { return document_; }
  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const { return !undo_.isClean(); }

  // Value at a JSON pointer, or null when absent.
  nlohmann::json value(const std::string& pointer) const;
  // An undoable edit; `new_value` null removes the field. Nothing happens when the value is unchanged.
  void edit(const std::string& pointer, const nlohmann::json& new_value, const QString& label);
  // Applies a value without recording it (used by the undo commands).
  void apply(const std::string& pointer, const nlohmann::json& value);

 protected:
  explicit JsonDocument(QObject* parent = nullptr);
  // Replaces the whole document and clears the undo history.
  void replace(nlohmann::json document);
  // Called after every apply (edit, undo, redo) with the pointer that changed.
  virtual void applied(const std::string& pointer) = 0;

  nlohmann::json document_ = nlohmann::json::object();
  QUndoStack undo_;
};

}  // namespace railflex::widgets
