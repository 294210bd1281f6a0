#include "ui/widgets/action_icons.h"

#include <QFile>

namespace railflex::widgets {

QIcon applicationIcon() {
  QIcon icon;
  for (int size : {16, 32, 48, 64, 128, 256}) icon.addFile(QString(":/icons/railflex-%1.png").arg(size));
  return icon;
}

const QStringList& actionIconNames() {
  static const QStringList names{"new", "open",  "save", "undo",       "redo",
                                 "run", "pause", "stop", "reset-view", "open-result"};
  return names;
}

QIcon actionIcon(const QString& name) {
  QIcon icon;
  if (!actionIconNames().contains(name)) return icon;
  // Each size drawn for itself (scripts/render_action_icons.cpp): sharper than one picture scaled.
  for (int size : {16, 24, 32, 48}) {
    const QString file = QString(":/icons/actions/%1-%2.png").arg(name).arg(size);
    if (QFile::exists(file)) icon.addFile(file, QSize(size, size));
  }
  return icon;
}

}  // namespace railflex::widgets
