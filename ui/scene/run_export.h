#pragma once
// A run for ParaView: `railflex export RESULT.h5 --vtk DIR` writes DIR/<stem>.pvd, a time series (one time
// per exported output sample) whose parts are VTK XML unstructured grids in DIR/<stem>/ (binary, zlib):
// each elastic wheelset's FE mesh with the fields displacement and von_mises, each rigid wheelset and body
// as its drawn surface (visual mesh or box), the elastic track's rails and sleepers with their deflection,
// or the rails of a rigid track. Geometry in the world frame of the route at true scale; ParaView's Warp By
// Vector (field displacement) magnifies the deformation. docs/results.md "ParaView" has the layout.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace railflex::scene {

struct VtkExportOptions {
  double from = -1, to = -1;  // [s] the output samples exported (negative: open on that side)
  int every = 1;              // every N-th output sample of the window
  // The scenario file the run's relative paths (modal files, geometry, visual meshes, track tables) resolve
  // against. Empty: /run/scenario_file of the result, else the result file's own folder.
  std::filesystem::path scenario;
  // After each written time: (done, total); returning false stops (the collection lists what was written).
  std::function<bool(int, int)> progress;
};

struct VtkExportSummary {
  std::filesystem::path collection;  // the .pvd file
  int times = 0;                     // times written
  std::vector<std::string> parts;    // part names in the collection's order
  std::vector<std::string> warnings;
  bool cancelled = false;
};

// Throws InputError naming the result file (or the scenario file) and what is wrong: not a result file, no
// sample in the window, a modal file that cannot be found, an `every` below 1.
VtkExportSummary exportVtkSeries(const std::filesystem::path& result, const std::filesystem::path& folder,
                                 const VtkExportOptions& options = {});

}  // namespace railflex::scene
