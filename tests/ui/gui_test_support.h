#pragma once
// Shared pieces of the GUI tests: the one QApplication (xcb platform under Xvfb; Qt's offscreen platform
// crashes with QOpenGLWidget in Qt 6.4), which counts the time spent painting, window pictures with the GL views
// painted in, simple image measures, and the folder screenshots are saved to. Settings (QSettings) go to a folder of
// the test process's own, removed at its end: a test never reads or changes the settings of the user running it.
#include <unistd.h>

#include <algorithm>
#include <chrono>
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
#include <QTimer>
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

// The test process's application. It adds up the time the GUI thread spends painting (windows' update
// requests and paint events, inside which the GL views draw), so that stall checks can tell the
// application's own work on the GUI thread from the GL driver's: on the software rasteriser under Xvfb the
// first draw of a new view JIT-compiles its shaders, 50-300 ms on a loaded two-core machine, where a GPU
// takes a few.
class TestApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    const auto type = event->type();
    if (painting_depth_ > 0 || (type != QEvent::UpdateRequest && type != QEvent::Paint))
      return QApplication::notify(receiver, event);
    const auto start = std::chrono::steady_clock::now();
    ++painting_depth_;
    const bool handled = QApplication::notify(receiver, event);
    --painting_depth_;
    painting_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return handled;
  }
  // GUI-thread time spent painting since the process started [ms].
  static double paintingMs() { return painting_ms_; }

 private:
  static inline int painting_depth_ = 0;
  static inline double painting_ms_ = 0;
};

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
    app = new TestApplication(argc, argv);
  }
  return *app;
}

// The largest gap between two ticks of a 10 ms GUI-thread timer: how long the GUI thread was kept from its
// events. largestMs() leaves out the time spent painting within the gap (the GL driver's drawing, see
// TestApplication), which is the application's own work; largestRawMs() is the whole gap.
class GuiThreadGapWatch {
 public:
  GuiThreadGapWatch() {
    QObject::connect(&ticker_, &QTimer::timeout, [this] {
      const auto now = std::chrono::steady_clock::now();
      const double painting = TestApplication::paintingMs();
      const double gap = std::chrono::duration<double, std::milli>(now - last_).count();
      largest_raw_ms_ = std::max(largest_raw_ms_, gap);
      largest_ms_ = std::max(largest_ms_, gap - (painting - last_painting_));
      last_ = now;
      last_painting_ = painting;
    });
  }
  void start() {
    reset();
    ticker_.start(10);
  }
  void reset() {
    last_ = std::chrono::steady_clock::now();
    last_painting_ = TestApplication::paintingMs();
    largest_ms_ = largest_raw_ms_ = 0;
  }
  void stop() { ticker_.stop(); }
  double largestMs() const { return largest_ms_; }
  double largestRawMs() const { return largest_raw_ms_; }

 private:
  QTimer ticker_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  double last_painting_ = 0;
  double largest_ms_ = 0, largest_raw_ms_ = 0;
};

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
