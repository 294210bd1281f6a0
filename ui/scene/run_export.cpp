#include "ui/scene/run_export.h"

#include <algorithm>
#include <memory>

#include <fmt/format.h>
#include <vtkAppendPolyData.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/base/error.h"
#include "core/base/json_file.h"
#include "core/engine/model.h"
#include "core/engine/wheelset_reduction.h"
#include "core/results/result_file.h"
#include "ui/scene/export_pieces.h"
#include "ui/scene/run_model.h"
#include "ui/scene/visual_mesh.h"
#include "ui/scene/wheelset_geometry.h"

namespace railflex::scene {
namespace {

namespace fs = std::filesystem;

vtkSmartPointer<vtkPolyData> triangles(vtkAlgorithmOutput* port) {
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(port);
  tri->Update();
  return tri->GetOutput();
}

// A rigid wheelset as the 3D view draws it: both wheels and the axle.
vtkSmartPointer<vtkPolyData> rigidWheelsetSurface(const model::WheelsetSpec& spec) {
  const double half = 0.5 * spec.contact_distance;
  vtkNew<vtkAppendPolyData> parts;
  parts->AddInputData(wheelSurface(spec.radius, spec.conicity, half, true));
  parts->AddInputData(wheelSurface(spec.radius, spec.conicity, half, false));
  parts->AddInputData(axleSurface(2.0 * half + 0.36));
  return triangles(parts->GetOutputPort());
}

vtkSmartPointer<vtkPolyData> bodySurface(const model::BodySpec& spec, const fs::path& scenario_file,
                                         std::vector<std::string>& warnings) {
  if (!spec.visual.empty()) {
    fs::path file = spec.visual;
    if (file.is_relative()) file = scenario_file.parent_path() / file;
    try {
      return readVisualMesh(file);
    } catch (const InputError& e) {
      warnings.push_back(fmt::format("body {}: {} (exported as its box)", spec.name, e.what()));
    }
  }
  vtkNew<vtkCubeSource> box;
  box->SetXLength(spec.box.x());
  box->SetYLength(spec.box.y());
  box->SetZLength(spec.box.z());
  return triangles(box->GetOutputPort());
}

int modalChannelCount(const ChannelColumns& columns, const std::string& wheelset) {
  int n = 0;
  while (columns.has(fmt::format("/{}/elastic/modes/w{}", wheelset, n + 1))) ++n;
  return n;
}

std::vector<std::unique_ptr<ExportPiece>> makePieces(const fs::path& result, const results::ResultFile& file,
                                                     const engine::Model& model, const std::vector<double>& times,
                                                     const results::SampleWindow& window, ChannelColumns& columns,
                                                     const RouteMap& route, std::vector<std::string>& warnings) {
  const model::Scenario& s = model.scenario();
  std::vector<std::unique_ptr<ExportPiece>> pieces;
  double s_min = 0, s_max = 0;
  for (size_t i = 0; i < s.wheelsets.size(); ++i) {
    const auto& spec = s.wheelsets[i];
    PoseChannels pose = PoseChannels::of(spec.name);
    const auto& x = columns.column(pose.x);
    const auto [lo, hi] =
        std::minmax_element(x.begin() + static_cast<long>(window.first), x.begin() + static_cast<long>(window.last));
    s_min = i == 0 ? *lo : std::min(s_min, *lo);
    s_max = i == 0 ? *hi : std::max(s_max, *hi);
    if (spec.type != "elastic") {
      pieces.push_back(rigidBodyPiece(spec.name, rigidWheelsetSurface(spec), pose, columns, route));
      continue;
    }
    const fe::ModalBody modal = engine::elasticWheelsetModal(s, i);
    const int modes = modalChannelCount(columns, spec.name);
    if (modes > modal.H.cols())
      throw InputError(result.string(), fmt::format("/{}/elastic/modes", spec.name),
                       fmt::format("the run has {} modal coordinates, the wheelset's modal file only {} modes: it is "
                                   "not the file the run used",
                                   modes, modal.H.cols()));
    if (spec.elastic.approach == "euler") {
      // The mesh stands at the frame's angle, not at the wheel's (channel pitch).
      const std::string frame_pitch = fmt::format("/{}/elastic/frame_pitch", spec.name);
      if (columns.has(frame_pitch))
        pose.pitch = frame_pitch;
      else
        warnings.push_back(
            fmt::format("wheelset {}: the file has no {} (older files): its Euler mesh is "
                        "drawn at the wheel's angle",
                        spec.name, frame_pitch));
    }
    pieces.push_back(elasticWheelsetPiece(spec.name, modal, modes, pose, columns, route));
  }
  for (const auto& body : s.bodies)
    pieces.push_back(
        rigidBodyPiece(body.name, bodySurface(body, s.file, warnings), PoseChannels::of(body.name), columns, route));

  const auto& setup = model.system().track();
  if (setup.elastic && file.hasTrackDeformation() && file.trackDeformationSamples() > 0) {
    pieces.push_back(elasticTrackPiece(file, *setup.elastic, times, route));
  } else {
    if (setup.elastic)
      warnings.push_back(
          "the run wrote no track deformation (deformation_output_rate 0, or it stopped before the first "
          "sample): the rails are exported undeformed");
    // Where the 3D view draws them: under the contact points of the first wheelset.
    const double rail_distance = setup.elastic         ? 2.0 * setup.elastic->railY(0)
                                 : s.wheelsets.empty() ? 1.5
                                                       : s.wheelsets.front().contact_distance;
    pieces.push_back(railsPiece(s_min - 10.0, s_max + 10.0, rail_distance, route));
  }
  return pieces;
}

void writeGrid(vtkUnstructuredGrid* grid, double t, const fs::path& file) {
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(t);
  grid->GetFieldData()->AddArray(time);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(file.string().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1)
    throw SystemError(fmt::format("{}: cannot write (disk full or no permission?)", file.string()));
}

std::string collectionText(const std::vector<std::string>& entries) {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<Collection>\n";
  for (const auto& e : entries) text += e;
  return text + "</Collection>\n</VTKFile>\n";
}

}  // namespace

VtkExportSummary exportVtkSeries(const fs::path& result, const fs::path& folder, const VtkExportOptions& options) {
  if (options.every < 1)
    throw InputError(result.string(), "--every", fmt::format("expected a whole number >= 1, got {}", options.every));
  const results::ResultFile file(result);
  const std::vector<double> times = file.read("/time");
  const results::SampleWindow window = results::sampleWindow(times, options.from, options.to);
  if (window.size() == 0)
    throw InputError(result.string(), "/time",
                     times.empty()
                         ? std::string("the run wrote no output sample")
                         : fmt::format("no output sample in the window [{}, {}] s (the run has {} from {} to {} s)",
                                       options.from, options.to, times.size(), times.front(), times.back()));
  const results::RunInfo info = file.runInfo();
  const fs::path scenario_file = runScenarioFile(result, info, options.scenario);
  const auto model = runModel(result, info, scenario_file);

  VtkExportSummary summary;
  const RouteMap route(model->system().track().route);
  ChannelColumns columns(file);
  const auto pieces = makePieces(result, file, *model, times, window, columns, route, summary.warnings);

  const std::string stem = result.stem().string();
  const fs::path data = folder / stem;
  fs::create_directories(data);
  summary.collection = folder / (stem + ".pvd");
  for (const auto& p : pieces) summary.parts.push_back(p->name());
  // Part names name the files: a body called "track" must not share the track's.
  for (size_t p = 0; p < pieces.size(); ++p)
    if (std::count(summary.parts.begin(), summary.parts.begin() + static_cast<long>(p), summary.parts[p]) > 0)
      summary.parts[p] += fmt::format("_{}", p);

  std::vector<std::string> entries;
  std::vector<std::string> written(pieces.size());  // the file of a piece that does not move
  const int total =
      static_cast<int>((window.size() + static_cast<size_t>(options.every) - 1) / static_cast<size_t>(options.every));
  for (size_t k = window.first; k < window.last; k += static_cast<size_t>(options.every)) {
    for (size_t p = 0; p < pieces.size(); ++p) {
      auto& piece = *pieces[p];
      std::string name = written[p];
      if (name.empty()) {
        piece.setSample(k);
        name =
            piece.moves() ? fmt::format("{}_{:06d}.vtu", summary.parts[p], summary.times) : summary.parts[p] + ".vtu";
        writeGrid(piece.grid(), times[k], data / name);
        if (!piece.moves()) written[p] = name;
      }
      entries.push_back(fmt::format("<DataSet timestep=\"{:.17g}\" part=\"{}\" name=\"{}\" file=\"{}/{}\"/>\n",
                                    times[k], p, summary.parts[p], stem, name));
    }
    ++summary.times;
    // The collection is rewritten as it grows, so a stopped or failed export leaves a readable one.
    if (summary.times == total || summary.times % 50 == 0)
      writeTextFileAtomic(summary.collection, collectionText(entries));
    if (options.progress && !options.progress(summary.times, total)) {
      summary.cancelled = summary.times < total;
      break;
    }
  }
  writeTextFileAtomic(summary.collection, collectionText(entries));
  return summary;
}

}  // namespace railflex::scene
