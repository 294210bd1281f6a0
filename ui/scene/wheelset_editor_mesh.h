#pragma once
// The wheelset editor's mesh preview: the surface of a revolved hex8/wedge6 mesh (fe::Mesh) with its
// element edges, optionally clipped by the plane x = 0 (whole elements on the camera side removed) to show the
// cross-section. VTK only, no Qt.
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/fe/mesh.h"

class vtkActor;
class vtkRenderer;
class vtkUnstructuredGrid;

namespace railflex::scene {

// The mesh as a VTK unstructured grid (hexahedra and wedges; connectivity orders agree with CalculiX's).
vtkSmartPointer<vtkUnstructuredGrid> unstructuredGridOf(const fe::Mesh& mesh);

class WheelsetMeshScene {
 public:
  WheelsetMeshScene();
  ~WheelsetMeshScene();
  WheelsetMeshScene(const WheelsetMeshScene&) = delete;
  WheelsetMeshScene& operator=(const WheelsetMeshScene&) = delete;

  void setMesh(const fe::Mesh& mesh);
  void clear();
  void setClipped(bool clipped);
  bool isClipped() const { return clipped_; }
  void resetCamera();

  vtkRenderer* renderer() const { return renderer_; }
  int shownElementCount() const;  // elements drawn (fewer when clipped; 0 when empty)

 private:
  void rebuild();

  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkActor> actor_;
  vtkSmartPointer<vtkUnstructuredGrid> grid_, shown_;
  bool clipped_ = false;
  bool has_camera_ = false;
};

}  // namespace railflex::scene
