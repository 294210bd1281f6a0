// railflex export RESULT.h5 --csv FILE [--channel PATH ...]: CSV export of result channels;
// railflex export RESULT.h5 --vtk DIR [--from T --to T --every N]: the run as a ParaView time series.
#include <unistd.h>

#include <chrono>
#include <iostream>

#include "app/cli/command.h"
#include "core/base/error.h"
#include "core/results/result_file.h"
#if RAILFLEX_HAVE_SCENE
#include "ui/scene/run_export.h"
#endif

namespace railflex::cli {
namespace {

struct Options {
  std::string result;
  std::string csv;
  std::vector<std::string> channels;
  bool list = false;
  std::string vtk;
  std::string scenario;
  double from = -1, to = -1;
  int every = 1;
};

int exportVtk(const Options& o) {
#if RAILFLEX_HAVE_SCENE
  scene::VtkExportOptions options;
  options.from = o.from;
  options.to = o.to;
  options.every = o.every;
  options.scenario = o.scenario;
  // A count on the terminal a few times a second (Ctrl-C stops; the collection is rewritten every 50 times).
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  auto last = std::chrono::steady_clock::now();
  options.progress = [&](int done, int total) {
    const auto now = std::chrono::steady_clock::now();
    if (terminal && (done == total || now - last > std::chrono::milliseconds(200))) {
      last = now;
      std::cerr << "\rvtk: " << done << " of " << total << " times" << (done == total ? "\n" : "") << std::flush;
    }
    return true;
  };
  const auto summary = scene::exportVtkSeries(o.result, o.vtk, options);
  for (const auto& w : summary.warnings) std::cerr << "warning: " << w << '\n';
  std::cout << "vtk: " << summary.collection.string() << " (" << summary.times << " times; parts";
  for (const auto& p : summary.parts) std::cout << ' ' << p;
  std::cout << ")\n";
  return kOk;
#else
  throw InputError(o.result, "--vtk", "this railflex was built without VTK (RAILFLEX_GUI=OFF): no ParaView export");
#endif
}

int exportResults(const Options& o) {
  const results::ResultFile file(o.result);
  if (o.list) {
    for (const auto& c : file.channels()) std::cout << c.path << " [" << c.unit << "]  " << c.description << '\n';
    return kOk;
  }
  if (!o.vtk.empty()) return exportVtk(o);
  if (o.csv.empty())
    throw InputError(o.result, "--csv", "expected an output file (--csv FILE), a folder (--vtk DIR) or --list");
  for (const auto& p : o.channels) file.channel(p);  // throws for an unknown channel
  results::exportCsv(file, o.channels, o.csv);
  std::cout << "csv: " << o.csv << '\n';
  return kOk;
}

const RegisterCommand registration{
    "export", "Export result channels to CSV, or the run to ParaView (--vtk)", [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("RESULT", o->result, "Result file (.h5)")->required();
      app.add_option("--csv", o->csv, "CSV file to write");
      app.add_option("--channel", o->channels, "Channel path (repeatable; default all)");
      app.add_flag("--list", o->list, "List the channels and exit");
      auto* vtk = app.add_option("--vtk", o->vtk, "Folder for a ParaView time series (RESULT.pvd and its .vtu files)");
      app.add_option("--from", o->from, "--vtk: first time exported [s]")->needs(vtk);
      app.add_option("--to", o->to, "--vtk: last time exported [s]")->needs(vtk);
      app.add_option("--every", o->every, "--vtk: every N-th output sample")->needs(vtk);
      app.add_option("--scenario", o->scenario, "--vtk: the scenario file the run read, when its files have moved")
          ->needs(vtk);
      return [o] { return exportResults(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
