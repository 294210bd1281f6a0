#pragma once
// A property tree for one object of the track schema (track::trackSchema()): its fields with value and
// SI unit, nested objects as expandable groups, choices as combo boxes, the schema's description and
// expected type as tooltip and in the help signal, problems highlighted in red. Edits go to the
// document as undoable commands. (The main window's PropertyEditor is bound to the scenario schema
// and document; this is its counterpart for the track object, and, through the generic constructor, for
// any JsonDocument with its schema: the wheelset editor uses it for fe::wheelsetGeometrySchema().)
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <QTreeWidget>

#include "core/base/error.h"

namespace railflex::schema {
struct Field;
struct ObjectSpec;
}  // namespace railflex::schema

namespace railflex::widgets {

class JsonDocument;
class TrackDocument;

class TrackPropertyPanel : public QTreeWidget {
  Q_OBJECT
 public:
  // Shows the object at `pointer` ("/irregularities") described by `spec`. `show` decides which fields of
  // an object (given its pointer and the key) appear; by default all but arrays of objects.
  using FieldFilter = std::function<bool(const std::string& object_pointer, const std::string& key)>;
  TrackPropertyPanel(TrackDocument* document, std::string pointer, const schema::ObjectSpec& spec,
                     QWidget* parent = nullptr);
  // Any JSON document: `issues` gives its current problems (JSON pointers), `describe` names a pointer
  // in status messages and undo labels ("Wheel > Hub > Radius").
  using IssueSource = std::function<const std::vector<Issue>&()>;
  using PointerName = std::function<QString(const std::string& pointer)>;
  TrackPropertyPanel(JsonDocument* document, IssueSource issues, PointerName describe, std::string pointer,
                     const schema::ObjectSpec& spec, QWidget* parent = nullptr);
  // Arrays of objects shown as one group per element ("Segments 3"); arrays longer than
  // `collapse_above` elements start collapsed. Off by default (the track editor edits them in tables).
  // Their context menu adds, duplicates and removes elements (undoable edits of the whole array).
  void setShowObjectArrays(bool on, int collapse_above = 8);
  // Array edits as the context menu makes them: a copy of `element_pointer` inserted after it, or the
  // element removed; for an array pointer, a copy of its last element appended. False when not an array.
  bool duplicateArrayElement(const std::string& pointer);
  bool removeArrayElement(const std::string& element_pointer);
  void setFieldFilter(FieldFilter filter) { filter_ = std::move(filter); }
  // Text shown (grey) for an absent field without a schema default, e.g. the value a named rail section
  // supplies; empty for none.
  using DefaultHint = std::function<QString(const std::string& field_pointer)>;
  void setDefaultHint(DefaultHint hint) { hint_ = std::move(hint); }
  // The folder relative file names resolve against (file fields get a "..." button that browses there).
  using BaseFolder = std::function<std::filesystem::path()>;
  void setBaseFolder(BaseFolder folder) { base_folder_ = std::move(folder); }

  void refresh();
  // The row of a field, by its JSON pointer ("/irregularities/seed"); nullptr if not shown.
  QTreeWidgetItem* itemOf(const std::string& pointer) const;
  // Commits a value as a user would type it (also used by the tests).
  void commit(const std::string& pointer, const QString& text);

 signals:
  void statusMessage(const QString& text);
  void fieldHelp(const QString& html);

 private:
  void addObject(QTreeWidgetItem* parent, const std::string& pointer, const schema::ObjectSpec& spec);
  void showContextMenu(const QPoint& at);
  void addArray(QTreeWidgetItem* parent, const std::string& pointer, const schema::Field& field);
  void onItemChanged(QTreeWidgetItem* item, int column);
  void emitHelp(QTreeWidgetItem* item);

  JsonDocument* document_;
  IssueSource issues_;
  PointerName describe_;
  std::string pointer_;
  const schema::ObjectSpec& spec_;
  FieldFilter filter_;
  DefaultHint hint_;
  BaseFolder base_folder_;
  bool updating_ = false;
  std::vector<QTreeWidgetItem*> collapsed_;  // groups to collapse after the next refresh's expandAll
  bool show_arrays_ = false;
  int collapse_above_ = 8;
};

}  // namespace railflex::widgets
