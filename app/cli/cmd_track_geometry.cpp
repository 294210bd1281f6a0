// railflex track-geometry FILE: the route sampled along s with its irregularities (CSV or JSON), and
// with --check the PSD and octave-band RMS of the irregularities against their target spectrum.
#include <cmath>
#include <iostream>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/command.h"
#include "core/base/json_file.h"
#include "core/track/spectrum.h"
#include "core/track/track_geometry.h"
#include "core/track/track_schema.h"

namespace railflex::cli {
namespace {

struct Options {
  std::string file;
  double ds = 1.0;
  bool csv = false;
  bool json = false;
  bool check = false;
};

using nlohmann::json;

const std::vector<std::string> kColumns = {"s",
                                           "x",
                                           "y",
                                           "z",
                                           "heading",
                                           "curvature",
                                           "cant",
                                           "cant_angle",
                                           "gauge",
                                           "vertical_left",
                                           "vertical_right",
                                           "lateral_left",
                                           "lateral_right",
                                           "cross_level",
                                           "gauge_deviation"};

std::vector<double> sampleRow(const track::TrackGeometry& g, double s) {
  const auto p = g.alignment.evaluate(s);
  const auto q = g.irregularities.evaluate(s);
  return {p.s,
          p.x,
          p.y,
          p.z,
          p.heading,
          p.curvature,
          p.cant,
          p.cant_angle,
          p.gauge,
          q.verticalLeft(),
          q.verticalRight(),
          q.lateralLeft(),
          q.lateralRight(),
          q.value[2],
          q.value[3]};
}

json checkJson(const track::TrackGeometry& g) {
  json out = json::object();
  if (!g.target || g.irregularities.empty()) return out;
  out["spectrum"] = g.target->name();
  for (const auto c : track::kChannels) {
    const auto& x = g.irregularities.samples(c);
    const size_t segment = static_cast<size_t>(std::ceil(4 * g.band.wavelength_max / g.irregularities.ds()));
    const auto sp = track::welchPsd(x, g.irregularities.ds(), segment);
    json ch;
    json omega = json::array(), sig = json::array(), tgt = json::array();
    const double W_lo = 2 * std::numbers::pi / g.band.wavelength_max,
                 W_hi = 2 * std::numbers::pi / g.band.wavelength_min;
    double var = 0;
    for (size_t k = 1; k < sp.omega.size(); ++k) {
      if (sp.omega[k] < W_lo || sp.omega[k] > W_hi) continue;
      omega.push_back(sp.omega[k]);
      sig.push_back(sp.psd[k]);
      tgt.push_back((*g.target)(c, sp.omega[k]));
      var += sp.psd[k] * sp.domega;
    }
    ch["omega"] = omega;
    ch["psd_signal"] = sig;
    ch["psd_target"] = tgt;
    ch["segments"] = sp.segments;
    double mean = 0, sq = 0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    for (double v : x) sq += (v - mean) * (v - mean);
    ch["rms_signal"] = std::sqrt(sq / static_cast<double>(x.size()));
    ch["rms_target"] = std::sqrt(g.target->bandVariance(c, W_lo, W_hi));
    json bands = json::array();
    for (const auto& b : track::octaveBandRms(sp, *g.target, c, g.band.wavelength_min, g.band.wavelength_max))
      bands.push_back({{"wavelength_min", b.wavelength_lo},
                       {"wavelength_max", b.wavelength_hi},
                       {"rms_signal", b.rms_signal},
                       {"rms_target", b.rms_target}});
    ch["bands"] = bands;
    out[track::channelName(c)] = ch;
  }
  return out;
}

void printCheck(const json& check) {
  if (check.empty()) {
    std::cout << "# no PSD-synthesized irregularities to check\n";
    return;
  }
  std::cout << "# irregularity check against " << check["spectrum"].get<std::string>() << "\n";
  for (const auto c : track::kChannels) {
    const auto& ch = check[track::channelName(c)];
    std::cout << fmt::format("# {}: rms {:.4g} m, target {:.4g} m\n", track::channelName(c),
                             ch["rms_signal"].get<double>(), ch["rms_target"].get<double>());
    std::cout << "#   wavelength band [m]     rms signal [m]  rms target [m]  ratio\n";
    for (const auto& b : ch["bands"]) {
      const double sig = b["rms_signal"], tgt = b["rms_target"];
      std::cout << fmt::format("#   {:8.3g} - {:8.3g}     {:12.4g}  {:12.4g}  {:6.3f}\n",
                               b["wavelength_min"].get<double>(), b["wavelength_max"].get<double>(), sig, tgt,
                               tgt > 0 ? sig / tgt : 0.0);
    }
  }
}

int run(const Options& o) {
  const json document = railflex::readJsonFile(o.file);
  const bool scenario_like = document.is_object() && document.contains("track");
  const json& track_json = scenario_like ? document["track"] : document;
  const auto base = std::filesystem::path(o.file).parent_path();
  // A scenario's track without a route is the straight of its `length`, as in a run.
  const auto description =
      scenario_like ? track::readScenarioTrack(track_json, base, o.file) : track::readTrack(track_json, base, o.file);
  const auto geometry = track::buildTrackGeometry(description);
  const double length = geometry.alignment.length();
  const size_t n = static_cast<size_t>(std::floor(length / o.ds + 1e-9)) + 1;
  std::vector<double> samples;
  for (size_t i = 0; i < n; ++i) samples.push_back(std::min(static_cast<double>(i) * o.ds, length));
  if (samples.back() < length) samples.push_back(length);

  if (o.json) {
    json out;
    out["length"] = length;
    std::vector<std::vector<double>> columns(kColumns.size());
    for (double s : samples) {
      const auto row = sampleRow(geometry, s);
      for (size_t c = 0; c < row.size(); ++c) columns[c].push_back(row[c]);
    }
    for (size_t c = 0; c < kColumns.size(); ++c) out[kColumns[c]] = columns[c];
    const auto end = geometry.alignment.evaluate(length);
    out["end"] = {{"x", end.x}, {"y", end.y}, {"z", end.z}, {"heading", end.heading}};
    if (o.check) out["check"] = checkJson(geometry);
    std::cout << out.dump(1) << '\n';
    return kOk;
  }
  if (o.check) printCheck(checkJson(geometry));
  for (size_t c = 0; c < kColumns.size(); ++c) std::cout << (c ? "," : "") << kColumns[c];
  std::cout << '\n';
  for (double s : samples) {
    const auto row = sampleRow(geometry, s);
    for (size_t c = 0; c < row.size(); ++c) std::cout << (c ? "," : "") << fmt::format("{:.10g}", row[c]);
    std::cout << '\n';
  }
  return kOk;
}

const RegisterCommand registration{
    "track-geometry", "Sample a route (x, y, heading, curvature, cant, gauge) and its irregularities along s",
    [](CLI::App& app) {
      auto opts = std::make_shared<Options>();
      app.add_option("FILE", opts->file, "Scenario (with a \"track\" object) or a track object (.json)")->required();
      app.add_option("--ds", opts->ds, "Sampling step along s [m]")->check(CLI::PositiveNumber);
      auto* csv = app.add_flag("--csv", opts->csv, "CSV output (default)");
      auto* js = app.add_flag("--json", opts->json, "JSON output: one array per column, the end state, the check");
      csv->excludes(js);
      app.add_flag("--check", opts->check, "PSD and octave-band RMS of the irregularities against the target PSD");
      return [opts] { return run(*opts); };
    }};

}  // namespace
}  // namespace railflex::cli
