#include "ui/widgets/welcome_page.h"

#include <algorithm>

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "core/base/version.h"
#include "ui/widgets/action_icons.h"

namespace railflex::widgets {

namespace {

constexpr int kPictureWidth = 320, kPictureHeight = 200;  // scripts/render-example-pictures.sh
constexpr int kDescriptionLines = 4;

// The description's first sentence, at most about 200 characters: the card stays small, the tooltip says all.
QString shortDescription(const QString& text) {
  QString out = text;
  const int sentence = out.indexOf(QLatin1String(". "), 40);
  if (sentence > 0) out = out.left(sentence + 1);
  if (out.size() > 200) out = out.left(out.lastIndexOf(' ', 200)) + QChar(0x2026);
  return out;
}

// The picture of an example that has none compiled in: the application icon on the window colour.
QPixmap placeholderPicture(const QPalette& palette) {
  QPixmap picture(kPictureWidth, kPictureHeight);
  picture.fill(palette.color(QPalette::Window));
  QPainter p(&picture);
  applicationIcon().paint(&p, QRect(kPictureWidth / 2 - 48, kPictureHeight / 2 - 48, 96, 96));
  return picture;
}

QLabel* heading(const QString& text, QWidget* parent) {
  auto* label = new QLabel(text, parent);
  QFont font = label->font();
  font.setBold(true);
  font.setPointSizeF(font.pointSizeF() * 1.15);
  label->setFont(font);
  return label;
}

}  // namespace

ExampleCard::ExampleCard(const ExampleInfo& example, QWidget* parent) : QFrame(parent), file_(example.file) {
  setObjectName("example-card");
  setFocusPolicy(Qt::StrongFocus);
  setCursor(Qt::PointingHandCursor);
  setFixedWidth(kWidth);
  setStyleSheet(
      "QFrame#example-card { border: 1px solid palette(mid); border-radius: 4px; background: palette(base); }"
      "QFrame#example-card:hover { border: 1px solid palette(highlight); }"
      "QFrame#example-card:focus { border: 2px solid palette(highlight); }");
  setToolTip(QString("<p><b>%1</b></p><p>%2</p><p>%3</p>")
                 .arg(example.name.toHtmlEscaped(), example.description.toHtmlEscaped(),
                      QFileInfo(example.file).fileName().toHtmlEscaped()));
  setAccessibleName(example.name);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(7, 7, 7, 7);
  layout->setSpacing(4);
  auto* picture = new QLabel(this);
  const QPixmap pixmap = examplePicture(example.file);
  picture->setPixmap(pixmap.isNull()
                         ? placeholderPicture(palette())
                         : pixmap.scaled(kPictureWidth, kPictureHeight, Qt::KeepAspectRatio, Qt::SmoothTransformation));
  picture->setFixedSize(kPictureWidth, kPictureHeight);
  picture->setAlignment(Qt::AlignCenter);
  layout->addWidget(picture);

  auto* name = new QLabel(this);
  QFont bold = name->font();
  bold.setBold(true);
  name->setFont(bold);
  // One line, so every card has the same height (the tooltip has the whole name).
  name->setText(QFontMetrics(bold).elidedText(example.name, Qt::ElideRight, kPictureWidth));
  layout->addWidget(name);

  auto* description = new QLabel(shortDescription(example.description), this);
  description->setWordWrap(true);
  description->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  description->setFixedHeight(kDescriptionLines * description->fontMetrics().lineSpacing());
  layout->addWidget(description);

  auto* file = new QLabel(QFileInfo(example.file).fileName(), this);
  file->setForegroundRole(QPalette::PlaceholderText);
  layout->addWidget(file);
  for (auto* label : findChildren<QLabel*>()) label->setAttribute(Qt::WA_TransparentForMouseEvents);
}

void ExampleCard::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && rect().contains(event->position().toPoint())) emit clicked(file_);
  QFrame::mouseReleaseEvent(event);
}

void ExampleCard::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter || event->key() == Qt::Key_Space) {
    emit clicked(file_);
    return;
  }
  QFrame::keyPressEvent(event);
}

WelcomePage::WelcomePage(QWidget* parent) : QWidget(parent) {
  setObjectName("welcome-page");
  auto* title_icon = new QLabel(this);
  title_icon->setPixmap(applicationIcon().pixmap(64, 64));
  auto* title = new QLabel(tr("Welcome to RailFlex %1").arg(QString::fromUtf8(kVersion)), this);
  QFont big = title->font();
  big.setPointSizeF(big.pointSizeF() * 1.7);
  big.setBold(true);
  title->setFont(big);
  auto* subtitle = new QLabel(tr("Railway vehicles with elastic wheelsets on elastic track. Start from an example, "
                                 "a recent scenario or a new one."),
                              this);
  subtitle->setWordWrap(true);
  auto* titles = new QVBoxLayout;
  titles->addWidget(title);
  titles->addWidget(subtitle);
  auto* header = new QHBoxLayout;
  header->addWidget(title_icon, 0, Qt::AlignTop);
  header->addSpacing(8);
  header->addLayout(titles, 1);

  // Left: start buttons and the recent scenarios.
  auto* left = new QVBoxLayout;
  left->addWidget(heading(tr("Start"), this));
  buttons_ = new QVBoxLayout;
  buttons_->setSpacing(4);
  left->addLayout(buttons_);
  left->addSpacing(14);
  left->addWidget(heading(tr("Recent scenarios"), this));
  recent_ = new QListWidget(this);
  recent_->setObjectName("welcome-recent");
  recent_->setFrameShape(QFrame::NoFrame);
  recent_->setStyleSheet("QListWidget#welcome-recent { background: transparent; }");  // on the page, not a box
  recent_->setCursor(Qt::PointingHandCursor);
  recent_->setTextElideMode(Qt::ElideMiddle);
  connect(recent_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { emit fileChosen(item->data(Qt::UserRole).toString()); });
  connect(recent_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { emit fileChosen(item->data(Qt::UserRole).toString()); });
  left->addWidget(recent_, 1);
  no_recent_ = new QLabel(tr("None yet: the scenarios you open or save are listed here."), this);
  no_recent_->setWordWrap(true);
  no_recent_->setForegroundRole(QPalette::PlaceholderText);
  left->addWidget(no_recent_);
  left->addStretch(0);
  auto* left_host = new QWidget(this);
  left_host->setLayout(left);
  left_host->setFixedWidth(300);

  // Right: the examples' cards in as many columns as fit.
  auto* right = new QVBoxLayout;
  right->addWidget(heading(tr("Examples"), this));
  grid_host_ = new QWidget(this);
  grid_ = new QGridLayout(grid_host_);
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setSpacing(12);
  grid_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  scroll_ = new QScrollArea(this);
  scroll_->setWidget(grid_host_);
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll_->viewport()->installEventFilter(this);
  right->addWidget(scroll_, 1);
  no_examples_ =
      new QLabel(tr("No examples folder found beside the program (examples/ or share/railflex/examples)."), this);
  no_examples_->setWordWrap(true);
  no_examples_->hide();
  right->addWidget(no_examples_);

  auto* body = new QHBoxLayout;
  body->setSpacing(24);
  body->addWidget(left_host);
  body->addLayout(right, 1);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(24, 18, 12, 12);
  layout->setSpacing(16);
  layout->addLayout(header);
  layout->addLayout(body, 1);
}

void WelcomePage::setActions(QAction* new_scenario, QAction* open_scenario, QAction* open_result) {
  const std::pair<QAction*, QString> entries[] = {
      {new_scenario, tr("New scenario")}, {open_scenario, tr("Open scenario...")}, {open_result, tr("Open result...")}};
  for (const auto& [action, text] : entries) {
    if (!action) continue;
    auto* button = new QPushButton(action->icon(), text, this);
    button->setIconSize(QSize(24, 24));
    button->setStyleSheet("text-align: left; padding: 5px 10px;");
    button->setToolTip(action->toolTip());
    connect(button, &QPushButton::clicked, action, &QAction::trigger);
    buttons_->addWidget(button);
  }
}

void WelcomePage::setExamples(const std::vector<ExampleInfo>& examples) {
  for (auto* card : cards_) delete card;
  cards_.clear();
  for (const auto& example : examples) {
    auto* card = new ExampleCard(example, grid_host_);
    connect(card, &ExampleCard::clicked, this, &WelcomePage::fileChosen);
    cards_.push_back(card);
  }
  no_examples_->setVisible(cards_.empty());
  columns_ = 0;
  layoutCards();
}

void WelcomePage::setRecentFiles(const QStringList& files) {
  recent_->clear();
  for (const QString& f : files) {
    const QFileInfo info(f);
    if (!info.exists()) continue;
    auto* item = new QListWidgetItem(actionIcon("open"), info.fileName() + "\n" + info.absolutePath(), recent_);
    item->setData(Qt::UserRole, info.absoluteFilePath());
    item->setToolTip(info.absoluteFilePath());
    item->setSizeHint(QSize(0, 2 * fontMetrics().lineSpacing() + 8));
  }
  recent_->setVisible(recent_->count() > 0);
  no_recent_->setVisible(recent_->count() == 0);
}

bool WelcomePage::eventFilter(QObject* watched, QEvent* event) {
  if (watched == scroll_->viewport() && event->type() == QEvent::Resize) layoutCards();
  return QWidget::eventFilter(watched, event);
}

void WelcomePage::layoutCards() {
  const int available = scroll_->viewport()->width();
  const int columns = std::max(1, (available + grid_->spacing()) / (ExampleCard::kWidth + grid_->spacing()));
  if (columns == columns_) return;
  columns_ = columns;
  for (auto* card : cards_) grid_->removeWidget(card);
  for (size_t i = 0; i < cards_.size(); ++i)
    grid_->addWidget(cards_[i], static_cast<int>(i) / columns, static_cast<int>(i) % columns);
}

}  // namespace railflex::widgets
