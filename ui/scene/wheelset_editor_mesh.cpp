#include "ui/scene/wheelset_editor_mesh.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataSetMapper.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnstructuredGrid.h>

namespace railflex::scene {

vtkSmartPointer<vtkUnstructuredGrid> unstructuredGridOf(const fe::Mesh& mesh) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.nodeCount());
  for (int i = 0; i < mesh.nodeCount(); ++i) points->SetPoint(i, mesh.nodes[i].data());
  grid->SetPoints(points);
  grid->Allocate(mesh.elementCount());
  for (const auto& e : mesh.elements) {
    vtkIdType ids[8];
    const int n = fe::nodeCount(e.type);
    for (int k = 0; k < n; ++k) ids[k] = e.nodes[k];
    grid->InsertNextCell(e.type == fe::ElementType::Hex8 ? VTK_HEXAHEDRON : VTK_WEDGE, n, ids);
  }
  return grid;
}

WheelsetMeshScene::WheelsetMeshScene() {
  renderer_->SetBackground(0.97, 0.97, 0.98);
  renderer_->SetBackground2(0.80, 0.84, 0.90);
  renderer_->GradientBackgroundOn();
  auto* p = actor_->GetProperty();
  p->SetColor(0.72, 0.75, 0.80);
  p->SetEdgeVisibility(true);
  p->SetEdgeColor(0.18, 0.22, 0.30);
  p->SetLineWidth(0.6f);
  p->SetAmbient(0.15);
  p->SetDiffuse(0.8);
  p->SetSpecular(0.25);
  p->SetSpecularPower(20);
  actor_->VisibilityOff();
  renderer_->AddActor(actor_);
}

WheelsetMeshScene::~WheelsetMeshScene() = default;

void WheelsetMeshScene::setMesh(const fe::Mesh& mesh) {
  grid_ = unstructuredGridOf(mesh);
  rebuild();
  if (!has_camera_) resetCamera();
}

void WheelsetMeshScene::clear() {
  grid_ = nullptr;
  rebuild();
}

void WheelsetMeshScene::setClipped(bool clipped) {
  clipped_ = clipped;
  rebuild();
}

void WheelsetMeshScene::rebuild() {
  if (!grid_ || grid_->GetNumberOfCells() == 0) {
    actor_->VisibilityOff();
    actor_->SetMapper(nullptr);
    shown_ = nullptr;
    return;
  }
  shown_ = grid_;
  if (clipped_) {
    // Keep the whole elements with every node at x <= 0 (away from the camera): their faces on the
    // plane show the cross-section's quads.
    shown_ = vtkSmartPointer<vtkUnstructuredGrid>::New();
    shown_->SetPoints(grid_->GetPoints());
    shown_->Allocate(grid_->GetNumberOfCells() / 2 + 1);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < grid_->GetNumberOfCells(); ++c) {
      grid_->GetCellPoints(c, ids);
      bool keep = true;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds() && keep; ++k) keep = grid_->GetPoint(ids->GetId(k))[0] <= 1e-9;
      if (keep) shown_->InsertNextCell(grid_->GetCellType(c), ids);
    }
  }
  // vtkDataSetMapper draws the outer faces of the volume cells.
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(shown_);
  actor_->SetMapper(mapper);
  actor_->VisibilityOn();
}

void WheelsetMeshScene::resetCamera() {
  // Axle along y (body frame, revolve.h), z up; look obliquely from the +x side, axle horizontal.
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(2.6, -1.5, 1.1);
  camera->SetViewUp(0, 0, 1);
  renderer_->ResetCamera();
  camera->Zoom(1.35);
  has_camera_ = true;
}

int WheelsetMeshScene::shownElementCount() const {
  return shown_ && actor_->GetVisibility() ? static_cast<int>(shown_->GetNumberOfCells()) : 0;
}

}  // namespace railflex::scene
