#pragma once
// The pieces of a run exported for ParaView (run_export.h): each a VTK unstructured grid whose points and
// point fields are set for one output sample at a time. Geometry in the world (the inertial frame of the
// route, curves and cant included) at true scale; every piece has the point field "displacement" [m, world
// axes] (zero on rigid bodies), so that ParaView's Warp By Vector magnifies the elastic parts of all pieces
// alike.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "core/fe/rfmodal.h"
#include "core/results/result_file.h"
#include "core/track/elastic_track.h"
#include "ui/scene/route_map.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace railflex::scene {

// The channels of a result file, each read once when first asked for.
class ChannelColumns {
 public:
  explicit ChannelColumns(const results::ResultFile& file) : file_(file) {}
  bool has(const std::string& path) const;
  // Throws InputError (the file, the path) when the file has no such channel.
  const std::vector<double>& column(const std::string& path);

 private:
  const results::ResultFile& file_;
  std::map<std::string, std::vector<double>> columns_;
};

class ExportPiece {
 public:
  virtual ~ExportPiece() = default;
  const std::string& name() const { return name_; }
  // False: the piece is the same at every sample (written once).
  virtual bool moves() const { return true; }
  // Sets the points and fields for output sample `sample` of the run.
  virtual void setSample(size_t sample) = 0;
  vtkUnstructuredGrid* grid() const { return grid_; }

 protected:
  explicit ExportPiece(std::string name);
  std::string name_;
  vtkSmartPointer<vtkUnstructuredGrid> grid_;
};

// Where a body's pose is in the channels: /NAME/x, y, z, yaw, roll, pitch (track-relative, the route's
// developed coordinates), or another channel for the pitch (an Euler wheelset's mesh angle).
struct PoseChannels {
  std::string x, y, z, yaw, roll, pitch;
  static PoseChannels of(const std::string& body);
};

// An elastic wheelset: its FE mesh (hex8 and wedge6 cells) at the floating frame's pose, with the point
// fields "displacement" (the elastic displacement H w of the first `modes` modes, world axes) and, when the
// modal file has stress modes, "von_mises" [Pa]. The modal coordinates are /NAME/elastic/modes/w1.. .
std::unique_ptr<ExportPiece> elasticWheelsetPiece(const std::string& name, const fe::ModalBody& modal, int modes,
                                                  const PoseChannels& pose, ChannelColumns& columns,
                                                  const RouteMap& route);

// A rigid body (a rigid wheelset, a bogie frame, an axle box, ...): `surface` (body frame) at its pose.
std::unique_ptr<ExportPiece> rigidBodyPiece(const std::string& name, vtkPolyData* surface, const PoseChannels& pose,
                                            ChannelColumns& columns, const RouteMap& route);

// The elastic track's section: each rail a polyline through its nodes at the crown (cell field "component"
// 0 left rail, 1 right rail) and each sleeper a line between the rails at their foot (component 2), with the
// field "displacement" (rails: lateral v and vertical w; sleepers: y, and z + roll * lateral position) of the
// deformation sample nearest to each output sample (/track_deformation, docs/results.md).
std::unique_ptr<ExportPiece> elasticTrackPiece(const results::ResultFile& file, const track::ElasticTrack& track,
                                               const std::vector<double>& output_times, const RouteMap& route);

// The two rails of a rigid track from s0 to s1 as polylines at the crown, a point every metre (the same at
// every sample).
std::unique_ptr<ExportPiece> railsPiece(double s0, double s1, double rail_distance, const RouteMap& route);

}  // namespace railflex::scene
