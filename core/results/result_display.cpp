#include "core/results/result_display.h"

#include <algorithm>
#include <system_error>

#include "core/results/result_file.h"

namespace railflex::results {

DisplayUnit displayUnit(const std::string& si_unit, UnitSystem system) {
  if (system == UnitSystem::SI) return {si_unit, 1.0};
  if (si_unit == "m") return {"mm", 1e3};
  if (si_unit == "N") return {"kN", 1e-3};
  if (si_unit == "N m") return {"kN m", 1e-3};
  if (si_unit == "Pa") return {"MPa", 1e-6};
  if (si_unit == "rad") return {"mrad", 1e3};
  return {si_unit, 1.0};
}

void decimateMinMax(std::span<const double> x, std::span<const double> y, size_t max_points, std::vector<double>& x_out,
                    std::vector<double>& y_out) {
  const size_t n = std::min(x.size(), y.size());
  x_out.clear();
  y_out.clear();
  if (n <= max_points || max_points < 4) {
    x_out.assign(x.begin(), x.begin() + static_cast<long>(n));
    y_out.assign(y.begin(), y.begin() + static_cast<long>(n));
    return;
  }
  // The first and the last sample always, so the drawn time range is the signal's.
  const size_t buckets = (max_points - 2) / 2;
  x_out.reserve(2 * buckets + 2);
  y_out.reserve(2 * buckets + 2);
  size_t previous = 0;
  x_out.push_back(x[0]);
  y_out.push_back(y[0]);
  for (size_t b = 0; b < buckets; ++b) {
    const size_t first = b * n / buckets, last = (b + 1) * n / buckets;
    size_t lo = first, hi = first;
    for (size_t i = first; i < last; ++i) {
      if (y[i] < y[lo]) lo = i;
      if (y[i] > y[hi]) hi = i;
    }
    for (const size_t i : {std::min(lo, hi), std::max(lo, hi)})
      if (i > previous) {
        x_out.push_back(x[i]);
        y_out.push_back(y[i]);
        previous = i;
      }
  }
  if (previous != n - 1) {
    x_out.push_back(x[n - 1]);
    y_out.push_back(y[n - 1]);
  }
}

std::filesystem::path runFolder(const std::filesystem::path& scenario_file, const std::string& stamp) {
  const std::string stem = scenario_file.empty() ? "untitled" : scenario_file.stem().string();
  return scenario_file.parent_path() / "results" / (stem + "-" + stamp);
}

std::vector<RunEntry> listRuns(const std::filesystem::path& scenario_file, const std::string& output_file, size_t limit,
                               const std::filesystem::path& results_dir) {
  std::vector<RunEntry> runs;
  const auto dir = results_dir.empty() ? scenario_file.parent_path() / "results" : results_dir;
  const std::string prefix = scenario_file.stem().string() + "-";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return runs;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory(ec) || name.rfind(prefix, 0) != 0) continue;
    const auto file = entry.path() / output_file;
    if (!std::filesystem::exists(file, ec)) continue;
    RunEntry run;
    run.result = file;
    run.folder = name;
    run.written = std::filesystem::last_write_time(file, ec);
    runs.push_back(std::move(run));
  }
  // Newest first by the folder's stamp (the name sorts by date and time), then keep the last `limit`.
  std::sort(runs.begin(), runs.end(), [](const RunEntry& a, const RunEntry& b) { return a.folder > b.folder; });
  if (runs.size() > limit) runs.resize(limit);
  for (auto& run : runs) try {
      const ResultFile file(run.result);
      const RunInfo info = file.runInfo();
      run.status = info.status;
      run.wall_seconds = info.wall_seconds;
      try {
        run.steps = file.solverStatistic("steps");
      } catch (const std::exception&) {  // a killed run may not have written its statistics
      }
    } catch (const std::exception& e) {
      run.status = std::string("unreadable: ") + e.what();
    }
  return runs;
}

}  // namespace railflex::results
