// railflex-gui [SCENARIO] [RESULT.h5 ...]: the desktop application.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>

#include "core/base/version.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/vtk_opengl_widget.h"

namespace {

// The bundled example, found relative to the binary (build/bin -> source tree).
QString bundledExample() {
  const QDir bin(QCoreApplication::applicationDirPath());
  for (const char* relative : {"../../examples/wheelset-klingel.json", "../examples/wheelset-klingel.json",
                               "../share/railflex/examples/wheelset-klingel.json"}) {
    const QFileInfo f(bin.filePath(relative));
    if (f.exists()) return f.canonicalFilePath();
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  // VTK needs an OpenGL 3.2 core context with depth and stencil: set before QApplication.
  railflex::widgets::VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("railflex-gui");
  QApplication::setOrganizationName("RailFlex");
  QApplication::setApplicationVersion(railflex::kVersion);
  QIcon icon;  // resources/icons, compiled in (app/CMakeLists.txt)
  for (int size : {16, 32, 48, 64, 128, 256}) icon.addFile(QString(":/icons/railflex-%1.png").arg(size));
  QApplication::setWindowIcon(icon);

  QCommandLineParser parser;
  parser.setApplicationDescription("RailFlex: railway vehicles with elastic wheelsets on elastic track.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("files", "Scenario file to open (.json) and result files to plot (.h5)",
                               "[SCENARIO] [RESULT.h5 ...]");
  parser.process(app);

  railflex::widgets::MainWindow window;
  QStringList scenarios, results;
  for (const QString& f : parser.positionalArguments())
    (f.endsWith(".json", Qt::CaseInsensitive) ? scenarios : results).append(f);
  // Result files alone open beside a new scenario (each file's own scenario is shown read-only).
  const QString file = !scenarios.isEmpty() ? scenarios.front() : results.isEmpty() ? bundledExample() : QString();
  if (file.isEmpty() || !window.openFile(file)) window.newScenario();
  window.show();
  for (const QString& r : results) window.openResult(r);
  return QApplication::exec();
}
