#pragma once
// The elastic track in 3D (VTK only, no Qt): both rails swept along the alignment with a UIC 60-like
// section, rail pads, sleepers as boxes, the ballast bed and the ground, for the finite section of
// core/track/elastic_track.h placed on the route at s_origin. An optional vertical displacement of every
// rail node and sleeper (TrackStructureDeflection) is drawn magnified and coloured (blue down, red up),
// so that a run can show the deflection under the vehicle; staticDeflection() gives the deflection line
// under wheel loads for a preview and for the render test.
#include <array>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <Eigen/Core>

#include "core/track/alignment.h"
#include "core/track/elastic_track.h"
#include "core/track/track_description.h"

class vtkActor;
class vtkLookupTable;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace railflex::scene {

// Vertical displacements of the elastic track (track frame, z up) [m].
struct TrackStructureDeflection {
  std::array<std::vector<double>, 2> rail;  // per rail node (node i at x = i * element_length), by track::Rail
  std::vector<double> sleeper;              // per sleeper (sleeper j at x = j * spacing)
  bool empty() const { return rail[0].empty() && rail[1].empty() && sleeper.empty(); }
};

// The vertical displacements of a state vector q of `track`.
TrackStructureDeflection deflectionOf(const track::ElasticTrack& track, const Eigen::VectorXd& q);

// A wheel load at x along the section: the same downward force on both rails [N].
struct TrackWheelLoad {
  double x = 0;      // [m]
  double force = 0;  // per rail, positive downwards [N]
};

// Static deflection K q = f of the elastic track under the wheel loads (sparse LDLT).
Eigen::VectorXd staticDeflection(const track::ElasticTrack& track, const std::vector<TrackWheelLoad>& loads);

class TrackStructureScene {
 public:
  TrackStructureScene();
  ~TrackStructureScene();
  TrackStructureScene(const TrackStructureScene&) = delete;
  TrackStructureScene& operator=(const TrackStructureScene&) = delete;

  // The first build aims the camera at the middle of the section; later ones keep it.
  // Builds the section of `spec` (rails from x = 0 to (sleepers - 1) * spacing) on the route, its x = 0 at
  // route position s_origin; `rail_distance` is the lateral distance of the rail centres.
  void build(const track::ElasticTrackSpec& spec, const track::Alignment& alignment, double s_origin,
             double rail_distance);
  // Draws the displacements multiplied by `scale` and coloured by their true value; vectors of the wrong
  // length count as zero. An empty deflection restores the plain look.
  void setDeflection(const TrackStructureDeflection& deflection, double scale);
  void clearDeflection() { setDeflection({}, 1.0); }
  void setCaption(const std::string& text);
  // Perspective view from the left rear, above the track, looking at section position x.
  void resetCamera(double x_focus);
  // Moves the camera (keeping its offset and direction) so that it looks at section position x.
  void followPosition(double x);

  double sectionLength() const { return length_; }
  int railNodes() const { return nodes_; }  // drawn (the first 400 sleepers of a longer section)
  double drawnScale() const { return scale_; }
  // Largest |displacement| of the deflection shown [m] (0 without one).
  double maxDeflection() const { return max_deflection_; }
  // Section position x of the largest rail displacement drawn (the middle without a deflection) [m].
  double peakPosition() const { return peak_x_; }
  vtkRenderer* renderer() const { return renderer_; }

 private:
  struct Frame {
    Eigen::Vector3d origin, lateral, up;  // centre line point, cant-rotated left and up directions
  };
  Frame frameAt(double x) const;
  void rebuildGeometry();

  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkTextActor> title_;
  vtkNew<vtkTextActor> caption_;
  vtkNew<vtkLookupTable> colours_;
  vtkNew<vtkScalarBarActor> legend_;
  vtkNew<vtkTextActor> legend_title_;
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  std::vector<Frame> node_frames_, sleeper_frames_;
  track::ElasticTrackSpec spec_;
  double rail_distance_ = 1.5;
  double length_ = 0;
  static constexpr int kMaxDrawnSleepers = 400;
  int nodes_ = 0;  // drawn rail nodes
  size_t full_nodes_ = 0, full_sleepers_ = 0;
  double element_length_ = 0.15;
  TrackStructureDeflection deflection_;
  double scale_ = 1.0;
  double max_deflection_ = 0;
  double peak_x_ = 0;
  bool camera_set_ = false;
};

}  // namespace railflex::scene
