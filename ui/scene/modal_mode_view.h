#pragma once
// 3D view of a solid FE mesh deformed by one mode shape, for the modal import wizard: the outer surface
// of the mesh (faces of hex8 / wedge6 elements that belong to one element only), moved by
// phase * scale * phi, coloured by |phi| of the mode with a colour bar, over the undeformed surface
// drawn as a faint wireframe. VTK only, no Qt; the widget animates it by calling setPhase().
#include <string>
#include <vector>

#include <vtkNew.h>
#include <Eigen/Core>

#include "core/fe/mesh.h"

class vtkActor;
class vtkColorTransferFunction;
class vtkDoubleArray;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace railflex::scene {

// Boundary faces of a solid mesh (node indices, 3 or 4 per face; outward order not guaranteed).
std::vector<std::vector<int>> surfaceFaces(const fe::Mesh& mesh);

class ModalModeView {
 public:
  ModalModeView();
  ~ModalModeView();
  ModalModeView(const ModalModeView&) = delete;
  ModalModeView& operator=(const ModalModeView&) = delete;

  // Builds the surface of `mesh` (undeformed, no mode) and fits the camera.
  void setMesh(const fe::Mesh& mesh);
  // Mode shape over the mesh DOFs (3 per node, DOF 3k + d) and its caption ("Mode 7: 123.4 Hz").
  void setMode(const Eigen::VectorXd& shape, const std::string& caption);
  // Largest displacement of the drawn mode as a fraction of the mesh's largest extent (0.1: 10 %).
  void setScale(double fraction_of_size);
  // Instantaneous amplitude in [-1, 1] (sin(omega t) of the animation).
  void setPhase(double phase);
  void resetCamera();

  vtkRenderer* renderer() const { return renderer_; }
  int faceCount() const { return static_cast<int>(faces_); }
  // Metres drawn per unit modal displacement (scale / max |phi| * size).
  double drawingFactor() const;
  double maxDisplacement() const { return max_displacement_; }

 private:
  void updatePoints();

  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkPoints> points_;
  vtkNew<vtkPolyData> surface_;
  vtkNew<vtkDoubleArray> magnitude_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkPolyData> reference_;
  vtkNew<vtkActor> reference_actor_;
  vtkNew<vtkColorTransferFunction> colours_;
  vtkNew<vtkScalarBarActor> colour_bar_;
  vtkNew<vtkTextActor> caption_;
  std::vector<Eigen::Vector3d> nodes_;
  Eigen::VectorXd shape_;
  double size_ = 1, scale_ = 0.1, phase_ = 1, max_displacement_ = 0;
  long faces_ = 0;
};

}  // namespace railflex::scene
