// The ParaView export of a run (ui/scene/run_export.h) read back with VTK's own XML readers and held against
// what the run computed by other paths: the elastic wheelset's displacement and von Mises stress at a mesh
// node against the control point channels of that node (core/wheelrail/control_point.cpp), the elastic
// track's rail deflection under the wheel against the track model's rail channel, the collection's times
// against the run's output samples.
#include <fstream>
#include <regex>
#include <set>

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/run.h"
#include "core/engine/wheelset_reduction.h"
#include "core/mbs/rigid_body.h"
#include "core/results/result_file.h"
#include "test_support.h"
#include "ui/scene/run_export.h"

namespace fs = std::filesystem;
using namespace railflex;
using railflex::testing::scratchDir;
using railflex::testing::sourceDir;

namespace {

class NoObserver : public engine::RunObserver {};

// Runs example `name` (examples/NAME.json, copied into `dir` with the wheelset geometry it names, so that its
// relative paths resolve there) for `end_time` seconds with `edit` applied.
fs::path runExample(const std::string& name, double end_time, const fs::path& dir,
                    const std::function<void(nlohmann::json&)>& edit = {}) {
  nlohmann::json s = readJsonFile(sourceDir() / "examples" / (name + ".json"));
  s["simulation"]["end_time"] = end_time;
  if (edit) edit(s);
  for (const auto& w : s["vehicle"]["wheelsets"])
    if (w.contains("elastic") && w["elastic"].contains("geometry")) {
      const std::string geometry = w["elastic"]["geometry"];
      fs::copy_file(sourceDir() / "examples" / geometry, dir / geometry, fs::copy_options::overwrite_existing);
    }
  const fs::path scenario = dir / (name + ".json");
  std::ofstream(scenario) << s.dump(2);
  const auto model = engine::Model::load(scenario);
  NoObserver observer;
  const fs::path result = dir / (name + ".h5");
  const auto outcome = engine::runModel(*model, result, observer);
  EXPECT_EQ(outcome.status, engine::RunStatus::Completed) << outcome.message;
  return result;
}

struct Entry {
  double t = 0;
  int part = 0;
  std::string name, file;
};

std::vector<Entry> readCollection(const fs::path& pvd) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.string().c_str());
  EXPECT_EQ(parser->Parse(), 1) << pvd;
  vtkXMLDataElement* root = parser->GetRootElement();
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  std::vector<Entry> entries;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* d = collection->GetNestedElement(i);
    Entry e;
    d->GetScalarAttribute("timestep", e.t);
    d->GetScalarAttribute("part", e.part);
    e.name = d->GetAttribute("name");
    e.file = d->GetAttribute("file");
    entries.push_back(e);
  }
  return entries;
}

vtkSmartPointer<vtkUnstructuredGrid> readGrid(const fs::path& file) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0) << file;
  return reader->GetOutput();
}

const Entry& lastOf(const std::vector<Entry>& entries, const std::string& part) {
  const Entry* found = nullptr;
  for (const auto& e : entries)
    if (e.name == part) found = &e;
  EXPECT_NE(found, nullptr) << part;
  return *found;
}

Eigen::Vector3d tuple(vtkDataArray* a, vtkIdType i) {
  Eigen::Vector3d v;
  a->GetTuple(i, v.data());
  return v;
}

}  // namespace

// The elastic wheelset of elastic-wheelset.json (18 modes): at the node of the control point
// axle_mid_bottom (a rotating point: the material at its nearest node, components in the wheel's axes), the
// exported displacement turned back into the body axes equals the channels ux, uy, uz, and the exported
// von Mises stress the channel von_mises; the mesh is posed rigidly by the body channels.
TEST(RunExport, ElasticWheelsetFieldsEqualTheControlPointChannels) {
  const fs::path dir = scratchDir();
  const fs::path result = runExample("elastic-wheelset", 0.03, dir);
  const auto summary = scene::exportVtkSeries(result, dir / "vtk");
  EXPECT_TRUE(summary.warnings.empty()) << summary.warnings.front();
  const auto entries = readCollection(summary.collection);
  const results::ResultFile file(result);
  const auto times = file.read("/time");
  ASSERT_EQ(summary.times, static_cast<int>(times.size()));

  const auto model = engine::Model::load(dir / "elastic-wheelset.json");
  const fe::ModalBody modal = engine::elasticWheelsetModal(model->scenario(), 0);
  const Eigen::Vector3d point(0, 0, -0.085);  // the example's control point (body frame at the start)
  int node = 0;
  for (int k = 1; k < modal.mesh.nodeCount(); ++k)
    if ((modal.mesh.nodes[k] - point).norm() < (modal.mesh.nodes[node] - point).norm()) node = k;

  const Entry& last = lastOf(entries, "wheelset1");
  EXPECT_DOUBLE_EQ(last.t, times.back());
  const auto grid = readGrid(summary.collection.parent_path() / last.file);
  ASSERT_EQ(grid->GetNumberOfPoints(), modal.mesh.nodeCount());
  ASSERT_EQ(grid->GetNumberOfCells(), modal.mesh.elementCount());
  auto channel = [&file](const std::string& path) { return file.read(path).back(); };
  const Eigen::Matrix3d R = mbs::rotationFromAngles(
      Eigen::Vector3d(channel("/wheelset1/yaw"), channel("/wheelset1/roll"), channel("/wheelset1/pitch")));
  const Eigen::Vector3d r(channel("/wheelset1/x"), channel("/wheelset1/y"), channel("/wheelset1/z"));

  const Eigen::Vector3d u_body = R.transpose() * tuple(grid->GetPointData()->GetArray("displacement"), node);
  const Eigen::Vector3d u_channel(channel("/wheelset1/elastic/axle_mid_bottom/ux"),
                                  channel("/wheelset1/elastic/axle_mid_bottom/uy"),
                                  channel("/wheelset1/elastic/axle_mid_bottom/uz"));
  ASSERT_GT(u_channel.norm(), 1e-7);  // the axle bends under the wheel loads
  EXPECT_LT((u_body - u_channel).norm(), 1e-9 * u_channel.norm())
      << u_body.transpose() << " / " << u_channel.transpose();
  vtkDataArray* von_mises = grid->GetPointData()->GetArray("von_mises");
  ASSERT_NE(von_mises, nullptr);
  const double sigma = channel("/wheelset1/elastic/axle_mid_bottom/von_mises");
  ASSERT_GT(sigma, 1e5);
  EXPECT_NEAR(von_mises->GetTuple1(node), sigma, 1e-9 * sigma);
  // Posed rigidly: every exported point is R rho + r (a straight track: developed = world).
  double worst = 0;
  for (int k = 0; k < modal.mesh.nodeCount(); ++k) {
    Eigen::Vector3d p;
    grid->GetPoint(k, p.data());
    worst = std::max(worst, (p - (R * modal.mesh.nodes[k] + r)).norm());
  }
  EXPECT_LT(worst, 1e-12);
  double t_field = -1;
  grid->GetFieldData()->GetArray("TimeValue")->GetTuple(0, &t_field);
  EXPECT_DOUBLE_EQ(t_field, times.back());
}

// The elastic track of elastic-track.json (the deformation sampled at the output rate): the exported left
// rail's vertical displacement, interpolated along the rail polyline at the wheelset, equals the track
// model's rail channel under the contact to 2 % (linear between nodes 0.15 m apart, the beam is cubic), and
// the sleeper lines carry the sleepers' y and z + roll y.
TEST(RunExport, ElasticTrackDeflectionUnderTheWheelEqualsTheRailChannel) {
  const fs::path dir = scratchDir();
  const fs::path result = runExample("elastic-track", 0.05, dir, [](nlohmann::json& s) {
    s["track"]["model"]["elastic"]["deformation_output_rate"] = s["simulation"]["output_rate"];
  });
  const auto summary = scene::exportVtkSeries(result, dir / "vtk");
  ASSERT_EQ(summary.parts, (std::vector<std::string>{"wheelset1", "track"}));
  const auto entries = readCollection(summary.collection);
  const auto grid = readGrid(summary.collection.parent_path() / lastOf(entries, "track").file);
  const results::ResultFile file(result);
  const double x_wheel = file.read("/wheelset1/x").back();
  const double z_channel = file.read("/wheelset1/rail/left/z").back();
  ASSERT_LT(z_channel, -3e-5);  // the rail deflects under the wheel load

  auto* component = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("component"));
  ASSERT_NE(component, nullptr);
  vtkDataArray* displacement = grid->GetPointData()->GetArray("displacement");
  double z_export = 0;
  int sleepers = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    vtkIdList* ids = grid->GetCell(c)->GetPointIds();
    if (component->GetValue(c) == 2) {
      ++sleepers;
      continue;
    }
    if (component->GetValue(c) != 0) continue;
    for (vtkIdType i = 0; i + 1 < ids->GetNumberOfIds(); ++i) {
      double a[3], b[3];
      grid->GetPoint(ids->GetId(i), a);
      grid->GetPoint(ids->GetId(i + 1), b);
      if (a[0] <= x_wheel && x_wheel < b[0]) {
        const double xi = (x_wheel - a[0]) / (b[0] - a[0]);
        z_export = (1 - xi) * tuple(displacement, ids->GetId(i)).z() + xi * tuple(displacement, ids->GetId(i + 1)).z();
      }
    }
  }
  EXPECT_NEAR(z_export, z_channel, 0.02 * std::abs(z_channel)) << "at x = " << x_wheel;
  const auto layout = file.trackDeformationLayout();
  EXPECT_EQ(sleepers, static_cast<int>(layout.sleeper_x.size()));
}

// The collection lists every part at each exported time, the window and the stride as asked; the rails of
// a rigid track are written once and listed at every time; bad requests name what is wrong.
TEST(RunExport, CollectionFollowsTheWindowAndStride) {
  const fs::path dir = scratchDir();
  const fs::path result = runExample("wheelset-klingel", 0.2, dir);
  const auto times = results::ResultFile(result).read("/time");
  scene::VtkExportOptions options;
  options.from = 0.05;
  options.to = 0.15;
  options.every = 3;
  const auto summary = scene::exportVtkSeries(result, dir / "vtk", options);
  const auto window = results::sampleWindow(times, 0.05, 0.15);
  ASSERT_EQ(summary.times, static_cast<int>((window.size() + 2) / 3));
  const auto entries = readCollection(summary.collection);
  ASSERT_EQ(entries.size(), summary.parts.size() * static_cast<size_t>(summary.times));
  std::set<std::string> rails_files;
  for (size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const size_t time_index = i / summary.parts.size();
    EXPECT_DOUBLE_EQ(e.t, times[window.first + 3 * time_index]);
    EXPECT_EQ(e.name, summary.parts[static_cast<size_t>(e.part)]);
    EXPECT_TRUE(fs::exists(summary.collection.parent_path() / e.file)) << e.file;
    if (e.name == "rails") rails_files.insert(e.file);
  }
  EXPECT_EQ(rails_files.size(), 1u);

  options.every = 0;
  EXPECT_THROW(scene::exportVtkSeries(result, dir / "vtk", options), InputError);
  options.every = 1;
  options.from = 5;
  options.to = 6;
  try {
    scene::exportVtkSeries(result, dir / "vtk", options);
    FAIL() << "an empty window exported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no output sample in the window"), std::string::npos) << e.what();
  }
}

// A run whose scenario files have moved: the export says which file it missed, in which folder it looked and
// how to point it at the scenario; pointed there, it exports.
TEST(RunExport, MovedScenarioFilesAreReportedWithTheWayOut) {
  const fs::path dir = scratchDir();
  const fs::path result = runExample("elastic-wheelset", 0.01, dir);
  const fs::path moved = dir / "moved";
  fs::create_directories(moved);
  fs::rename(dir / "elastic-wheelset-geometry.json", moved / "elastic-wheelset-geometry.json");
  try {
    scene::exportVtkSeries(result, dir / "vtk");
    FAIL() << "exported without the wheelset's geometry";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--scenario"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("elastic-wheelset-geometry.json"), std::string::npos) << e.what();
  }
  scene::VtkExportOptions options;
  options.scenario = moved / "elastic-wheelset.json";  // need not exist: its folder holds the run's files
  EXPECT_EQ(scene::exportVtkSeries(result, dir / "vtk", options).times, 3);
}
