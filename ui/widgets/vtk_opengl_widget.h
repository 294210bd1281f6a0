#pragma once
// The project's Qt6 <-> VTK view: a QOpenGLWidget that owns a vtkGenericOpenGLRenderWindow and
// forwards Qt input to a VTK interactor. (Debian's QVTKOpenGLNativeWidget is built for Qt5 only.)
// VTK renders into its own framebuffer inside paintGL(); the result is blitted into the widget's.
#include <QOpenGLWidget>
#include <QPointF>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorObserver;
class vtkObject;

namespace railflex::widgets {

class VtkOpenGLWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  vtkGenericOpenGLRenderWindow* renderWindow() const { return window_; }
  vtkGenericRenderWindowInteractor* interactor() const { return interactor_; }
  // Default: trackball camera (left rotate, middle / shift-left pan, right / wheel zoom).
  void setInteractorStyle(vtkInteractorObserver* style);

  // The default OpenGL format VTK needs (3.2 core, depth 24, stencil 8); set before QApplication.
  static void setDefaultSurfaceFormat();

 signals:
  // A left click without dragging (the camera did not move) at display pixel (x, y) in VTK's
  // coordinates: device pixels, origin at the bottom left (what vtkRenderer pickers take).
  void clicked(int x, int y);

 public slots:
  void render() { update(); }

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void onWindowEvent(vtkObject* caller, unsigned long event, void* data);
  void setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat = 0);

  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkInteractorObserver> style_;
  QPointF press_position_;
  bool left_pressed_ = false;
  bool initialized_ = false;
  bool in_paint_ = false;
};

}  // namespace railflex::widgets
