#include "ui/scene/track_structure_view.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTriangleFilter.h>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include "core/base/error.h"
#include "ui/scene/scene_look.h"
#include "ui/scene/track_geometry.h"

namespace railflex::scene {

namespace {

// Simplified UIC 60 / 60E1 rail section (y, z) [mm], crown at z = 0, counter-clockwise.
constexpr double kRailProfile[][2] = {{-75, -172}, {75, -172},  {75, -161},   {12, -147},  {8.5, -130},
                                      {8.5, -60},  {14, -51},   {36, -44},    {37, -10},   {33, -2},
                                      {22, 0},     {-22, 0},    {-33, -2},    {-37, -10},  {-36, -44},
                                      {-14, -51},  {-8.5, -60}, {-8.5, -130}, {-12, -147}, {-75, -161}};
constexpr int kRailProfilePoints = sizeof(kRailProfile) / sizeof(kRailProfile[0]);

struct Look {
  double r, g, b, specular, power;
};
constexpr Look kSteel{0.58, 0.59, 0.62, 0.55, 35};
constexpr Look kConcrete{0.76, 0.75, 0.72, 0.05, 5};
constexpr Look kPad{0.12, 0.12, 0.13, 0.1, 5};
constexpr Look kBallast{0.52, 0.49, 0.46, 0.0, 1};
constexpr Look kGround{0.58, 0.62, 0.52, 0.0, 1};

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, const Look& look, bool smooth) {
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(data);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(triangles->GetOutputPort());
  normals->SetFeatureAngle(smooth ? 40.0 : 10.0);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOff();
  normals->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(normals->GetOutput());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  auto* p = actor->GetProperty();
  p->SetColor(look.r, look.g, look.b);
  p->SetAmbient(0.14);
  p->SetDiffuse(0.85);
  p->SetSpecular(look.specular);
  p->SetSpecularPower(look.power);
  return actor;
}

// Poly data under construction: points, polygons and one scalar per point.
struct Mesh {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkDoubleArray> scalars;
  Mesh() { scalars->SetName("vertical displacement [mm]"); }
  vtkIdType add(const Eigen::Vector3d& p, double scalar) {
    scalars->InsertNextValue(scalar);
    return points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  void quad(vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d) {
    const vtkIdType ids[4] = {a, b, c, d};
    polys->InsertNextCell(4, ids);
  }
  vtkSmartPointer<vtkPolyData> data() {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetPolys(polys);
    pd->GetPointData()->SetScalars(scalars);
    return pd;
  }
};

// A box in a frame: x0..x1 along the tangent, y0..y1 lateral, z0..z1 up; flat faces (own corner points).
void addBox(Mesh& m, const Eigen::Vector3d& o, const Eigen::Vector3d& t, const Eigen::Vector3d& n,
            const Eigen::Vector3d& u, double x0, double x1, double y0, double y1, double z0, double z1, double scalar) {
  auto corner = [&](int i) {
    return Eigen::Vector3d(o + ((i & 1) ? x1 : x0) * t + ((i & 2) ? y1 : y0) * n + ((i & 4) ? z1 : z0) * u);
  };
  // Faces as corner indices, counter-clockwise seen from outside.
  constexpr int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    vtkIdType ids[4];
    for (int k = 0; k < 4; ++k) ids[k] = m.add(corner(f[k]), scalar);
    m.quad(ids[0], ids[1], ids[2], ids[3]);
  }
}

// The value of node / sleeper i, when the vector has the full section's length.
double valueAt(const std::vector<double>& v, size_t i, size_t expected) {
  return v.size() == expected && i < v.size() ? v[i] : 0.0;
}

}  // namespace

TrackStructureDeflection deflectionOf(const track::ElasticTrack& t, const Eigen::VectorXd& q) {
  TrackStructureDeflection d;
  const auto value = [&](int dof) { return dof >= 0 && dof < q.size() ? q[dof] : 0.0; };
  for (int rail = 0; rail < 2; ++rail)
    for (int i = 0; i < t.railNodes(); ++i) d.rail[rail].push_back(value(t.railDof(rail, i, track::kRailW)));
  for (int j = 0; j < t.spec().sleepers; ++j) d.sleeper.push_back(value(t.sleeperDof(j, track::kSleeperZ)));
  return d;
}

Eigen::VectorXd staticDeflection(const track::ElasticTrack& t, const std::vector<TrackWheelLoad>& loads) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(t.dofs());
  for (const auto& load : loads)
    for (int rail = 0; rail < 2; ++rail) t.addPointLoad(t.shapeAt(rail, load.x), 0.0, -load.force, 0.0, f);
  Eigen::SimplicialLDLT<track::SparseMatrix> solver(t.stiffness());
  if (solver.info() != Eigen::Success) throw NumericalError(0.0, "elastic track", "the stiffness matrix is singular");
  return solver.solve(f);
}

TrackStructureScene::TrackStructureScene() {
  applySceneLook(renderer_, {-30, 25, 40}, {20, -30, 15});
  addTitleAndCaption(renderer_, title_, caption_);

  // Diverging blue - grey - red map for the displacement; the range is set symmetric about zero.
  colours_->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const double u = i / 255.0;  // 0 = most downward
    const double a = std::abs(2 * u - 1);
    const double grey[3] = {0.80, 0.80, 0.82};
    const double low[3] = {0.10, 0.28, 0.80}, high[3] = {0.82, 0.15, 0.12};
    const double* end = u < 0.5 ? low : high;
    colours_->SetTableValue(i, grey[0] + a * (end[0] - grey[0]), grey[1] + a * (end[1] - grey[1]),
                            grey[2] + a * (end[2] - grey[2]), 1.0);
  }
  legend_->SetLookupTable(colours_);
  // The bar's own title collides with its labels in VTK 9.1; a separate text above the bar instead.
  legend_->SetTitle("");
  auto* lt = legend_title_->GetTextProperty();
  lt->SetFontFamilyToArial();
  lt->SetColor(0.08, 0.1, 0.14);
  lt->SetFontSize(13);
  lt->SetJustificationToCentered();
  legend_title_->SetInput("vertical displacement [mm]");
  legend_title_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend_title_->SetPosition(0.79, 0.2);
  legend_title_->SetVisibility(false);
  renderer_->AddActor2D(legend_title_);
  legend_->SetOrientationToHorizontal();
  legend_->SetNumberOfLabels(5);
  legend_->SetLabelFormat("%.2f");
  legend_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend_->SetPosition(0.6, 0.06);
  legend_->SetWidth(0.38);
  legend_->SetHeight(0.12);
  legend_->SetTextPositionToPrecedeScalarBar();  // labels below the bar
  legend_->SetBarRatio(0.28);
  legend_->UnconstrainedFontSizeOn();
  for (auto* p : {legend_->GetTitleTextProperty(), legend_->GetLabelTextProperty()}) {
    p->SetColor(0.08, 0.1, 0.14);
    p->SetFontFamilyToArial();
    p->ShadowOff();
    p->ItalicOff();
    p->SetFontSize(13);
  }
  legend_->GetTitleTextProperty()->BoldOff();
  legend_->SetVisibility(false);
  renderer_->AddActor2D(legend_);
}

TrackStructureScene::~TrackStructureScene() = default;

void TrackStructureScene::build(const track::ElasticTrackSpec& spec, const track::Alignment& alignment, double s_origin,
                                double rail_distance) {
  spec_ = spec;
  rail_distance_ = rail_distance;
  const int per_bay = std::max(1, static_cast<int>(std::lround(spec.sleeper_spacing / spec.element_length)));
  element_length_ = spec.sleeper_spacing / per_bay;
  // A long section is drawn in part: the geometry grows with the section, the view shows metres of it.
  const int sleepers = std::max(2, spec.sleepers);
  const int drawn = std::min(sleepers, kMaxDrawnSleepers);
  full_nodes_ = static_cast<size_t>((sleepers - 1) * per_bay + 1);
  full_sleepers_ = static_cast<size_t>(sleepers);
  nodes_ = (drawn - 1) * per_bay + 1;
  length_ = (drawn - 1) * spec.sleeper_spacing;
  auto frame = [&](double x) {
    const track::TrackPoint p = alignment.evaluate(s_origin + x);
    const Eigen::Vector3d n(-std::sin(p.heading), std::cos(p.heading), 0.0), up(0, 0, 1);
    // The cant angle rolls the track plane about the tangent (positive lifts the left rail).
    const double c = std::cos(p.cant_angle), s = std::sin(p.cant_angle);
    return Frame{Eigen::Vector3d(p.x, p.y, p.z), c * n + s * up, -s * n + c * up};
  };
  node_frames_.clear();
  for (int i = 0; i < nodes_; ++i) node_frames_.push_back(frame(i * element_length_));
  sleeper_frames_.clear();
  for (int j = 0; j < drawn; ++j) sleeper_frames_.push_back(frame(j * spec.sleeper_spacing));
  title_->SetInput(fmt::format("Elastic track: {} sleepers at {:.2f} m, {} rails, {:.1f} m from s = {:.1f} m{}",
                               spec.sleepers, spec.sleeper_spacing, spec.rail.name, length_, s_origin,
                               drawn < sleepers ? fmt::format(" (first {} sleepers drawn)", drawn) : "")
                       .c_str());
  deflection_ = {};
  scale_ = 1.0;
  rebuildGeometry();
  if (!camera_set_) resetCamera(0.5 * length_);
}

TrackStructureScene::Frame TrackStructureScene::frameAt(double x) const {
  const auto i = static_cast<size_t>(std::clamp(std::lround(x / element_length_), 0L, static_cast<long>(nodes_ - 1)));
  return node_frames_[i];
}

void TrackStructureScene::setDeflection(const TrackStructureDeflection& deflection, double scale) {
  deflection_ = deflection;
  scale_ = scale > 0 ? scale : 1.0;
  rebuildGeometry();
}

void TrackStructureScene::setCaption(const std::string& text) {
  caption_->SetInput(text.c_str());
}

void TrackStructureScene::rebuildGeometry() {
  for (auto& a : actors_) renderer_->RemoveActor(a);
  actors_.clear();
  if (nodes_ < 2) return;
  const auto n_nodes = static_cast<size_t>(nodes_);
  const auto n_sleepers = sleeper_frames_.size();
  const bool shown = !deflection_.empty();
  max_deflection_ = 0;
  for (const auto* v : {&deflection_.rail[0], &deflection_.rail[1], &deflection_.sleeper})
    for (double w : *v) max_deflection_ = std::max(max_deflection_, std::abs(w));
  peak_x_ = 0.5 * length_;
  double peak = 0;
  for (const auto& rail : deflection_.rail)
    for (size_t i = 0; i < std::min(rail.size(), n_nodes); ++i)
      if (rail.size() == full_nodes_ && std::abs(rail[i]) > peak) {
        peak = std::abs(rail[i]);
        peak_x_ = static_cast<double>(i) * element_length_;
      }
  const double k = scale_;

  // Rails: the section swept through the node frames, lowered by the drawn displacement.
  std::vector<vtkSmartPointer<vtkPolyData>> rails;
  for (int rail = 0; rail < 2; ++rail) {
    const double y_rail = rail == track::kLeftRail ? 0.5 * rail_distance_ : -0.5 * rail_distance_;
    const auto& w = deflection_.rail[static_cast<size_t>(rail)];
    Mesh m;
    for (size_t i = 0; i < n_nodes; ++i) {
      const Frame& f = node_frames_[i];
      const double wi = valueAt(w, i, full_nodes_);
      for (const auto& p : kRailProfile)
        m.add(f.origin + (y_rail + 1e-3 * p[0]) * f.lateral + (1e-3 * p[1] + k * wi) * f.up, 1e3 * wi);
    }
    const vtkIdType ring = kRailProfilePoints;
    for (size_t i = 0; i + 1 < n_nodes; ++i)
      for (vtkIdType j = 0; j < ring; ++j) {
        const vtkIdType a = static_cast<vtkIdType>(i) * ring + j, b = static_cast<vtkIdType>(i) * ring + (j + 1) % ring;
        m.quad(a, b, b + ring, a + ring);
      }
    // End caps.
    for (const size_t i : {size_t{0}, n_nodes - 1}) {
      std::vector<vtkIdType> cap(static_cast<size_t>(ring));
      for (vtkIdType j = 0; j < ring; ++j)
        cap[static_cast<size_t>(j)] = static_cast<vtkIdType>(i) * ring + (i == 0 ? ring - 1 - j : j);
      m.polys->InsertNextCell(ring, cap.data());
    }
    rails.push_back(m.data());
  }

  // Sleepers and pads.
  Mesh sleepers, pads;
  for (size_t j = 0; j < n_sleepers; ++j) {
    const Frame& f = sleeper_frames_[j];
    const size_t node_count = n_nodes;
    const size_t node =
        std::min(node_count - 1, j * static_cast<size_t>(std::lround(spec_.sleeper_spacing / element_length_)));
    const Eigen::Vector3d t = f.lateral.cross(f.up);
    const double ws = valueAt(deflection_.sleeper, j, full_sleepers_);
    addBox(sleepers, f.origin + k * ws * f.up, t, f.lateral, f.up, -kSleeperHalfWidth, kSleeperHalfWidth,
           -kSleeperHalfLength, kSleeperHalfLength, kSleeperTop - kSleeperHeight, kSleeperTop, 1e3 * ws);
    for (int rail = 0; rail < 2; ++rail) {
      const double y = rail == track::kLeftRail ? 0.5 * rail_distance_ : -0.5 * rail_distance_;
      const double wr = valueAt(deflection_.rail[static_cast<size_t>(rail)], node, full_nodes_);
      // The pad spans from the sleeper top to the rail foot, both displaced.
      const double bottom = kSleeperTop + k * ws, top = -kRailHeight + k * wr;
      addBox(pads, f.origin, t, f.lateral, f.up, -0.09, 0.09, y - 0.095, y + 0.095, bottom - 0.002,
             std::max(top, bottom + 0.002), 0.0);
    }
  }

  const double range = std::max(1e3 * max_deflection_, 1e-6);
  colours_->SetTableRange(-range, range);
  auto colour = [&](vtkActor* actor) {
    if (!shown) return;
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    mapper->ScalarVisibilityOn();
    mapper->SetLookupTable(colours_);
    mapper->SetScalarModeToUsePointData();
    mapper->UseLookupTableScalarRangeOn();
  };
  for (auto& r : rails) {
    actors_.push_back(makeActor(r, kSteel, true));
    colour(actors_.back());
  }
  actors_.push_back(makeActor(sleepers.data(), kConcrete, false));
  colour(actors_.back());
  actors_.push_back(makeActor(pads.data(), kPad, false));

  // Ballast bed (trapezoid swept along the section, 2 m longer at both ends) and the ground.
  Mesh ballast;
  const double bed[4][2] = {{-2.45, kBallastBottom}, {-1.65, kBallastTop}, {1.65, kBallastTop}, {2.45, kBallastBottom}};
  const int steps = std::max(2, static_cast<int>(std::ceil(length_ / 1.0)));
  for (int i = 0; i <= steps; ++i) {
    const Frame f = frameAt(length_ * i / steps);
    const Eigen::Vector3d t = f.lateral.cross(f.up);
    const double extra = i == 0 ? -2.0 : i == steps ? 2.0 : 0.0;
    for (const auto& p : bed) ballast.add(f.origin + extra * t + p[0] * f.lateral + p[1] * f.up, 0.0);
  }
  for (int i = 0; i < steps; ++i)
    for (int j = 0; j < 3; ++j) {
      const vtkIdType a = i * 4 + j;
      ballast.quad(a, a + 4, a + 5, a + 1);
    }
  actors_.push_back(makeActor(ballast.data(), kBallast, false));
  Mesh ground;
  const Frame mid = frameAt(0.5 * length_);
  const Eigen::Vector3d gt = mid.lateral.cross(Eigen::Vector3d(0, 0, 1)).normalized();
  const Eigen::Vector3d gn = Eigen::Vector3d(0, 0, 1).cross(gt);
  const double half = 0.5 * length_ + 60.0;
  const Eigen::Vector3d c = mid.origin + Eigen::Vector3d(0, 0, kBallastBottom - 0.01);
  const vtkIdType g0 = ground.add(c - half * gt - half * gn, 0), g1 = ground.add(c + half * gt - half * gn, 0);
  const vtkIdType g2 = ground.add(c + half * gt + half * gn, 0), g3 = ground.add(c - half * gt + half * gn, 0);
  ground.quad(g0, g1, g2, g3);
  actors_.push_back(makeActor(ground.data(), kGround, false));
  for (auto& a : actors_) renderer_->AddActor(a);
  legend_->SetVisibility(shown);
  legend_title_->SetVisibility(shown);
}

void TrackStructureScene::resetCamera(double x_focus) {
  if (node_frames_.empty()) return;
  const Frame f = frameAt(std::clamp(x_focus, 0.0, length_));
  const Eigen::Vector3d t = f.lateral.cross(f.up);
  const Eigen::Vector3d focal = f.origin + Eigen::Vector3d(0, 0, -0.15);
  const Eigen::Vector3d eye = focal - 7.5 * t + 5.0 * f.lateral + Eigen::Vector3d(0, 0, 3.2);
  auto* camera = renderer_->GetActiveCamera();
  camera->SetViewAngle(30.0);
  camera->SetViewUp(0, 0, 1);
  camera->SetFocalPoint(focal.x(), focal.y(), focal.z());
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetClippingRange(0.05, 500.0);
  camera_set_ = true;
}

void TrackStructureScene::followPosition(double x) {
  if (node_frames_.empty()) return;
  const Frame f = frameAt(std::clamp(x, 0.0, length_));
  const Eigen::Vector3d target = f.origin + Eigen::Vector3d(0, 0, -0.15);
  auto* camera = renderer_->GetActiveCamera();
  double p[3], c[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(c);
  const Eigen::Vector3d shift = target - Eigen::Vector3d(c[0], c[1], c[2]);
  camera->SetFocalPoint(target.x(), target.y(), target.z());
  camera->SetPosition(p[0] + shift.x(), p[1] + shift.y(), p[2] + shift.z());
  camera->SetClippingRange(0.05, 500.0);
}

}  // namespace railflex::scene
