#include "ui/scene/modal_mode_view.h"

#include <algorithm>
#include <array>
#include <map>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace railflex::scene {

namespace {

// Faces of the element types in CalculiX order (hex8: bottom 0-3, top 4-7; wedge6: triangles 0-2, 3-5).
const std::vector<std::vector<int>>& facesOf(fe::ElementType type) {
  static const std::vector<std::vector<int>> hex{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  static const std::vector<std::vector<int>> wedge{{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  return type == fe::ElementType::Hex8 ? hex : wedge;
}

void styleText(vtkTextProperty* p, int size, bool bold) {
  p->SetFontFamilyToArial();
  p->SetFontSize(size);
  p->SetBold(bold);
  p->SetColor(0.13, 0.14, 0.17);
}

}  // namespace

std::vector<std::vector<int>> surfaceFaces(const fe::Mesh& mesh) {
  // A face shared by two elements is interior; keyed by its sorted node indices.
  std::map<std::array<int, 4>, std::pair<int, std::vector<int>>> seen;
  for (const auto& e : mesh.elements)
    for (const auto& local : facesOf(e.type)) {
      std::vector<int> face;
      for (int i : local) face.push_back(e.nodes[i]);
      std::array<int, 4> key{-1, -1, -1, -1};
      std::copy(face.begin(), face.end(), key.begin());
      std::sort(key.begin(), key.end());
      auto [it, inserted] = seen.try_emplace(key, 0, face);
      ++it->second.first;
    }
  std::vector<std::vector<int>> out;
  for (auto& [key, value] : seen)
    if (value.first == 1) out.push_back(std::move(value.second));
  return out;
}

ModalModeView::ModalModeView() {
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.97, 0.98, 0.99);
  renderer_->SetBackground2(0.80, 0.84, 0.90);

  // Blue (rest) to red (largest motion), as FE post-processors do.
  colours_->SetColorSpaceToDiverging();
  colours_->AddRGBPoint(0.0, 0.23, 0.30, 0.75);
  colours_->AddRGBPoint(1.0, 0.71, 0.02, 0.15);
  magnitude_->SetName("|u|");
  surface_->SetPoints(points_);
  surface_->GetPointData()->SetScalars(magnitude_);
  mapper_->SetInputData(surface_);
  mapper_->SetLookupTable(colours_);
  mapper_->SetScalarModeToUsePointData();
  mapper_->SetColorModeToMapScalars();
  mapper_->SetScalarRange(0, 1);
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->SetEdgeColor(0.15, 0.15, 0.18);
  actor_->GetProperty()->SetAmbient(0.25);
  actor_->GetProperty()->SetDiffuse(0.8);
  renderer_->AddActor(actor_);

  vtkNew<vtkPolyDataMapper> reference_mapper;
  reference_mapper->SetInputData(reference_);
  reference_mapper->ScalarVisibilityOff();
  reference_actor_->SetMapper(reference_mapper);
  reference_actor_->GetProperty()->SetRepresentationToWireframe();
  reference_actor_->GetProperty()->SetColor(0.35, 0.38, 0.45);
  reference_actor_->GetProperty()->SetOpacity(0.35);
  reference_actor_->GetProperty()->LightingOff();
  renderer_->AddActor(reference_actor_);

  colour_bar_->SetLookupTable(colours_);
  colour_bar_->SetTitle("|u| / max");
  colour_bar_->SetNumberOfLabels(5);
  colour_bar_->SetLabelFormat("%.2f");
  colour_bar_->SetOrientationToVertical();
  colour_bar_->SetPosition(0.88, 0.15);
  colour_bar_->SetWidth(0.08);
  colour_bar_->SetHeight(0.7);
  colour_bar_->UnconstrainedFontSizeOn();
  styleText(colour_bar_->GetTitleTextProperty(), 14, true);
  styleText(colour_bar_->GetLabelTextProperty(), 12, false);
  colour_bar_->GetLabelTextProperty()->ItalicOff();
  colour_bar_->GetTitleTextProperty()->ItalicOff();
  renderer_->AddActor2D(colour_bar_);

  styleText(caption_->GetTextProperty(), 16, true);
  caption_->SetPosition(12, 12);
  renderer_->AddActor2D(caption_);
}

ModalModeView::~ModalModeView() = default;

void ModalModeView::setMesh(const fe::Mesh& mesh) {
  nodes_ = mesh.nodes;
  shape_ = Eigen::VectorXd::Zero(mesh.dofCount());
  max_displacement_ = 0;
  const auto faces = surfaceFaces(mesh);
  faces_ = static_cast<long>(faces.size());
  vtkNew<vtkCellArray> cells;
  for (const auto& f : faces) {
    std::vector<vtkIdType> ids(f.begin(), f.end());
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  points_->SetNumberOfPoints(static_cast<vtkIdType>(nodes_.size()));
  magnitude_->SetNumberOfValues(static_cast<vtkIdType>(nodes_.size()));
  magnitude_->Fill(0);
  vtkNew<vtkPoints> rest;
  rest->SetNumberOfPoints(static_cast<vtkIdType>(nodes_.size()));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (size_t k = 0; k < nodes_.size(); ++k) {
    rest->SetPoint(static_cast<vtkIdType>(k), nodes_[k].data());
    lo = lo.cwiseMin(nodes_[k]);
    hi = hi.cwiseMax(nodes_[k]);
  }
  size_ = nodes_.empty() ? 1.0 : std::max((hi - lo).maxCoeff(), 1e-9);
  surface_->SetPolys(cells);
  reference_->SetPoints(rest);
  reference_->SetPolys(cells);
  // Element edges help on coarse meshes and only blacken fine ones.
  actor_->GetProperty()->SetEdgeVisibility(faces_ < 20000);
  caption_->SetInput("");
  updatePoints();
  resetCamera();
}

void ModalModeView::setMode(const Eigen::VectorXd& shape, const std::string& caption) {
  shape_ =
      shape.size() == static_cast<Eigen::Index>(3 * nodes_.size()) ? shape : Eigen::VectorXd::Zero(3 * nodes_.size());
  max_displacement_ = 0;
  for (size_t k = 0; k < nodes_.size(); ++k)
    max_displacement_ = std::max(max_displacement_, shape_.segment<3>(3 * k).norm());
  for (size_t k = 0; k < nodes_.size(); ++k)
    magnitude_->SetValue(static_cast<vtkIdType>(k),
                         max_displacement_ > 0 ? shape_.segment<3>(3 * k).norm() / max_displacement_ : 0.0);
  magnitude_->Modified();
  caption_->SetInput(caption.c_str());
  updatePoints();
}

void ModalModeView::setScale(double fraction_of_size) {
  scale_ = fraction_of_size;
  updatePoints();
}

void ModalModeView::setPhase(double phase) {
  phase_ = phase;
  updatePoints();
}

double ModalModeView::drawingFactor() const {
  return max_displacement_ > 0 ? scale_ * size_ / max_displacement_ : 0.0;
}

void ModalModeView::updatePoints() {
  const double f = phase_ * drawingFactor();
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const Eigen::Vector3d p = nodes_[k] + f * shape_.segment<3>(3 * k);
    points_->SetPoint(static_cast<vtkIdType>(k), p.data());
  }
  points_->Modified();
  surface_->Modified();
}

void ModalModeView::resetCamera() {
  auto* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(1.0, -1.6, 1.1);  // an oblique view from the front right, z up
  camera->SetViewUp(0, 0, 1);
  renderer_->ResetCamera(reference_->GetBounds());
  camera->Zoom(1.05);
  camera->SetWindowCenter(0.12, 0.0);  // the model left of the colour bar
}

}  // namespace railflex::scene
