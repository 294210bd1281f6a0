#pragma once
// The common look of RailFlex's 3D track views (the vehicle scene and the track structure view): a sky
// gradient, FXAA, a key light, a weaker fill light and the headlight, and the title / caption texts.
#include <Eigen/Core>

class vtkRenderer;
class vtkTextActor;

namespace railflex::scene {

// Key light (intensity 0.75) and fill light (0.35) at the given positions, aimed at the origin, plus a
// headlight (0.3); replaces VTK's automatic light.
void applySceneLook(vtkRenderer* renderer, const Eigen::Vector3d& key_position, const Eigen::Vector3d& fill_position);

// A bold title at the top left and a caption at the bottom left, added to the renderer.
void addTitleAndCaption(vtkRenderer* renderer, vtkTextActor* title, vtkTextActor* caption);

}  // namespace railflex::scene
