#include "ui/scene/profile_scene.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include "core/contact/kik_piotrowski.h"
#include "ui/scene/snapshot.h"

namespace railflex::scene {

namespace {

using Rgb = std::array<double, 3>;
constexpr Rgb kRailFill{0.66, 0.67, 0.69}, kRailLine{0.25, 0.26, 0.28};
constexpr Rgb kWheelFill{0.60, 0.68, 0.78}, kWheelLine{0.12, 0.19, 0.30};
constexpr Rgb kText{0.13, 0.14, 0.17}, kNormal{0.75, 0.10, 0.10};
constexpr double kFlangeAngle = 0.785398163397448;  // 45 degrees: steeper contacts are called flange contacts

struct Yz {
  double y, z;
};

// Depths along the view direction (+x, camera at x = -1): later layers are drawn in front.
constexpr double kDepthRail = 0.0, kDepthWheel = -0.001, kDepthLines = -0.002, kDepthPatch = -0.003;

void styleText(vtkTextProperty* p, int size, bool bold = false) {
  p->SetFontFamilyToArial();
  p->SetFontSize(size);
  p->SetBold(bold);
  p->SetColor(kText[0], kText[1], kText[2]);
}

// Quads between top[i] and bottom[i] (a profile filled down or up to a line).
vtkSmartPointer<vtkActor> fillBetween(const std::vector<Yz>& top, const std::vector<Yz>& bottom, double depth,
                                      const Rgb& colour) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  for (size_t i = 0; i < top.size(); ++i) {
    pts->InsertNextPoint(depth, top[i].y, top[i].z);
    pts->InsertNextPoint(depth, bottom[i].y, bottom[i].z);
  }
  for (vtkIdType i = 0; i + 1 < static_cast<vtkIdType>(top.size()); ++i) {
    const vtkIdType quad[4] = {2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2};
    cells->InsertNextCell(4, quad);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(cells);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkActor> polyline(const std::vector<Yz>& line, double depth, const Rgb& colour, double width,
                                   vtkColorTransferFunction* colours = nullptr,
                                   const std::vector<double>* scalars = nullptr) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
  for (const auto& p : line) cells->InsertCellPoint(pts->InsertNextPoint(depth, p.y, p.z));
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(cells);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  if (colours && scalars) {
    vtkNew<vtkDoubleArray> values;
    for (double v : *scalars) values->InsertNextValue(v);
    poly->GetPointData()->SetScalars(values);
    mapper->SetLookupTable(colours);
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkActor> disc(double y, double z, double radius, const Rgb& colour,
                               double depth = kDepthPatch - 0.0005) {
  vtkNew<vtkRegularPolygonSource> source;
  source->SetNumberOfSides(24);
  source->SetRadius(radius);
  source->SetCenter(depth, y, z);
  source->SetNormal(1, 0, 0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->LightingOff();
  return actor;
}

// A text at a world position.
vtkSmartPointer<vtkTextActor> worldText(const std::string& text, double x, double y, double z, int size,
                                        bool centred = false) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  styleText(actor->GetTextProperty(), size);
  if (centred) actor->GetTextProperty()->SetJustificationToCentered();
  actor->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  actor->GetPositionCoordinate()->SetValue(x, y, z);
  return actor;
}

// A round upper end for the colour bar: 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8 times a power of ten.
double niceCeiling(double v) {
  if (!(v > 0)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
    if (m * decade >= v * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

void setBackground(vtkRenderer* r, bool plan) {
  r->GradientBackgroundOn();
  if (plan) {
    r->SetBackground(0.955, 0.96, 0.97);
    r->SetBackground2(0.985, 0.988, 0.992);
  } else {
    r->SetBackground(0.86, 0.89, 0.93);
    r->SetBackground2(0.985, 0.99, 1.0);
  }
}

}  // namespace

std::vector<ScenePatch> scenePatches(const contact::WheelsetResult& result) {
  std::vector<ScenePatch> out;
  for (int side : {+1, -1}) {
    const contact::WheelResult& w = side > 0 ? result.left : result.right;
    for (int i = 0; i < w.count; ++i) out.push_back({side, i, &w.patches[static_cast<size_t>(i)]});
  }
  return out;
}

std::string patchLabel(const ScenePatch& p) {
  const bool flange = std::abs(p.patch->contact_angle) > kFlangeAngle;
  return fmt::format("{}{} {}", p.side > 0 ? 'L' : 'R', p.index + 1, flange ? "flange" : "tread");
}

namespace {

// A line along one edge of a viewport (normalized viewport coordinates), separating the panes.
vtkSmartPointer<vtkActor2D> edgeLine(double x0, double y0, double x1, double y1) {
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(x0, y0, 0);
  pts->InsertNextPoint(x1, y1, 0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType line[2] = {0, 1};
  cells->InsertNextCell(2, line);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(cells);
  vtkNew<vtkCoordinate> normalized;
  normalized->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(poly);
  mapper->SetTransformCoordinate(normalized);
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.45, 0.48, 0.53);
  actor->GetProperty()->SetLineWidth(2.0f);
  return actor;
}

}  // namespace

struct ProfileScene::Pane {
  int side = +1;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTextActor> title;
  vtkSmartPointer<vtkActor2D> edge;
  double focal_y = 0, focal_z = 0;
};

ProfileScene::ProfileScene() {
  for (int side : {+1, -1}) {
    auto* pane = new Pane;
    pane->side = side;
    // Seen in the direction of travel, the left rail is on the left of the picture.
    pane->renderer->SetViewport(side > 0 ? 0.0 : 0.5, 0.36, side > 0 ? 0.5 : 1.0, 1.0);
    setBackground(pane->renderer, false);
    pane->title->SetInput(side > 0 ? "Left wheel / rail" : "Right wheel / rail");
    styleText(pane->title->GetTextProperty(), 14, true);
    pane->title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    pane->title->GetPositionCoordinate()->SetValue(0.025, 0.9);
    vtkCamera* cam = pane->renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetViewUp(0, 0, 1);
    // Inner edge (toward the other pane) and the bottom edge above the patch plan.
    pane->edge = side > 0 ? edgeLine(0.999, 0.0, 0.999, 1.0) : edgeLine(0.001, 0.0, 0.001, 1.0);
    panes_.push_back(pane);
  }
  plan_->SetViewport(0.0, 0.0, 1.0, 0.36);
  plan_edge_ = edgeLine(0.0, 0.997, 1.0, 0.997);
  setBackground(plan_, true);
  plan_->GetActiveCamera()->ParallelProjectionOn();
  plan_title_->SetInput("Contact patches: normal pressure (plan view, rolling direction up)");
  styleText(plan_title_->GetTextProperty(), 13, true);
  plan_title_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  plan_title_->GetPositionCoordinate()->SetValue(0.012, 0.86);
  message_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  message_->GetPositionCoordinate()->SetValue(0.5, 0.45);
  styleText(message_->GetTextProperty(), 14);
  message_->GetTextProperty()->SetJustificationToCentered();
  message_->GetTextProperty()->SetColor(0.55, 0.12, 0.10);
  message_->SetVisibility(false);
  scale_bar_->GetProperty()->SetColor(kText[0], kText[1], kText[2]);
  scale_bar_->GetProperty()->SetLineWidth(3.0f);
  scale_bar_->GetProperty()->LightingOff();
  styleText(scale_text_->GetTextProperty(), 11);
  scale_text_->GetTextProperty()->SetJustificationToCentered();
  scale_text_->GetPositionCoordinate()->SetCoordinateSystemToWorld();

  // Viridis (perceptually uniform; readable in grey): 0 .. pressure range, in MPa.
  const std::array<std::array<double, 4>, 6> viridis{{{0.0, 0.267, 0.005, 0.329},
                                                      {0.2, 0.253, 0.265, 0.530},
                                                      {0.4, 0.164, 0.471, 0.558},
                                                      {0.6, 0.135, 0.659, 0.518},
                                                      {0.8, 0.478, 0.821, 0.318},
                                                      {1.0, 0.993, 0.906, 0.144}}};
  for (const auto& c : viridis) pressure_colours_->AddRGBPoint(c[0], c[1], c[2], c[3]);
  colour_bar_->SetLookupTable(pressure_colours_);
  colour_bar_->SetTitle("p [MPa]");
  colour_bar_->SetNumberOfLabels(5);
  colour_bar_->SetLabelFormat("%.0f");
  colour_bar_->SetOrientationToVertical();
  colour_bar_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  colour_bar_->GetPositionCoordinate()->SetValue(0.915, 0.08);
  colour_bar_->SetWidth(0.07);
  colour_bar_->SetHeight(0.84);
  colour_bar_->SetBarRatio(0.28);
  colour_bar_->UnconstrainedFontSizeOn();
  styleText(colour_bar_->GetTitleTextProperty(), 12, true);
  styleText(colour_bar_->GetLabelTextProperty(), 11);
  colour_bar_->GetLabelTextProperty()->ItalicOff();
  colour_bar_->GetTitleTextProperty()->ItalicOff();
  colour_bar_->GetLabelTextProperty()->ShadowOff();
  colour_bar_->GetTitleTextProperty()->ShadowOff();
}

ProfileScene::~ProfileScene() {
  for (auto* p : panes_) delete p;
}

void ProfileScene::addTo(vtkRenderWindow* window) {
  for (auto* p : panes_) window->AddRenderer(p->renderer);
  window->AddRenderer(plan_);
}

void ProfileScene::removeFrom(vtkRenderWindow* window) {
  for (auto* p : panes_) window->RemoveRenderer(p->renderer);
  window->RemoveRenderer(plan_);
}

void ProfileScene::setMessage(const std::string& text) {
  message_->SetInput(text.c_str());
  message_->SetVisibility(!text.empty());
}

void ProfileScene::resetCameras() {
  for (auto* pane : panes_) {
    vtkCamera* cam = pane->renderer->GetActiveCamera();
    cam->SetFocalPoint(0, pane->focal_y, pane->focal_z);
    cam->SetPosition(-1, pane->focal_y, pane->focal_z);
    cam->SetViewUp(0, 0, 1);
    cam->SetParallelScale(0.048);
    cam->SetClippingRange(0.5, 1.5);
  }
}

void ProfileScene::update(const contact::WheelsetContact& pair, double nominal_radius,
                          const contact::WheelsetResult& result) {
  double pmax = 0;
  for (const auto& p : scenePatches(result)) pmax = std::max(pmax, p.patch->normal.p_max);
  pressure_range_ = niceCeiling(std::max(pmax, 5e8));
  pressure_colours_->RemoveAllPoints();
  const std::array<std::array<double, 4>, 6> viridis{{{0.0, 0.267, 0.005, 0.329},
                                                      {0.2, 0.253, 0.265, 0.530},
                                                      {0.4, 0.164, 0.471, 0.558},
                                                      {0.6, 0.135, 0.659, 0.518},
                                                      {0.8, 0.478, 0.821, 0.318},
                                                      {1.0, 0.993, 0.906, 0.144}}};
  for (const auto& c : viridis) pressure_colours_->AddRGBPoint(c[0] * pressure_range_ * 1e-6, c[1], c[2], c[3]);
  for (auto* pane : panes_) buildPane(*pane, pair, nominal_radius, result);
  if (!cameras_placed_) {  // first picture, or the rail heads moved
    resetCameras();
    cameras_placed_ = true;
  }
  buildPatchPlan(result);
}

void ProfileScene::buildPane(Pane& pane, const contact::WheelsetContact& pair, double r0,
                             const contact::WheelsetResult& r) {
  vtkRenderer* ren = pane.renderer;
  ren->RemoveAllViewProps();
  const double sigma = pane.side;

  // Rail: the (inclined) profile of the pair, top at Z = 0, mirrored for the right side.
  const auto& rail = pair.railProfile();
  double top = -1e9, bottom = 1e9, y_top = 0;
  for (const auto& p : rail.points()) {
    if (p.z > top) {
      top = p.z;
      y_top = p.y;
    }
    bottom = std::min(bottom, p.z);
  }
  std::vector<Yz> rail_line, rail_base;
  for (const auto& p : rail.points()) {
    rail_line.push_back({sigma * (pair.railLateralOffset() + p.y), p.z - top});
    rail_base.push_back({rail_line.back().y, bottom - top - 0.004});
  }
  ren->AddActor(fillBetween(rail_line, rail_base, kDepthRail, kRailFill));
  ren->AddActor(polyline(rail_line, kDepthLines, kRailLine, 1.6));
  // Centre on the rail head, moved 6 mm toward the gauge side so that the flange is in view.
  const double focal_y = sigma * (pair.railLateralOffset() + y_top - 0.006), focal_z = 0.002;
  // A new track or rail moves the rail head: fit again (an edit that leaves it in place keeps the user's zoom).
  if (std::abs(focal_y - pane.focal_y) > 1e-3 || std::abs(focal_z - pane.focal_z) > 1e-3) cameras_placed_ = false;
  pane.focal_y = focal_y;
  pane.focal_z = focal_z;

  // Wheel: profile points on circles of radius r0 - z about the axle, turned by the roll of the pose.
  const auto& wheel = pair.wheelProfile();
  double z_max = -1e9;
  for (const auto& p : wheel.points()) z_max = std::max(z_max, p.z);
  const double c = std::cos(r.pose.roll), s = std::sin(r.pose.roll);
  const double cy = r.pose.y, cz = r0 + r.pose.z;
  auto toTrack = [&](double axial, double vertical) {
    return Yz{cy + c * axial - s * vertical, cz + s * axial + c * vertical};
  };
  std::vector<Yz> wheel_line, wheel_top;
  for (const auto& p : wheel.points()) {
    const double axial = sigma * (pair.tapingLineY() + p.y);
    wheel_line.push_back(toTrack(axial, -r0 + p.z));
    wheel_top.push_back(toTrack(axial, -r0 + z_max + 0.034));
  }
  ren->AddActor(fillBetween(wheel_top, wheel_line, kDepthWheel, kWheelFill));
  ren->AddActor(polyline(wheel_line, kDepthLines, kWheelLine, 1.6));
  const auto& marked = highlight_wheel_ ? wheel_line : rail_line;
  if (pane.side > 0 && highlight_index_ >= 0 && highlight_index_ < static_cast<int>(marked.size())) {
    const Yz& q = marked[static_cast<size_t>(highlight_index_)];
    ren->AddActor(disc(q.y, q.z, 0.0011, {0.10, 0.10, 0.10}, kDepthPatch - 0.001));
    ren->AddActor(disc(q.y, q.z, 0.0008, {1.0, 0.60, 0.05}, kDepthPatch - 0.0015));
  }

  // Patches: band along the contact plane over the patch width, coloured by the strip peak pressure;
  // contact point, normal (into the wheel) and label.
  const contact::WheelResult& w = pane.side > 0 ? r.left : r.right;
  for (int i = 0; i < w.count; ++i) {
    const auto& p = w.patches[static_cast<size_t>(i)];
    const auto& strips = p.normal.strips;
    std::vector<Yz> band;
    std::vector<double> pressure;
    for (int j = 0; j < strips.count; ++j) {
      const Eigen::Vector3d q = p.p_track + strips.s[static_cast<size_t>(j)] * p.ty_track;
      band.push_back({q.y(), q.z()});
      pressure.push_back(strips.p_peak[static_cast<size_t>(j)] * 1e-6);
    }
    if (band.size() >= 2) ren->AddActor(polyline(band, kDepthPatch, kText, 7.0, pressure_colours_, &pressure));
    const Eigen::Vector3d tip = p.p_track + 0.010 * p.n_track;
    ren->AddActor(polyline({{p.p_track.y(), p.p_track.z()}, {tip.y(), tip.z()}}, kDepthPatch, kNormal, 2.0));
    ren->AddActor(disc(p.p_track.y(), p.p_track.z(), 0.0007, kNormal));
    const Eigen::Vector3d at = p.p_track + (0.0125 + 0.006 * i) * p.n_track;  // staggered: patches lie close
    ren->AddActor(
        worldText(fmt::format("{}{}  {:.1f} kN", pane.side > 0 ? 'L' : 'R', i + 1, p.normal.normal_force * 1e-3),
                  kDepthPatch, at.y(), at.z(), 12, true));
  }
  if (w.count == 0) ren->AddActor(worldText("no contact", kDepthPatch, pane.focal_y, 0.012, 13, true));
  ren->AddActor(pane.title);
  ren->AddActor(pane.edge);
}

void ProfileScene::buildPatchPlan(const contact::WheelsetResult& r) {
  plan_->RemoveAllViewProps();
  plan_actors_.clear();
  plan_labels_.clear();
  const auto patches = scenePatches(r);
  drawn_patches_ = 0;
  double offset = 0, x_extent = 1.0;  // [mm]
  for (const auto& sp : patches) {
    const auto& n = sp.patch->normal;
    const auto& st = n.strips;
    if (st.count == 0) continue;
    // Lateral in-plane coordinate drawn so that screen right is track -Y, as in the panes above.
    const double flip = sp.patch->ty_track.y() > 0 ? -1.0 : 1.0;
    double s_lo = 1e9, s_hi = -1e9;
    for (int j = 0; j < st.count; ++j) {
      const double a = flip * st.s[static_cast<size_t>(j)] * 1e3, h = 0.5 * st.ds[static_cast<size_t>(j)] * 1e3;
      s_lo = std::min(s_lo, a - h);
      s_hi = std::max(s_hi, a + h);
    }
    const double shift = -0.5 * (s_lo + s_hi);  // centred on its own origin; fitPlanCamera places it
    constexpr int kRows = 32;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkDoubleArray> pressure;
    pressure->SetName("p [MPa]");
    double x_hi = 0;
    for (int j = 0; j < st.count; ++j) {
      const auto J = static_cast<size_t>(j);
      const double L = st.half_length[J] * 1e3, xc = st.x_c[J] * 1e3;
      if (!(L > 0) || !(st.p_peak[J] > 0)) continue;
      x_hi = std::max({x_hi, std::abs(xc + L), std::abs(xc - L)});
      const double a = flip * st.s[J] * 1e3 + shift, h = 0.5 * st.ds[J] * 1e3;
      for (int k = 0; k < kRows; ++k) {
        const double x0 = xc - L + 2 * L * k / kRows, x1 = xc - L + 2 * L * (k + 1) / kRows;
        const double xm = 0.5 * (x0 + x1) - xc;
        const vtkIdType base = pts->GetNumberOfPoints();
        pts->InsertNextPoint(a - h, x0, 0);
        pts->InsertNextPoint(a + h, x0, 0);
        pts->InsertNextPoint(a + h, x1, 0);
        pts->InsertNextPoint(a - h, x1, 0);
        const vtkIdType quad[4] = {base, base + 1, base + 2, base + 3};
        cells->InsertNextCell(4, quad);
        pressure->InsertNextValue(st.p_peak[J] * std::sqrt(std::max(0.0, 1 - (xm / L) * (xm / L))) * 1e-6);
      }
    }
    if (cells->GetNumberOfCells() == 0) continue;
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetPolys(cells);
    poly->GetCellData()->SetScalars(pressure);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetLookupTable(pressure_colours_);
    mapper->UseLookupTableScalarRangeOn();
    mapper->SetScalarModeToUseCellData();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    plan_->AddActor(actor);
    plan_actors_.push_back(actor);
    const double centre = 0.0;
    auto label = worldText(
        fmt::format("{}\n{:.1f} kN   {:.0f} MPa\n{:.0f} mm\xc2\xb2   {:.1f}\xc2\xb0", patchLabel(sp),
                    n.normal_force * 1e-3, n.p_max * 1e-6, n.area * 1e6, sp.patch->contact_angle * 180 / M_PI),
        centre, 0, 0.1, 11, true);
    label->GetTextProperty()->SetVerticalJustificationToTop();
    plan_labels_.push_back(label);
    x_extent = std::max(x_extent, x_hi);
    offset = std::max(offset, s_hi - s_lo);  // widest patch
    ++drawn_patches_;
  }
  // Labels under the patches; camera fitted to patches and labels, leaving the right for the colour bar.
  for (auto& l : plan_labels_) {
    plan_->AddActor(l);
  }
  plan_width_ = std::max(offset, 1.0);
  plan_extent_ = x_extent;
  fitPlanCamera();
  plan_->AddActor(plan_title_);
  plan_->AddActor(plan_edge_);
  if (drawn_patches_ > 0) {
    plan_->AddActor(scale_bar_);
    plan_->AddActor(scale_text_);
  }
  plan_->AddActor(colour_bar_);
  if (drawn_patches_ == 0 && !message_->GetVisibility()) plan_->AddActor(worldText("no contact", 0, 0, 0.1, 14, true));
  plan_->AddActor(message_);
}

void ProfileScene::setViewAspect(double width_over_height) {
  if (width_over_height > 0 && std::isfinite(width_over_height)) view_aspect_ = width_over_height;
  fitPlanCamera();
}

void ProfileScene::fitPlanCamera() {
  // The plan's viewport is the full width and 36 % of the height. Each patch gets an equal slot of the left
  // 86 % (the colour bar takes the rest), its centre line at 62 % of the height (title above, labels below);
  // all at one scale, so that the patch sizes compare.
  const double aspect = view_aspect_ / 0.36;
  const int n = std::max(1, static_cast<int>(plan_actors_.size()));
  constexpr double kUsable = 0.86, kCentreLine = 0.62;
  // Half height of the view [mm]: the tallest patch in 50 % of the height, the widest in 70 % of a slot.
  const double scale = std::max(plan_extent_ / 0.25, plan_width_ / (0.70 * kUsable * 2 * aspect / n));
  const double world_width = 2 * scale * aspect, left = -0.5 * world_width;
  for (size_t k = 0; k < plan_actors_.size(); ++k) {
    const double x = left + world_width * kUsable * (k + 0.5) / n;
    plan_actors_[k]->SetPosition(x, 0, 0);
    auto* text = static_cast<vtkTextActor*>(plan_labels_[k].Get());
    text->GetPositionCoordinate()->SetValue(x, -plan_extent_ - 0.06 * scale, 0.1);
  }
  const double cy = scale * (2 * kCentreLine - 1);  // world y = 0 sits at kCentreLine of the height
  // Scale bar in the lower right of the patch area: a round length near 8 % of the view's width.
  double bar = 1;
  for (double b : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
    if (b <= 0.08 * world_width) bar = b;
  const double bar_right = left + world_width * (kUsable - 0.02), bar_y = -cy - 0.80 * scale;
  vtkNew<vtkPoints> bar_points;
  bar_points->InsertNextPoint(bar_right - bar, bar_y, 0.2);
  bar_points->InsertNextPoint(bar_right, bar_y, 0.2);
  vtkNew<vtkCellArray> bar_line;
  const vtkIdType ids[2] = {0, 1};
  bar_line->InsertNextCell(2, ids);
  vtkNew<vtkPolyData> bar_poly;
  bar_poly->SetPoints(bar_points);
  bar_poly->SetLines(bar_line);
  vtkNew<vtkPolyDataMapper> bar_mapper;
  bar_mapper->SetInputData(bar_poly);
  scale_bar_->SetMapper(bar_mapper);
  scale_text_->SetInput(fmt::format("{:g} mm", bar).c_str());
  scale_text_->GetPositionCoordinate()->SetValue(bar_right - 0.5 * bar, bar_y + 0.04 * scale, 0.2);
  vtkCamera* cam = plan_->GetActiveCamera();
  cam->SetFocalPoint(0, -cy, 0);
  cam->SetPosition(0, -cy, 100);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(scale);
  cam->SetClippingRange(50, 150);
}

vtkSmartPointer<vtkImageData> ProfileScene::renderImage(int width, int height) {
  requireDisplay();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  setViewAspect(static_cast<double>(width) / height);
  addTo(window);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  removeFrom(window);
  return image;
}

}  // namespace railflex::scene
