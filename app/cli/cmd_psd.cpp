// railflex psd RESULT.h5 --channel PATH [--from T] [--to T] [--resolution HZ] [--window hann|rectangular]
// [--csv | --json]: Welch power spectral density of one result channel (core/results/power_spectrum.h).
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/command.h"
#include "core/base/error.h"
#include "core/results/power_spectrum.h"
#include "core/results/result_file.h"

namespace railflex::cli {
namespace {

struct Options {
  std::string result;
  std::string channel;
  double from = -1, to = -1;
  double resolution = 0;
  std::string window = "hann";
  bool csv = false, json = false;
};

int psd(const Options& o) {
  const results::ResultFile file(o.result);
  const results::ChannelInfo* info = &file.channel(o.channel);
  if (o.csv && o.json) throw InputError("", "--csv", "choose one of --csv and --json");
  if (o.resolution < 0 || !std::isfinite(o.resolution))
    throw InputError("", "--resolution", fmt::format("expected a bin width >= 0 Hz, got {}", o.resolution));
  const std::vector<double> time = file.read("/time"), values = file.read(o.channel);
  const auto window = results::sampleWindow(time, o.from, o.to);
  const size_t first = window.first, last = window.last;
  if (window.size() < 16)
    throw InputError(o.result, "--from/--to",
                     fmt::format("{} samples of {} in the window: a PSD needs at least 16", window.size(), o.channel));
  const double dt = results::uniformStep(time, window, o.result);
  results::WelchSettings settings;
  settings.resolution = o.resolution;
  settings.window = o.window == "rectangular" ? results::SpectralWindow::Rectangular : results::SpectralWindow::Hann;
  const auto spectrum = results::welch(std::span<const double>(values.data() + first, last - first), dt, settings);
  const std::string unit = info->unit.empty() ? "1/Hz" : fmt::format("{}^2/Hz", info->unit);
  if (o.json) {
    nlohmann::json j;
    j["channel"] = o.channel;
    j["frequency"] = spectrum.frequency;
    j["psd"] = spectrum.psd;
    j["unit"] = unit;
    j["rms"] = spectrum.rms;
    j["df"] = spectrum.df;
    j["segments"] = spectrum.segments;
    j["segment_samples"] = spectrum.segment_samples;
    j["window"] = o.window;
    std::cout << j.dump(1) << '\n';
  } else if (o.csv) {
    std::cout << fmt::format("frequency [Hz],psd [{}]\n", unit);
    for (size_t k = 0; k < spectrum.psd.size(); ++k)
      std::cout << fmt::format("{:.9g},{:.9g}\n", spectrum.frequency[k], spectrum.psd[k]);
  } else {
    size_t peak = 1;
    for (size_t k = 1; k < spectrum.psd.size(); ++k)
      if (spectrum.psd[k] > spectrum.psd[peak]) peak = k;
    std::cout << fmt::format(
        "{}: {} samples, {} segments of {} ({} window), bin {:.4g} Hz up to {:.4g} Hz\n"
        "rms {:.6g} {}, largest PSD {:.6g} {} at {:.4g} Hz\n",
        o.channel, last - first, spectrum.segments, spectrum.segment_samples, o.window, spectrum.df,
        spectrum.frequency.back(), spectrum.rms, info->unit, spectrum.psd[peak], unit, spectrum.frequency[peak]);
  }
  return kOk;
}

const RegisterCommand registration{
    "psd", "Power spectral density (Welch) of a result channel", [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("RESULT", o->result, "Result file (.h5)")->required();
      app.add_option("--channel", o->channel, "Channel path, e.g. /wheelset1/y")->required();
      app.add_option("--from", o->from, "Start of the time window [s] (default: the first sample)");
      app.add_option("--to", o->to, "End of the time window [s] (default: the last sample)");
      app.add_option("--resolution", o->resolution,
                     "Wanted bin width [Hz] (default: segments of a quarter of the window, 7 averaged)");
      app.add_option("--window", o->window, "Segment window")->check(CLI::IsMember({"hann", "rectangular"}));
      app.add_flag("--csv", o->csv, "CSV output: frequency, psd");
      app.add_flag("--json", o->json, "JSON output {frequency, psd, unit, rms, df, segments, ...}");
      return [o] { return psd(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
