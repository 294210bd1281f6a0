// railflex-gui [SCENARIO] [RESULT.h5 ...]: the desktop application.
#include <csignal>

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>

#include "core/base/version.h"
#include "ui/widgets/action_icons.h"
#include "ui/widgets/app_settings.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/vtk_opengl_widget.h"

int main(int argc, char** argv) {
  std::signal(SIGXFSZ, SIG_IGN);  // past the file size limit a run fails with a message (docs/reliability.md)
  // VTK needs an OpenGL 3.2 core context with depth and stencil: set before QApplication.
  railflex::widgets::VtkOpenGLWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("railflex-gui");
  QApplication::setOrganizationName("RailFlex");
  QApplication::setApplicationVersion(railflex::kVersion);
  QApplication::setWindowIcon(railflex::widgets::applicationIcon());  // resources/icons, compiled in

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
  // Result files alone open beside a new scenario (each file's own scenario is shown read-only). Without any
  // file: the welcome page, or the last scenario when the preferences say so (docs/gui.md "Welcome page").
  QString file = !scenarios.isEmpty() ? scenarios.front() : QString();
  const QStringList recent = railflex::widgets::recentFiles();
  const bool nothing_given = scenarios.isEmpty() && results.isEmpty();
  if (nothing_given && window.preferences().reopen_last_scenario && !recent.isEmpty() &&
      QFileInfo::exists(recent.front()))
    file = recent.front();
  const bool opened = !file.isEmpty() && window.openFile(file);
  if (!opened) window.newScenario();
  if (nothing_given && !opened) window.showWelcomePage();
  window.show();
  for (const QString& r : results) window.openResult(r);
  return QApplication::exec();
}
