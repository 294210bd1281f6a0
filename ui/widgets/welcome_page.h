#pragma once
// The welcome page (docs/gui.md "Welcome page"): what the main window shows when started without a file.
// Buttons for a new scenario, opening a scenario or a result, the recent scenarios (the last one first) and
// a card per bundled example with its picture, name and description. Choosing a file emits fileChosen; the
// main window opens it (after asking about unsaved changes).
#include <vector>

#include <QFrame>
#include <QStringList>
#include <QWidget>

#include "ui/widgets/example_catalog.h"

class QAction;
class QGridLayout;
class QLabel;
class QListWidget;
class QScrollArea;
class QVBoxLayout;

namespace railflex::widgets {

// One example: picture, name, the description's first sentence (all of it in the tooltip). Clicked with the
// mouse, or Enter / Space when it has the focus.
class ExampleCard : public QFrame {
  Q_OBJECT
 public:
  ExampleCard(const ExampleInfo& example, QWidget* parent = nullptr);
  const QString& file() const { return file_; }
  static constexpr int kWidth = 336;

 signals:
  void clicked(const QString& file);

 protected:
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QString file_;
};

class WelcomePage : public QWidget {
  Q_OBJECT
 public:
  explicit WelcomePage(QWidget* parent = nullptr);

  // The buttons at the top trigger these actions (the main window's New, Open..., Open Result...).
  void setActions(QAction* new_scenario, QAction* open_scenario, QAction* open_result);
  void setExamples(const std::vector<ExampleInfo>& examples);
  // Files that no longer exist are left out.
  void setRecentFiles(const QStringList& files);

  std::vector<ExampleCard*> exampleCards() const { return cards_; }
  QListWidget* recentList() const { return recent_; }

 signals:
  void fileChosen(const QString& file);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void layoutCards();  // as many columns as the scroll area's width holds

  QVBoxLayout* buttons_;
  QListWidget* recent_;
  QLabel* no_recent_;
  QScrollArea* scroll_;
  QWidget* grid_host_;
  QGridLayout* grid_;
  QLabel* no_examples_;
  std::vector<ExampleCard*> cards_;
  int columns_ = 0;
};

}  // namespace railflex::widgets
