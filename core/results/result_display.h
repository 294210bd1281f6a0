#pragma once
// What the GUI needs to show result channels without holding them: display units (mm, kN, MPa), a
// min/max decimation that keeps every peak of a long channel at screen resolution, and the runs of a
// scenario (the folders `<scenario folder>/results/<name>-<date-time>/` the GUI writes).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace railflex::results {

struct DisplayUnit {
  std::string unit;    // shown, e.g. "mm"
  double scale = 1.0;  // SI value times scale = shown value
};
// The units results are shown in (the GUI's preference, docs/gui.md "Preferences").
enum class UnitSystem {
  Engineering,  // m -> mm, N -> kN, N m -> kN m, Pa -> MPa, rad -> mrad; every other unit as it is
  SI,           // every unit as the result file stores it
};
DisplayUnit displayUnit(const std::string& si_unit, UnitSystem system = UnitSystem::Engineering);

// At most about `max_points` points of (x, y) with the minimum and the maximum of each of max_points / 2
// equal index buckets, in their order: the drawn envelope is the signal's. Shorter inputs are copied.
void decimateMinMax(std::span<const double> x, std::span<const double> y, size_t max_points, std::vector<double>& x_out,
                    std::vector<double>& y_out);

// The folder a run of `scenario_file` writes to: `<its folder>/results/<stem>-<stamp>` (stamp e.g.
// 20260101-120000).
std::filesystem::path runFolder(const std::filesystem::path& scenario_file, const std::string& stamp);

struct RunEntry {
  std::filesystem::path result;  // the result file
  std::string folder;            // the run folder's name, <stem>-<stamp>
  std::string status;            // running | completed | cancelled | failed | "unreadable: why"
  std::filesystem::file_time_type written;
  double wall_seconds = 0;
  double steps = 0;
};
// The last `limit` runs of the scenario (newest first) that hold `output_file` (the scenario's output.file),
// in `results_dir` (default: `<scenario folder>/results`). Reads each file's /run/status, wall time and
// solver steps; a file that cannot be read is listed so.
std::vector<RunEntry> listRuns(const std::filesystem::path& scenario_file, const std::string& output_file,
                               size_t limit = 20, const std::filesystem::path& results_dir = {});

}  // namespace railflex::results
