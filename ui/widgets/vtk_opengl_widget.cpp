#include "ui/widgets/vtk_opengl_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <cmath>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderWindowInteractor.h>

namespace railflex::widgets {

namespace {
constexpr double kClickTolerance = 4.0;  // press-to-release distance below which a left drag is a click [px]
}  // namespace

void VtkOpenGLWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(120, 90);

  window_->SetReadyForRendering(false);
  window_->SetMultiSamples(0);
  window_->SetFrameBlitModeToNoBlit();  // paintGL() blits into Qt's framebuffer itself
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff();  // renders only happen in paintGL()
  interactor_->Enable();
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  setInteractorStyle(style);

  for (const unsigned long event :
       {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent, vtkCommand::WindowFrameEvent}) {
    window_->AddObserver(event, this, &VtkOpenGLWidget::onWindowEvent);
  }
  // The interactor asks for a render (camera moved): repaint the widget.
  interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkOpenGLWidget::onWindowEvent);
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  if (initialized_ && context()) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
  window_->SetReadyForRendering(false);
  window_->RemoveAllObservers();
  interactor_->RemoveAllObservers();
}

void VtkOpenGLWidget::setInteractorStyle(vtkInteractorObserver* style) {
  style_ = style;
  interactor_->SetInteractorStyle(style);
}

void VtkOpenGLWidget::onWindowEvent(vtkObject*, unsigned long event, void* call_data) {
  switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Not QOpenGLWidget::makeCurrent(): that rebinds Qt's framebuffer behind VTK's state cache.
      if (context()) context()->makeCurrent(context()->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool& current = *static_cast<bool*>(call_data);
      current = context() && QOpenGLContext::currentContext() == context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      if (!in_paint_) update();
      break;
    case vtkCommand::RenderEvent:
      update();
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::initializeGL() {
  window_->SetOwnContext(false);
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->SetReadyForRendering(true);
  window_->OpenGLInitContext();
  initialized_ = true;
}

void VtkOpenGLWidget::resizeGL(int w, int h) {
  const qreal ratio = devicePixelRatioF();
  const int pw = static_cast<int>(w * ratio), ph = static_cast<int>(h * ratio);
  interactor_->UpdateSize(pw, ph);  // also sizes the render window
  window_->SetSize(pw, ph);
}

void VtkOpenGLWidget::paintGL() {
  if (!initialized_) return;
  in_paint_ = true;
  window_->SetReadyForRendering(true);
  window_->Render();
  in_paint_ = false;

  // Blit VTK's display framebuffer into the widget's framebuffer.
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  const qreal ratio = devicePixelRatioF();
  const int w = static_cast<int>(width() * ratio), h = static_cast<int>(height() * ratio);
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffers[1] = {GL_COLOR_ATTACHMENT0};
  f->glDrawBuffers(1, buffers);
  const GLboolean scissor = f->glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) {
    window_->GetState()->vtkglDisable(GL_SCISSOR_TEST);
    f->glDisable(GL_SCISSOR_TEST);
  }
  int* size = window_->GetRenderFramebuffer()->GetLastSize();
  window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  if (scissor) {
    window_->GetState()->vtkglEnable(GL_SCISSOR_TEST);
    f->glEnable(GL_SCISSOR_TEST);
  }
  // Opaque alpha, or the compositor blends the picture with what lies behind the window.
  GLboolean mask[4];
  f->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  GLfloat clear[4];
  f->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  f->glClearColor(0, 0, 0, 1);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  f->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  // VTK's cached framebuffer bindings no longer match GL: let it re-read them next time.
  window_->GetState()->ResetFramebufferBindings();
}

void VtkOpenGLWidget::setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat) {
  const qreal ratio = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(position.x() * ratio), static_cast<int>(position.y() * ratio),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton:
      press_position_ = event->position();
      left_pressed_ = true;
      interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent);
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers(), 1);
  if (event->button() == Qt::LeftButton) interactor_->InvokeEvent(vtkCommand::LeftButtonDoubleClickEvent);
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton: {
      interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
      // Within a few pixels of the press it was a click, not a rotation of the camera.
      const QPointF moved = event->position() - press_position_;
      if (left_pressed_ && std::abs(moved.x()) + std::abs(moved.y()) < kClickTolerance) {
        const qreal ratio = devicePixelRatioF();
        emit clicked(static_cast<int>(event->position().x() * ratio),
                     window_->GetSize()[1] - 1 - static_cast<int>(event->position().y() * ratio));
      }
      left_pressed_ = false;
      break;
    }
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent);
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  event->accept();
}

void VtkOpenGLWidget::keyPressEvent(QKeyEvent* event) {
  const QByteArray text = event->text().toLatin1();
  interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, text.isEmpty() ? '\0' : text[0],
                                      event->isAutoRepeat() ? 1 : 0);
  interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
  if (!text.isEmpty()) interactor_->InvokeEvent(vtkCommand::CharEvent);
  QOpenGLWidget::keyPressEvent(event);
}

void VtkOpenGLWidget::keyReleaseEvent(QKeyEvent* event) {
  interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent);
  QOpenGLWidget::keyReleaseEvent(event);
}

void VtkOpenGLWidget::enterEvent(QEnterEvent* event) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent);
  QOpenGLWidget::enterEvent(event);
}

void VtkOpenGLWidget::leaveEvent(QEvent* event) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent);
  QOpenGLWidget::leaveEvent(event);
}

}  // namespace railflex::widgets
