#pragma once
// The bundled examples the welcome page offers (docs/gui.md "Welcome page"): the scenario files of the
// examples folder with their name, description and picture.
#include <vector>

#include <QPixmap>
#include <QString>

namespace railflex::widgets {

struct ExampleInfo {
  QString file;         // absolute path of the scenario
  QString name;         // the scenario's "name" (the file's stem when it has none)
  QString description;  // the scenario's "description"; or why the file cannot be read
};

// The examples folder of an installation or a build, looked for from the program's folder `binary_dir`:
// the source tree's examples/ beside the build tree (build/bin -> ../../examples), ../examples, and the
// installed share/railflex/examples. Empty when none exists.
QString findExamplesFolder(const QString& binary_dir);
// Every scenario file (`"format": "railflex-scenario"`) of `folder`, sorted by file name. Other JSON files
// (wheelset geometries) are left out; a file that cannot be parsed is listed with the reason as its
// description, so a broken example is seen rather than missing.
std::vector<ExampleInfo> listExamples(const QString& folder);
// The example's picture compiled into the program (:/examples/<stem>.png, scripts/render-example-pictures.sh);
// null when there is none.
QPixmap examplePicture(const QString& scenario_file);

}  // namespace railflex::widgets
