#include "ui/widgets/about_text.h"

#include <QList>
#include <QObject>
#include <QtGlobal>

#include <vtkVersion.h>

#include "core/base/third_party.h"
#include "core/base/version.h"

namespace railflex::widgets {

QString aboutText() {
  struct Row {
    QString name, version, licence;
  };
  QList<Row> rows = {{"Qt", qVersion(), "LGPL-3.0-only"},
                     {"VTK", vtkVersion::GetVTKVersion(), "BSD-3-Clause"},
                     {"Open Asset Import Library (assimp)", "", "BSD-3-Clause"}};
  for (const auto& l : coreLibraries())
    rows.append({QString::fromStdString(l.name), QString::fromStdString(l.version), QString::fromStdString(l.licence)});
  QString table = "<table cellspacing='0' cellpadding='2'>";
  for (const auto& r : rows)
    table += QString("<tr><td>%1</td><td>%2</td><td>%3</td></tr>")
                 .arg(r.name.toHtmlEscaped(), r.version.toHtmlEscaped(), r.licence.toHtmlEscaped());
  table += "</table>";
  return QObject::tr(
             "<b>RailFlex</b> %1<br>Railway vehicles with elastic wheelsets on elastic track.<br><br>"
             "Built with:<br>%2")
      .arg(QString::fromUtf8(kVersion), table);
}

}  // namespace railflex::widgets
