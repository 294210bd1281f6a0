#pragma once
// File fields in the property panels: a "..." button next to a field that names a file opens a file
// dialog in the folder the document's relative paths resolve against, and the chosen file is written
// back relative to that folder (absolute when it lies elsewhere), as the scenario files keep them.
#include <filesystem>
#include <functional>

#include <QString>

class QToolButton;
class QWidget;

namespace railflex::schema {
struct Field;
}  // namespace railflex::schema

namespace railflex::widgets {

// Shows the dialog; returns the chosen absolute file or "" when cancelled. Replaceable for tests.
using FileChooser = std::function<QString(QWidget* parent, const schema::Field& field, const QString& start_folder)>;
void setFileChooser(FileChooser chooser);  // an empty chooser restores the Qt file dialog

// A path as Qt text.
QString toQString(const std::filesystem::path& p);

// `file` relative to `folder` when it lies inside it, else absolute; with '/' separators.
QString pathRelativeTo(const std::filesystem::path& file, const std::filesystem::path& folder);

// The button for field `f` whose current value is `current` (may be relative to `folder()`); a choice
// calls `commit` with the text to store.
QToolButton* makeBrowseButton(QWidget* parent, const schema::Field& f, std::function<std::filesystem::path()> folder,
                              std::function<QString()> current, std::function<void(const QString&)> commit);

}  // namespace railflex::widgets
