#pragma once
// The route elements of the track being edited, one row each: type, length, radius, direction, cant,
// gauge widening, gradient and the s where the element starts. Cells that do not apply to the element
// type are greyed out; cells with a validation problem are red with the message as tooltip. Every edit,
// insertion, deletion and move is one undoable command on the TrackDocument.
#include <string>

#include <QTableWidget>

#include <nlohmann/json.hpp>

namespace railflex::widgets {

class TrackDocument;

class TrackRouteTable : public QTableWidget {
  Q_OBJECT
 public:
  enum Column { kType = 0, kLength, kRadius, kDirection, kCant, kWidening, kGradient, kStart, kColumns };

  explicit TrackRouteTable(TrackDocument* document, QWidget* parent = nullptr);

  // Reloads the rows from the document.
  void refresh();

  // Row operations (undoable). `type` is "straight", "transition" or "curve".
  void appendElement(const std::string& type);
  void insertElement(int row, const std::string& type);
  void removeElement(int row);
  void moveElement(int row, int delta);
  // Commits the text of a cell as a user would type it (also used by the tests).
  void commitCell(int row, int column, const QString& text);

  static nlohmann::json newElement(const std::string& type);
  static const char* columnKey(int column);

 signals:
  void statusMessage(const QString& text);
  void elementSelected(int row);  // -1: none

 private:
  void onItemChanged(QTableWidgetItem* item);
  void setElements(const nlohmann::json& elements, const QString& label, int select_row);

  TrackDocument* document_;
  bool updating_ = false;
  int pending_row_ = -1;
};

}  // namespace railflex::widgets
