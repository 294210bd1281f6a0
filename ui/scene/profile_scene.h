#pragma once
// Cross-section view of a wheelset on a track section for the profile view: the left and the right
// wheel / rail pair in track position (each in its own pane, seen in the direction of travel, true
// scale), the contact points with their normals, every patch as a band along its contact plane coloured
// by its pressure, and below them the pressure field of each patch in plan view (rolling direction up)
// with a common colour bar [MPa]. VTK only, no Qt.
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/contact/wheelset_contact.h"

class vtkActor;
class vtkActor2D;
class vtkColorTransferFunction;
class vtkImageData;
class vtkRenderWindow;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace railflex::scene {

// Patches of one wheelset evaluation, in the order the scene draws them (left wheel first).
struct ScenePatch {
  int side = +1;  // +1 left, -1 right
  int index = 0;  // patch number on its wheel (0-based)
  const contact::PatchResult* patch = nullptr;
};
std::vector<ScenePatch> scenePatches(const contact::WheelsetResult& result);

// Short name of a patch: "L1 tread", "R2 flange" (flange: contact angle above 45 degrees).
std::string patchLabel(const ScenePatch& p);

class ProfileScene {
 public:
  ProfileScene();
  ~ProfileScene();
  ProfileScene(const ProfileScene&) = delete;
  ProfileScene& operator=(const ProfileScene&) = delete;

  // Draws the pair at the pose of `result` with its patches. nominal_radius: the wheels' r0 [m].
  void update(const contact::WheelsetContact& pair, double nominal_radius, const contact::WheelsetResult& result);
  // Message shown instead of patches (e.g. why the pair could not be evaluated); empty hides it.
  void setMessage(const std::string& text);
  // Marks point `index` of the wheel or the rail profile in the left pane (the point table's current row;
  // applied at the next update); index < 0 hides the mark.
  void setHighlight(bool wheel, int index) {
    highlight_wheel_ = wheel;
    highlight_index_ = index;
  }
  // Centres both panes on their rail heads again (after the user panned / zoomed).
  void resetCameras();
  // Fits the patch plan to the window's width / height (call when the view is resized).
  void setViewAspect(double width_over_height);

  void addTo(vtkRenderWindow* window);
  void removeFrom(vtkRenderWindow* window);
  // Offscreen picture of all panes (needs an X display, as scene::renderImage).
  vtkSmartPointer<vtkImageData> renderImage(int width, int height);

  // Upper end of the colour bar [Pa] (a round number above the largest pmax).
  double pressureRange() const { return pressure_range_; }
  int drawnPatchCount() const { return drawn_patches_; }

 private:
  struct Pane;
  void buildPane(Pane& pane, const contact::WheelsetContact& pair, double r0, const contact::WheelsetResult& r);
  void buildPatchPlan(const contact::WheelsetResult& r);
  void fitPlanCamera();

  std::vector<Pane*> panes_;  // left, right (owned)
  vtkNew<vtkRenderer> plan_;  // patch pressure fields
  vtkNew<vtkColorTransferFunction> pressure_colours_;
  vtkNew<vtkScalarBarActor> colour_bar_;
  vtkNew<vtkTextActor> plan_title_;
  vtkNew<vtkTextActor> message_;
  vtkSmartPointer<vtkActor2D> plan_edge_;
  vtkNew<vtkActor> scale_bar_;  // a round length in the patch plan [mm]
  vtkNew<vtkTextActor> scale_text_;
  std::vector<vtkSmartPointer<vtkActor>> plan_actors_;
  std::vector<vtkSmartPointer<vtkActor2D>> plan_labels_;
  double pressure_range_ = 1e9;
  double view_aspect_ = 16.0 / 9.0;
  double plan_width_ = 10, plan_extent_ = 1;  // [mm] patches laid side by side; largest |x|
  int drawn_patches_ = 0;
  bool cameras_placed_ = false;
  bool highlight_wheel_ = true;
  int highlight_index_ = -1;
};

}  // namespace railflex::scene
