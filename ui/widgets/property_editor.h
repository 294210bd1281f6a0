#pragma once
// The property editor: the fields of one scenario object (the item selected in the tree), taken from
// the scenario schema, with their units; descriptions and expected types as tooltips. Edits go to the
// document as undoable commands; fields with validation problems are highlighted.
#include <string>
#include <vector>

#include <QTableWidget>

#include <nlohmann/json.hpp>

#include "core/base/error.h"

namespace railflex::schema {
struct Field;
struct ObjectSpec;
}  // namespace railflex::schema

namespace railflex::widgets {

class ScenarioDocument;

class PropertyEditor : public QTableWidget {
  Q_OBJECT
 public:
  explicit PropertyEditor(ScenarioDocument* document, QWidget* parent = nullptr);

  // Shows the fields of the object at `pointer` ("" = the scenario itself).
  void showObject(const std::string& pointer);
  const std::string& objectPointer() const { return pointer_; }
  // Refreshes the values and the highlighting of problems.
  void refresh();
  // Selects the row of a field (JSON pointer of the field or of an element of it); false if not shown.
  bool selectField(const std::string& pointer);
  int rowOf(const std::string& field_pointer) const;

 signals:
  void statusMessage(const QString& text);
  // Rich-text help for the current field: description, expected type, default, problems.
  void fieldHelp(const QString& html);

 private:
  void commit(int row, const QString& text);
  void onItemChanged(QTableWidgetItem* item);
  void emitHelp(int row);

  ScenarioDocument* document_;
  std::string pointer_;
  const schema::ObjectSpec* spec_ = nullptr;
  std::vector<const schema::Field*> fields_;
  bool updating_ = false;
};

// A field value as the panels show and parse it: numbers to 10 digits, vectors as "1, 2, 3", null empty.
QString valueText(const nlohmann::json& v);
// Title of a field for display ("contact_distance" -> "Contact distance").
QString fieldTitle(const std::string& key);
// The value a user typed for field `f`: empty text is null (the field becomes absent, its default
// applies); false when the text is not of the field's type (then `value` is unspecified).
bool parseFieldText(const schema::Field& f, const QString& text, nlohmann::json& value);

}  // namespace railflex::widgets
