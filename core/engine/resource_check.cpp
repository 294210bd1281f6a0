#include "core/engine/resource_check.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "core/engine/model.h"
#include "core/model/scenario.h"

namespace railflex::engine {

namespace {
// Measured with `railflex run` of examples/elastic-track.json (0.15 m elements) at 80, 400, 1600 and 6400
// sleepers: 99, 111, 189 and 463 MB of peak resident memory, 57-65 KB per sleeper of 43 DOFs, about 1.4 KiB
// per DOF above a base of about 100 MB. The estimate keeps a margin on both.
constexpr double kBaseBytes = 200.0 * 1024 * 1024;
constexpr double kBytesPerTrackDof = 2048.0;

std::string gigabytes(double bytes) {
  return bytes >= 1024.0 * 1024 * 1024 ? fmt::format("{:.1f} GiB", bytes / (1024.0 * 1024 * 1024))
                                       : fmt::format("{:.0f} MiB", bytes / (1024.0 * 1024));
}

// The normalized track/model/elastic object (empty for a scenario built in code without one: its defaults).
nlohmann::json elasticTrackObject(const model::Scenario& scenario) {
  const auto& track = scenario.track.object;
  if (!track.contains("model") || !track["model"].contains("elastic") || !track["model"]["elastic"].is_object())
    return nlohmann::json::object();
  return track["model"]["elastic"];
}

// The elastic track section's DOFs before it is built (core/track/elastic_track.cpp numbers them): five per
// rail node and rail, three per sleeper.
double elasticTrackDofs(const model::Scenario& scenario) {
  if (scenario.track.model != "elastic") return 0;
  const auto e = elasticTrackObject(scenario);
  const double sleepers = e.value("sleepers", 80.0);
  const double per_bay = std::max(1.0, std::round(e.value("sleeper_spacing", 0.6) / e.value("element_length", 0.15)));
  const double nodes = (sleepers - 1) * per_bay + 1;
  return 2 * 5 * nodes + 3 * sleepers;
}
}  // namespace

std::uintmax_t availableMemory() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    std::uintmax_t kib = 0;
    fields >> kib;
    return kib * 1024;
  }
  return 0;
}

std::uintmax_t estimatedRunMemory(const model::Scenario& scenario) {
  return static_cast<std::uintmax_t>(kBaseBytes + kBytesPerTrackDof * elasticTrackDofs(scenario));
}

void checkRunMemory(const model::Scenario& scenario, std::uintmax_t available, IssueList& issues) {
  const auto need = estimatedRunMemory(scenario);
  if (available == 0 || need <= available) return;
  const double dofs = elasticTrackDofs(scenario);
  issues.add("/track/model/elastic/sleepers",
             fmt::format("the run would need about {} of memory (the elastic track section has {:.0f} DOFs at "
                         "about 2 KiB each), more than the {} this machine has available: use fewer sleepers or "
                         "longer rail elements (element_length)",
                         gigabytes(static_cast<double>(need)), dofs, gigabytes(static_cast<double>(available))));
}

std::uintmax_t estimatedResultFileBytes(const Model& model) {
  const double span = model.endTime() - model.startTime();
  // Whole chunks of 1024 samples per dataset (core/engine/recorder.cpp), and about 1 MiB of the rest.
  const double samples = std::ceil((std::floor(span / model.outputInterval() + 1e-9) + 1) / 1024) * 1024;
  double bytes = samples * static_cast<double>(model.channels().size() + 1) * sizeof(double) + 1024.0 * 1024;
  const double dofs = elasticTrackDofs(model.scenario());
  if (dofs > 0) {
    const double rate = elasticTrackObject(model.scenario()).value("deformation_output_rate", 100.0);
    bytes += (std::floor(span * rate) + 2) * (dofs + 2) * sizeof(double);
  }
  return static_cast<std::uintmax_t>(std::min(bytes, 1e30));
}

void checkResultFileRoom(const Model& model, const std::filesystem::path& result_file, std::uintmax_t room) {
  const auto need = estimatedResultFileBytes(model);
  if (need <= room) return;
  const double samples = std::floor((model.endTime() - model.startTime()) / model.outputInterval() + 1e-9) + 1;
  throw SystemError(fmt::format(
      "{}: the result file would take about {} ({:.3g} samples of {} values at {} Hz for {} s), more than the {} "
      "its folder has (free space or the file size limit): lower simulation.output_rate or end_time, or write to "
      "another disk",
      result_file.string(), gigabytes(static_cast<double>(need)), samples, model.channels().size() + 1,
      1.0 / model.outputInterval(), model.endTime() - model.startTime(), gigabytes(static_cast<double>(room))));
}

}  // namespace railflex::engine
