#include "ui/scene/export_pieces.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <Eigen/Geometry>

#include "core/base/error.h"
#include "core/fe/assembly.h"
#include "core/fe/mesh_export.h"

namespace railflex::scene {
namespace {

vtkSmartPointer<vtkDoubleArray> vectorField(const char* name, vtkIdType points) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(points);
  a->Fill(0.0);
  return a;
}

// A_track_body = Rz(yaw) Rx(roll) Ry(pitch), the convention of the body channels (docs/conventions.md).
Eigen::Matrix3d bodyRotation(double yaw, double roll, double pitch) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

// The world pose of a body at `sample` from its track-relative channels.
class BodyPose {
 public:
  BodyPose(const PoseChannels& c, ChannelColumns& columns)
      : x_(columns.column(c.x)),
        y_(columns.column(c.y)),
        z_(columns.column(c.z)),
        yaw_(columns.column(c.yaw)),
        roll_(columns.column(c.roll)),
        pitch_(columns.column(c.pitch)) {}

  Eigen::Matrix4d world(size_t k, const RouteMap& route) const {
    Eigen::Matrix4d developed = Eigen::Matrix4d::Identity();
    developed.topLeftCorner<3, 3>() = bodyRotation(yaw_[k], roll_[k], pitch_[k]);
    developed.topRightCorner<3, 1>() = Eigen::Vector3d(x_[k], y_[k], z_[k]);
    return route.poseToWorld(developed);
  }
  size_t samples() const { return x_.size(); }

 private:
  const std::vector<double>&x_, &y_, &z_, &yaw_, &roll_, &pitch_;
};

class ElasticWheelsetPiece final : public ExportPiece {
 public:
  ElasticWheelsetPiece(const std::string& name, const fe::ModalBody& modal, int modes, const PoseChannels& pose,
                       ChannelColumns& columns, const RouteMap& route)
      : ExportPiece(name), pose_(pose, columns), route_(route), H_(modal.H.leftCols(modes)) {
    const auto& mesh = modal.mesh;
    rho_.resize(3, mesh.nodeCount());
    for (int k = 0; k < mesh.nodeCount(); ++k) rho_.col(k) = mesh.nodes[static_cast<size_t>(k)];
    for (int m = 0; m < modes; ++m) w_.push_back(&columns.column(fmt::format("/{}/elastic/modes/w{}", name, m + 1)));
    if (static_cast<int>(modal.stress_modes.size()) >= modes && modes > 0)
      stress_.assign(modal.stress_modes.begin(), modal.stress_modes.begin() + modes);

    points_->SetDataTypeToDouble();  // world coordinates of metre-sized parts, kilometres from the origin
    points_->SetNumberOfPoints(mesh.nodeCount());
    grid_->SetPoints(points_);
    grid_->Allocate(mesh.elementCount());
    vtkIdType ids[8];
    for (const auto& el : mesh.elements) {
      const auto& order = fe::vtkNodeOrder(el.type);
      const int n = fe::nodeCount(el.type);
      for (int a = 0; a < n; ++a) ids[a] = el.nodes[static_cast<size_t>(order[static_cast<size_t>(a)])];
      grid_->InsertNextCell(fe::vtkCellType(el.type), n, ids);
    }
    displacement_ = vectorField("displacement", mesh.nodeCount());
    grid_->GetPointData()->AddArray(displacement_);
    if (!stress_.empty()) {
      von_mises_->SetName("von_mises");
      von_mises_->SetNumberOfTuples(mesh.nodeCount());
      grid_->GetPointData()->AddArray(von_mises_);
    }
  }

  void setSample(size_t k) override {
    const Eigen::Matrix4d W = pose_.world(k, route_);
    const Eigen::Matrix3d R = W.topLeftCorner<3, 3>();
    Eigen::VectorXd w(static_cast<Eigen::Index>(w_.size()));
    for (size_t m = 0; m < w_.size(); ++m) w[static_cast<Eigen::Index>(m)] = (*w_[m])[k];
    const Eigen::VectorXd u = H_ * w;
    const Eigen::Index n = rho_.cols();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d p = R * rho_.col(i) + W.topRightCorner<3, 1>();
      const Eigen::Vector3d d = R * u.segment<3>(3 * i);
      points_->SetPoint(i, p.data());
      displacement_->SetTuple(i, d.data());
    }
    points_->Modified();
    displacement_->Modified();
    if (stress_.empty()) return;
    Eigen::Matrix<double, Eigen::Dynamic, 6> sigma = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
    for (size_t m = 0; m < stress_.size(); ++m) sigma += w[static_cast<Eigen::Index>(m)] * stress_[m];
    for (Eigen::Index i = 0; i < n; ++i) von_mises_->SetValue(i, fe::vonMises(sigma.row(i)));
    von_mises_->Modified();
  }

 private:
  BodyPose pose_;
  const RouteMap& route_;
  Eigen::Matrix3Xd rho_;
  Eigen::MatrixXd H_;
  std::vector<const std::vector<double>*> w_;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6>> stress_;
  vtkNew<vtkPoints> points_;
  vtkSmartPointer<vtkDoubleArray> displacement_;
  vtkNew<vtkDoubleArray> von_mises_;
};

class RigidBodyPiece final : public ExportPiece {
 public:
  RigidBodyPiece(const std::string& name, vtkPolyData* surface, const PoseChannels& pose, ChannelColumns& columns,
                 const RouteMap& route)
      : ExportPiece(name), pose_(pose, columns), route_(route) {
    const vtkIdType n = surface->GetNumberOfPoints();
    body_.resize(3, n);
    for (vtkIdType i = 0; i < n; ++i) surface->GetPoint(i, body_.col(i).data());
    points_->SetDataTypeToDouble();
    points_->SetNumberOfPoints(n);
    grid_->SetPoints(points_);
    grid_->Allocate(surface->GetNumberOfCells());
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c) {
      surface->GetCellPoints(c, ids);
      grid_->InsertNextCell(surface->GetCellType(c), ids);
    }
    grid_->GetPointData()->AddArray(vectorField("displacement", n));
  }

  void setSample(size_t k) override {
    const Eigen::Matrix4d W = pose_.world(k, route_);
    for (Eigen::Index i = 0; i < body_.cols(); ++i) {
      const Eigen::Vector3d p = W.topLeftCorner<3, 3>() * body_.col(i) + W.topRightCorner<3, 1>();
      points_->SetPoint(i, p.data());
    }
    points_->Modified();
  }

 private:
  BodyPose pose_;
  const RouteMap& route_;
  Eigen::Matrix3Xd body_;
  vtkNew<vtkPoints> points_;
};

// Rails (polylines, components 0 and 1) and sleepers (lines, component 2) over developed points.
struct TrackLines {
  std::vector<Eigen::Vector3d> developed;  // x = route s
  std::vector<std::vector<vtkIdType>> lines;
  std::vector<int> component;
};

void fillGrid(vtkUnstructuredGrid* grid, const TrackLines& lines, const RouteMap& route, vtkPoints* points) {
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(lines.developed.size()));
  for (size_t i = 0; i < lines.developed.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), route.toWorld(lines.developed[i]).data());
  points->Modified();
  if (grid->GetNumberOfCells() > 0) return;
  grid->SetPoints(points);
  vtkNew<vtkIntArray> component;
  component->SetName("component");
  for (size_t c = 0; c < lines.lines.size(); ++c) {
    const auto& ids = lines.lines[c];
    grid->InsertNextCell(ids.size() == 2 ? VTK_LINE : VTK_POLY_LINE, static_cast<vtkIdType>(ids.size()), ids.data());
    component->InsertNextValue(lines.component[c]);
  }
  grid->GetCellData()->AddArray(component);
}

class ElasticTrackPiece final : public ExportPiece {
 public:
  ElasticTrackPiece(const results::ResultFile& file, const track::ElasticTrack& track,
                    const std::vector<double>& output_times, const RouteMap& route)
      : ExportPiece("track"),
        file_(file),
        layout_(file.trackDeformationLayout()),
        times_(file.trackDeformationTimes()),
        output_times_(output_times),
        route_(route) {
    if (times_.empty())
      throw InputError("", "/track_deformation", "the result file holds no track deformation samples");
    for (int rail = 0; rail < 2; ++rail) rail_y_[rail] = track.railY(rail);
    const size_t nodes = layout_.node_x.size(), sleepers = layout_.sleeper_x.size();
    lines_.developed.resize(2 * nodes + 2 * sleepers, Eigen::Vector3d::Zero());
    for (int rail = 0; rail < 2; ++rail) {
      std::vector<vtkIdType> ids(nodes);
      for (size_t i = 0; i < nodes; ++i) ids[i] = static_cast<vtkIdType>(rail * nodes + i);
      lines_.lines.push_back(std::move(ids));
      lines_.component.push_back(rail);
    }
    for (size_t j = 0; j < sleepers; ++j) {
      const auto a = static_cast<vtkIdType>(2 * nodes + 2 * j);
      lines_.lines.push_back({a, a + 1});
      lines_.component.push_back(2);
    }
    grid_->GetPointData()->AddArray(displacement_ = vectorField("displacement", 0));
    displacement_->SetNumberOfTuples(static_cast<vtkIdType>(lines_.developed.size()));
  }

  void setSample(size_t k) override {
    // The deformation sample nearest in time to the output sample.
    const auto it = std::lower_bound(times_.begin(), times_.end(), output_times_[k]);
    size_t j = static_cast<size_t>(it - times_.begin());
    if (j == times_.size() || (j > 0 && output_times_[k] - times_[j - 1] < *it - output_times_[k])) --j;
    const results::TrackDeformationFrame frame = file_.readTrackDeformation(static_cast<long>(j));
    const auto dof = [&frame](int index) { return index < 0 ? 0.0 : frame.q[static_cast<size_t>(index)]; };
    const size_t nodes = layout_.node_x.size();
    std::vector<Eigen::Vector3d> local(lines_.developed.size(), Eigen::Vector3d::Zero());
    for (int rail = 0; rail < 2; ++rail)
      for (size_t i = 0; i < nodes; ++i) {
        const size_t p = rail * nodes + i;
        lines_.developed[p] = {frame.origin + layout_.node_x[i], rail_y_[rail], 0.0};
        local[p] = {0.0, dof(layout_.rail_v[rail][i]), dof(layout_.rail_w[rail][i])};
      }
    for (size_t j2 = 0; j2 < layout_.sleeper_x.size(); ++j2) {
      const double z = dof(layout_.sleeper_z[j2]), y = dof(layout_.sleeper_y[j2]), roll = dof(layout_.sleeper_roll[j2]);
      for (int end = 0; end < 2; ++end) {
        const size_t p = 2 * nodes + 2 * j2 + static_cast<size_t>(end);
        const double lateral = rail_y_[end];
        lines_.developed[p] = {frame.origin + layout_.sleeper_x[j2], lateral, -kRailFoot};
        local[p] = {0.0, y, z + roll * lateral};  // a rigid sleeper's roll lifts the side at +y
      }
    }
    fillGrid(grid_, lines_, route_, points_);
    for (size_t p = 0; p < local.size(); ++p) {
      const Eigen::Vector3d d = route_.frame(lines_.developed[p].x()).topLeftCorner<3, 3>() * local[p];
      displacement_->SetTuple(static_cast<vtkIdType>(p), d.data());
    }
    displacement_->Modified();
  }

 private:
  static constexpr double kRailFoot = 0.172;  // crown to foot of the drawn rail section [m]
  const results::ResultFile& file_;
  results::TrackDeformationLayout layout_;
  std::vector<double> times_;
  const std::vector<double>& output_times_;
  const RouteMap& route_;
  double rail_y_[2] = {0, 0};
  TrackLines lines_;
  vtkNew<vtkPoints> points_;
  vtkSmartPointer<vtkDoubleArray> displacement_;
};

class RailsPiece final : public ExportPiece {
 public:
  RailsPiece(double s0, double s1, double rail_distance, const RouteMap& route) : ExportPiece("rails") {
    const int n = std::max(2, static_cast<int>(std::ceil(s1 - s0)) + 1);
    TrackLines lines;
    for (int rail = 0; rail < 2; ++rail) {
      std::vector<vtkIdType> ids;
      for (int i = 0; i < n; ++i) {
        ids.push_back(static_cast<vtkIdType>(lines.developed.size()));
        lines.developed.emplace_back(s0 + (s1 - s0) * i / (n - 1), (rail == 0 ? 0.5 : -0.5) * rail_distance, 0.0);
      }
      lines.lines.push_back(std::move(ids));
      lines.component.push_back(rail);
    }
    vtkNew<vtkPoints> points;
    fillGrid(grid_, lines, route, points);
    grid_->GetPointData()->AddArray(vectorField("displacement", static_cast<vtkIdType>(lines.developed.size())));
  }
  bool moves() const override { return false; }
  void setSample(size_t) override {}
};

}  // namespace

bool ChannelColumns::has(const std::string& path) const {
  return std::any_of(file_.channels().begin(), file_.channels().end(),
                     [&path](const results::ChannelInfo& c) { return c.path == path; });
}

const std::vector<double>& ChannelColumns::column(const std::string& path) {
  auto it = columns_.find(path);
  if (it == columns_.end()) {
    file_.channel(path);  // throws for a channel the file does not have
    it = columns_.emplace(path, file_.read(path)).first;
  }
  return it->second;
}

ExportPiece::ExportPiece(std::string name)
    : name_(std::move(name)), grid_(vtkSmartPointer<vtkUnstructuredGrid>::New()) {}

PoseChannels PoseChannels::of(const std::string& body) {
  const std::string stem = "/" + body + "/";
  return {stem + "x", stem + "y", stem + "z", stem + "yaw", stem + "roll", stem + "pitch"};
}

std::unique_ptr<ExportPiece> elasticWheelsetPiece(const std::string& name, const fe::ModalBody& modal, int modes,
                                                  const PoseChannels& pose, ChannelColumns& columns,
                                                  const RouteMap& route) {
  return std::make_unique<ElasticWheelsetPiece>(name, modal, modes, pose, columns, route);
}

std::unique_ptr<ExportPiece> rigidBodyPiece(const std::string& name, vtkPolyData* surface, const PoseChannels& pose,
                                            ChannelColumns& columns, const RouteMap& route) {
  return std::make_unique<RigidBodyPiece>(name, surface, pose, columns, route);
}

std::unique_ptr<ExportPiece> elasticTrackPiece(const results::ResultFile& file, const track::ElasticTrack& track,
                                               const std::vector<double>& output_times, const RouteMap& route) {
  return std::make_unique<ElasticTrackPiece>(file, track, output_times, route);
}

std::unique_ptr<ExportPiece> railsPiece(double s0, double s1, double rail_distance, const RouteMap& route) {
  return std::make_unique<RailsPiece>(s0, s1, rail_distance, route);
}

}  // namespace railflex::scene
