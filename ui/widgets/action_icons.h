#pragma once
// The pictures the GUI compiles in (ui/widgets/CMakeLists.txt): the application icon and the toolbar icons
// drawn for RailFlex (resources/icons/actions/, generated with their SVG sources by scripts/render-icons.sh).
#include <QIcon>
#include <QString>
#include <QStringList>

namespace railflex::widgets {

// The RailFlex icon at every size it is drawn at (16 to 256 px).
QIcon applicationIcon();
// A toolbar icon by name (one of actionIconNames()), at 16, 24, 32 and 48 px; a null icon for another name.
QIcon actionIcon(const QString& name);
// new, open, save, undo, redo, run, pause, stop, reset-view, open-result.
const QStringList& actionIconNames();

}  // namespace railflex::widgets
