#pragma once
// A property tree for one object of the track schema (track::trackSchema()): its fields with value and
// SI unit, nested objects as expandable groups, choices as combo boxes, the schema's description and
// expected type as tooltip and in the help signal, problems highlighted in red. Edits go to the
// TrackDocument as undoable commands. (The main window's PropertyEditor is bound to the scenario schema
// and document; this is its counterpart for the track object.)
#include <functional>
#include <string>

#include <QTreeWidget>

namespace railflex::model {
struct Field;
struct ObjectSpec;
}  // namespace railflex::model

namespace railflex::widgets {

class TrackDocument;

class TrackPropertyPanel : public QTreeWidget {
  Q_OBJECT
 public:
  // Shows the object at `pointer` ("/irregularities") described by `spec`. `show` decides which fields of
  // an object (given its pointer and the key) appear; by default all but arrays of objects.
  using FieldFilter = std::function<bool(const std::string& object_pointer, const std::string& key)>;
  TrackPropertyPanel(TrackDocument* document, std::string pointer, const model::ObjectSpec& spec,
                     QWidget* parent = nullptr);
  void setFieldFilter(FieldFilter filter) { filter_ = std::move(filter); }
  // Text shown (grey) for an absent field without a schema default, e.g. the value a named rail section
  // supplies; empty for none.
  using DefaultHint = std::function<QString(const std::string& field_pointer)>;
  void setDefaultHint(DefaultHint hint) { hint_ = std::move(hint); }

  void refresh();
  // The row of a field, by its JSON pointer ("/irregularities/seed"); nullptr if not shown.
  QTreeWidgetItem* itemOf(const std::string& pointer) const;
  // Commits a value as a user would type it (also used by the tests).
  void commit(const std::string& pointer, const QString& text);

 signals:
  void statusMessage(const QString& text);
  void fieldHelp(const QString& html);

 private:
  void addObject(QTreeWidgetItem* parent, const std::string& pointer, const model::ObjectSpec& spec);
  void onItemChanged(QTreeWidgetItem* item, int column);
  void emitHelp(QTreeWidgetItem* item);

  TrackDocument* document_;
  std::string pointer_;
  const model::ObjectSpec& spec_;
  FieldFilter filter_;
  DefaultHint hint_;
  bool updating_ = false;
};

}  // namespace railflex::widgets
