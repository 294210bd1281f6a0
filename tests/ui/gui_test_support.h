#pragma once
// Shared pieces of the GUI tests: the one QApplication (xcb platform under Xvfb; Qt's offscreen platform
// crashes with QOpenGLWidget in Qt 6.4), window pictures with the GL views painted in, simple image
// measures, and the folder screenshots are saved to. Settings (QSettings) go to a folder of the test
// process's own, removed at its end: a test never reads or changes the settings of the user running it.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <initializer_list>

#include <QApplication>
#include <QColor>
#include <QImage>
#include <QPainter>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QWidget>

#include "ui/widgets/vtk_opengl_widget.h"

namespace railflex::testing {

// The folder this test process keeps its QSettings in (set by guiApplication()).
inline const std::filesystem::path& settingsFolder() {
  // Never destroyed, so the removal at exit still has it.
  static const auto* folder = [] {
    auto* dir = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                          ("railflex-gui-test-settings-" + std::to_string(getpid())));
    std::filesystem::remove_all(*dir);
    std::filesystem::create_directories(*dir);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(settingsFolder(), ec);
    });
    return dir;
  }();
  return *folder;
}

inline QApplication& guiApplication() {
  static int argc = 1;
  static char name[] = "railflex_gui_test";
  static char* argv[] = {name, nullptr};
  // Never destroyed: ~QApplication at exit runs after Qt's own statics are gone.
  static QApplication* app = nullptr;
  if (!app && QApplication::instance()) app = qobject_cast<QApplication*>(QApplication::instance());
  if (!app) {
    qputenv("QT_QPA_PLATFORM", "xcb");
    // Before the first QSettings: every scope and format in the process's own folder.
    QStandardPaths::setTestModeEnabled(true);
    const QString settings = QString::fromStdString(settingsFolder().string());
    for (auto format : {QSettings::NativeFormat, QSettings::IniFormat})
      for (auto scope : {QSettings::UserScope, QSettings::SystemScope}) QSettings::setPath(format, scope, settings);
    widgets::VtkOpenGLWidget::setDefaultSurfaceFormat();
    QApplication::setOrganizationName("RailFlexTest");
    QApplication::setApplicationName("railflex_gui_test");
    app = new QApplication(argc, argv);
  }
  return *app;
}

// Picture of `window` with the GL views painted in from their framebuffers (grab() alone leaves them black).
inline QImage windowPicture(QWidget& window, std::initializer_list<widgets::VtkOpenGLWidget*> views) {
  QImage shot = window.grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&shot);
  for (widgets::VtkOpenGLWidget* view : views) {
    const QPoint at = view->mapTo(&window, QPoint(0, 0));
    painter.drawImage(QRect(at, view->size()), view->grabFramebuffer());
  }
  return shot;
}

// The same with every visible GL view of the window painted in.
inline QImage windowPicture(QWidget& window) {
  QImage shot = window.grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&shot);
  for (auto* view : window.findChildren<widgets::VtkOpenGLWidget*>())
    if (view->isVisible())
      painter.drawImage(QRect(view->mapTo(&window, QPoint(0, 0)), view->size()), view->grabFramebuffer());
  return shot;
}

inline QImage regionOf(const QImage& shot, QWidget& window, QWidget* part) {
  return shot.copy(QRect(part->mapTo(&window, QPoint(0, 0)), part->size()));
}

// Number of distinct colours (quantized to 4 bits per channel) in an image.
inline int colourCount(const QImage& image) {
  QSet<int> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      const QRgb c = image.pixel(x, y);
      colours.insert(((qRed(c) >> 4) << 8) | ((qGreen(c) >> 4) << 4) | (qBlue(c) >> 4));
    }
  return static_cast<int>(colours.size());
}

// Pixels within `tolerance` (sum of channel differences) of a colour.
inline int pixelsNear(const QImage& image, QColor colour, int tolerance = 60) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n +=
          std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) + std::abs(c.blue() - colour.blue()) <
                  tolerance
              ? 1
              : 0;
    }
  return n;
}

inline std::filesystem::path screenshotFolder() {
  const auto dir = std::filesystem::path(RAILFLEX_BINARY_DIR) / "screenshots";
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace railflex::testing
