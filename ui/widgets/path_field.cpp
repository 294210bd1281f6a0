#include "ui/widgets/path_field.h"

#include <QFileDialog>
#include <QToolButton>

#include "core/base/schema.h"

namespace railflex::widgets {

namespace {

QString dialogChoice(QWidget* parent, const schema::Field& f, const QString& start) {
  const QString title = QObject::tr("Choose %1").arg(QString::fromStdString(f.key));
  const QString filter = f.file_filter.empty() ? QObject::tr("All files (*)") : QString::fromStdString(f.file_filter);
  return f.written ? QFileDialog::getSaveFileName(parent, title, start, filter)
                   : QFileDialog::getOpenFileName(parent, title, start, filter);
}

FileChooser& chooser() {
  static FileChooser c = dialogChoice;
  return c;
}

}  // namespace

void setFileChooser(FileChooser c) {
  chooser() = c ? std::move(c) : FileChooser(dialogChoice);
}

QString toQString(const std::filesystem::path& p) {
  return QString::fromStdString(p.string());
}

QString pathRelativeTo(const std::filesystem::path& file, const std::filesystem::path& folder) {
  std::error_code ec;
  const auto absolute_file = std::filesystem::weakly_canonical(file, ec);
  const auto absolute_folder = folder.empty() ? folder : std::filesystem::weakly_canonical(folder, ec);
  if (!absolute_folder.empty()) {
    const auto relative = absolute_file.lexically_relative(absolute_folder);
    if (!relative.empty() && *relative.begin() != "..") return QString::fromStdString(relative.generic_string());
  }
  return QString::fromStdString(absolute_file.generic_string());
}

QToolButton* makeBrowseButton(QWidget* parent, const schema::Field& f, std::function<std::filesystem::path()> folder,
                              std::function<QString()> current, std::function<void(const QString&)> commit) {
  auto* button = new QToolButton(parent);
  button->setText("...");
  button->setAutoRaise(true);
  button->setToolTip(QObject::tr("Choose the file"));
  button->setObjectName(QString::fromStdString("browse_" + f.key));
  QObject::connect(button, &QToolButton::clicked, button, [button, field = f, folder, current, commit] {
    const std::filesystem::path base = folder ? folder() : std::filesystem::path();
    // Start where the current file is, else in the document's folder.
    std::filesystem::path start = base;
    const QString now = current ? current() : QString();
    if (!now.isEmpty()) {
      const std::filesystem::path p = now.toStdString();
      start = p.is_absolute() ? p : base / p;
    }
    const QString chosen = chooser()(button->window(), field, QString::fromStdString(start.string()));
    if (!chosen.isEmpty()) commit(pathRelativeTo(chosen.toStdString(), base));
  });
  return button;
}

}  // namespace railflex::widgets
