#include "ui/scene/scene_look.h"

#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace railflex::scene {

void applySceneLook(vtkRenderer* renderer, const Eigen::Vector3d& key_position, const Eigen::Vector3d& fill_position) {
  renderer->GradientBackgroundOn();
  renderer->SetBackground(0.86, 0.89, 0.93);   // bottom
  renderer->SetBackground2(0.46, 0.58, 0.73);  // top
  renderer->UseFXAAOn();
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> key;
  key->SetLightTypeToSceneLight();
  key->SetPosition(key_position.x(), key_position.y(), key_position.z());
  key->SetFocalPoint(0, 0, 0);
  key->SetIntensity(0.75);
  renderer->AddLight(key);
  vtkNew<vtkLight> fill;
  fill->SetLightTypeToSceneLight();
  fill->SetPosition(fill_position.x(), fill_position.y(), fill_position.z());
  fill->SetFocalPoint(0, 0, 0);
  fill->SetIntensity(0.35);
  renderer->AddLight(fill);
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.3);
  renderer->AddLight(head);
}

void addTitleAndCaption(vtkRenderer* renderer, vtkTextActor* title, vtkTextActor* caption) {
  for (auto* text : {title, caption}) {
    auto* p = text->GetTextProperty();
    p->SetFontFamilyToArial();
    p->SetColor(0.08, 0.1, 0.14);
    p->SetFontSize(15);
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    renderer->AddActor2D(text);
  }
  title->GetTextProperty()->BoldOn();
  title->GetTextProperty()->SetVerticalJustificationToTop();
  title->SetPosition(0.012, 0.985);
  caption->SetPosition(0.012, 0.015);
}

}  // namespace railflex::scene
