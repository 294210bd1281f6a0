#include "ui/widgets/plot_spec.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/base/error.h"
#include "core/results/power_spectrum.h"

namespace railflex::widgets {

std::shared_ptr<OpenResult> loadResult(const std::filesystem::path& file, int id) {
  auto reader = std::make_shared<const results::ResultFile>(file);
  auto r = std::make_shared<OpenResult>();
  r->id = id;
  r->file = file;
  const auto folder = file.parent_path().filename().string();
  r->label = QString::fromStdString(folder.empty() ? file.filename().string() : folder);
  r->info = reader->runInfo();
  r->channels = reader->channels();
  r->time = reader->read("/time");
  try {
    r->steps = reader->solverStatistic("steps");
  } catch (const std::exception&) {  // a killed run may not have written its statistics
  }
  r->reader = std::move(reader);
  return r;
}

std::shared_ptr<OpenResult> reloadResult(const OpenResult& result) {
  auto r = std::make_shared<OpenResult>(result);
  // A fresh open: the run writes the plain 1.8 format (no SWMR), and a handle opened before a flush knows
  // neither the data nor the end of file written since ("addr overflow" reading the new chunks).
  r->reader = std::make_shared<const results::ResultFile>(result.file);
  r->info = r->reader->runInfo();
  r->time = r->reader->read("/time");
  try {
    r->steps = r->reader->solverStatistic("steps");
  } catch (const std::exception&) {
  }
  return r;
}

std::string routePositionChannel(const std::vector<results::ChannelInfo>& channels) {
  for (const auto& c : channels)
    if (c.path.size() > 3 && c.path.ends_with("/x") && c.path.find('/', 1) == c.path.size() - 2 && c.unit == "m")
      return c.path;
  return {};
}

namespace {
// The abscissa of a time-view curve: its values (display units) and axis label.
struct Abscissa {
  std::vector<double> values;
  std::string label;
};
Abscissa abscissa(const OpenResult& result, const PlotOptions& options) {
  if (options.x_axis.empty()) return {result.time, "time t [s]"};
  if (options.x_axis == "s") {
    const std::string path = routePositionChannel(result.channels);
    if (path.empty())
      throw InputError(result.file.string(), "/", "no route position channel (/<wheelset>/x) to plot against s");
    return {result.reader->read(path), "route position s [m]"};
  }
  const auto& info = result.reader->channel(options.x_axis);
  const auto display = results::displayUnit(info.unit, options.units);
  Abscissa x{result.reader->read(options.x_axis),
             display.unit.empty() ? options.x_axis : options.x_axis + " [" + display.unit + "]"};
  for (double& v : x.values) v *= display.scale;
  return x;
}
}  // namespace

scene::ChartSpec plotSpec(const std::vector<PlotCurve>& curves, const PlotOptions& options, size_t max_points) {
  scene::ChartSpec spec;
  // Colour by channel, line style by run, in order of appearance.
  std::map<std::string, int> colours;
  std::map<int, int> styles;
  for (const auto& c : curves) {
    colours.emplace(c.path, static_cast<int>(colours.size()));
    styles.emplace(c.result->id, static_cast<int>(styles.size()));
  }
  const bool several_runs = styles.size() > 1;
  std::string unit, x_label = "time t [s]";
  bool one_unit = true;
  for (size_t k = 0; k < curves.size(); ++k) {
    const auto& c = curves[k];
    const auto& info = c.result->reader->channel(c.path);
    const auto display = results::displayUnit(info.unit, options.units);
    if (k > 0 && display.unit != unit) one_unit = false;
    unit = display.unit;
    std::vector<double> values = c.result->reader->read(c.path);
    const std::vector<double>& time = c.result->time;
    size_t n = std::min(values.size(), time.size());  // a running file may be one dataset ahead
    for (double& v : values) v *= display.scale;
    scene::ChartCurve curve;
    curve.label = display.unit.empty() ? c.path : c.path + " [" + display.unit + "]";
    if (several_runs) curve.label = c.result->label.toStdString() + ": " + curve.label;
    curve.colour = colours.at(c.path);
    curve.style = static_cast<scene::LineStyle>(styles.at(c.result->id) % 4);
    if (options.psd) {
      values.resize(n);
      std::vector<double> t(time.begin(), time.begin() + static_cast<long>(n));
      const auto window = results::sampleWindow(t, -1, -1);
      if (window.size() < 16)
        throw InputError(c.result->file.string(), c.path,
                         "a PSD needs at least 16 samples, the file has " + std::to_string(window.size()));
      const double dt = results::uniformStep(t, window, c.result->file.string());
      const auto s = results::welch(values, dt, options.welch);
      // The rms of what the plot shows: of the chosen band when there is one (the whole spectrum's otherwise).
      char rms[96];
      if (options.f_min > 0 || options.f_max > 0)
        std::snprintf(rms, sizeof rms, ", rms %.4g in %g-%g Hz", results::bandRms(s, options.f_min, options.f_max),
                      options.f_min, options.f_max > 0 ? options.f_max : s.frequency.back());
      else
        std::snprintf(rms, sizeof rms, ", rms %.4g", s.rms);
      curve.label += rms;
      for (size_t i = 0; i < s.frequency.size(); ++i) {
        const double f = s.frequency[i];
        if (f < options.f_min || (options.f_max > 0 && f > options.f_max)) continue;
        curve.x.push_back(f);
        curve.y.push_back(s.psd[i]);
      }
    } else {
      Abscissa x = abscissa(*c.result, options);
      x_label = x.label;
      n = std::min(n, x.values.size());
      values.resize(n);
      x.values.resize(n);
      if (max_points > 0) {
        results::decimateMinMax(x.values, values, max_points, curve.x, curve.y);
      } else {
        curve.x = std::move(x.values);
        curve.y = std::move(values);
      }
    }
    spec.curves.push_back(std::move(curve));
  }
  const std::string unit_text = one_unit && !unit.empty() ? unit : "";
  if (options.psd) {
    spec.title = "Power spectral density";
    spec.x_label = "frequency f [Hz]";
    spec.y_label = unit_text.empty() ? "PSD [unit^2/Hz]" : "PSD [" + unit_text + "^2/Hz]";
    spec.log_x = spec.log_y = true;
  } else {
    spec.title = curves.size() == 1 ? curves.front().path : "Result channels";
    if (!options.x_axis.empty() && options.x_axis != "s" && curves.size() == 1)
      spec.title += " against " + options.x_axis;
    spec.x_label = x_label;
    spec.y_label = unit_text.empty() ? "value (units in the legend)" : "value [" + unit_text + "]";
  }
  return spec;
}

std::string chartCsv(const scene::ChartSpec& spec) {
  const bool shared =
      std::all_of(spec.curves.begin(), spec.curves.end(), [&](const auto& c) { return c.x == spec.curves[0].x; });
  const std::string x_name = spec.x_label.empty() ? "x" : spec.x_label;
  std::string out;
  auto quoted = [](const std::string& s) {
    std::string q(1, '"');
    for (char ch : s) {
      q += ch;
      if (ch == '"') q += ch;
    }
    q += '"';
    return q;
  };
  size_t rows = 0;
  for (size_t k = 0; k < spec.curves.size(); ++k) {
    const auto& c = spec.curves[k];
    if (!shared && k > 0) out += ',';
    if (!shared || k == 0) out += quoted(shared ? x_name : x_name + " (" + c.label + ")");
    out += ',';
    out += quoted(c.label);
    rows = std::max(rows, c.x.size());
  }
  out += '\n';
  char number[32];
  for (size_t i = 0; i < rows; ++i) {
    for (size_t k = 0; k < spec.curves.size(); ++k) {
      const auto& c = spec.curves[k];
      auto put = [&](const std::vector<double>& v, bool first) {
        if (!first) out += ',';
        if (i < v.size()) {
          std::snprintf(number, sizeof number, "%.17g", v[i]);
          out += number;
        }
      };
      if (!shared || k == 0) put(c.x, k == 0);
      put(c.y, false);
    }
    out += '\n';
  }
  return out;
}

}  // namespace railflex::widgets
