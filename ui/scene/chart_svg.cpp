#include "ui/scene/chart_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace railflex::scene {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", std::abs(v) < 1e-300 ? 0.0 : v);
  return text;
}

std::string pixel(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string rgb(const std::array<unsigned char, 3>& c) {
  return "rgb(" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + ")";
}

// 1, 2 or 5 times a power of ten, near `x`.
double niceStep(double x) {
  const double e = std::pow(10.0, std::floor(std::log10(x)));
  const double f = x / e;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * e;
}

// One axis: its data range and where it lies in pixels (p0 at lo, p1 at hi).
struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  double p0 = 0, p1 = 1;
  double value(double v) const { return log ? std::log10(v) : v; }
  double map(double v) const { return p0 + (value(v) - value(lo)) / (value(hi) - value(lo)) * (p1 - p0); }
  // About one tick per `spacing` pixels (at least two).
  std::vector<double> ticks(double spacing) const {
    std::vector<double> t;
    if (log) {
      // Every decade, or every n-th when they would crowd.
      const double decades = std::log10(hi) - std::log10(lo);
      const double every = std::max(1.0, std::ceil(decades * spacing / std::max(1.0, std::abs(p1 - p0))));
      for (double k = std::ceil(std::log10(lo) / every - 1e-9) * every; k <= std::log10(hi) + 1e-9; k += every)
        t.push_back(std::pow(10.0, k));
    } else {
      const double step = niceStep((hi - lo) / std::max(2.0, std::abs(p1 - p0) / spacing));
      for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
    }
    return t;
  }
};

// The range of `values` (those > 0 on a log axis), widened to whole ticks; `lo`, `hi` given (not NaN) win.
Axis makeAxis(const std::vector<double>& values, bool log, double lo, double hi) {
  Axis a;
  a.log = log;
  double data_lo = INFINITY, data_hi = -INFINITY;
  for (double v : values)
    if (std::isfinite(v) && (!log || v > 0)) data_lo = std::min(data_lo, v), data_hi = std::max(data_hi, v);
  if (!(data_lo <= data_hi)) data_lo = log ? 1.0 : 0.0, data_hi = log ? 10.0 : 1.0;
  if (data_hi - data_lo <= 1e-12 * std::max(std::abs(data_lo), 1e-300)) {
    const double pad = log ? 0.0 : std::max(std::abs(data_lo) * 0.1, 1e-12);
    data_lo = log ? data_lo / 10 : data_lo - pad;
    data_hi = log ? data_hi * 10 : data_hi + pad;
  }
  if (log) {
    data_lo = std::pow(10.0, std::floor(std::log10(data_lo)));
    data_hi = std::pow(10.0, std::ceil(std::log10(data_hi)));
  } else {
    const double step = niceStep((data_hi - data_lo) / 6.0);
    data_lo = std::floor(data_lo / step + 1e-9) * step;
    data_hi = std::ceil(data_hi / step - 1e-9) * step;
  }
  a.lo = std::isnan(lo) ? data_lo : lo;
  a.hi = std::isnan(hi) ? data_hi : hi;
  if (!(a.hi > a.lo)) a.hi = a.lo + 1;
  return a;
}

const char* dashes(LineStyle style) {
  switch (style) {
    case LineStyle::Dash:
      return " stroke-dasharray=\"8,4\"";
    case LineStyle::Dot:
      return " stroke-dasharray=\"2,3\"";
    case LineStyle::DashDot:
      return " stroke-dasharray=\"8,3,2,3\"";
    case LineStyle::Solid:
      break;
  }
  return "";
}

}  // namespace

std::string chartSvg(const ChartSpec& spec, int width, int height, const SvgRange& range) {
  const double left = 80, right = 20, top = 40, bottom = 55;
  const double plot_w = std::max(10.0, width - left - right), plot_h = std::max(10.0, height - top - bottom);
  std::vector<double> xs, ys;
  for (const auto& c : spec.curves) {
    xs.insert(xs.end(), c.x.begin(), c.x.end());
    ys.insert(ys.end(), c.y.begin(), c.y.end());
  }
  Axis x = makeAxis(xs, spec.log_x, range.x_min, range.x_max);
  Axis y = makeAxis(ys, spec.log_y, range.y_min, range.y_max);
  x.p0 = left, x.p1 = left + plot_w;
  y.p0 = top + plot_h, y.p1 = top;

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + std::to_string(width) + "\" height=\"" +
         std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) +
         "\" font-family=\"sans-serif\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + pixel(left + plot_w / 2) + "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" " +
         "font-weight=\"bold\">" + escaped(spec.title) + "</text>\n";
  const std::string area = "x=\"" + pixel(left) + "\" y=\"" + pixel(top) + "\" width=\"" + pixel(plot_w) +
                           "\" height=\"" + pixel(plot_h) + "\"";
  svg += "<defs><clipPath id=\"plot-clip\"><rect " + area + "/></clipPath></defs>\n";

  // Grid, ticks and their labels.
  svg += "<g id=\"axes\" font-size=\"11\" fill=\"rgb(30,30,30)\">\n";
  for (double t : x.ticks(110)) {
    const std::string px = pixel(x.map(t));
    svg += "<line x1=\"" + px + "\" y1=\"" + pixel(top) + "\" x2=\"" + px + "\" y2=\"" + pixel(top + plot_h) +
           "\" stroke=\"rgb(220,220,220)\"/>\n";
    svg += "<text x=\"" + px + "\" y=\"" + pixel(top + plot_h + 16) + "\" text-anchor=\"middle\">" + number(t) +
           "</text>\n";
  }
  for (double t : y.ticks(40)) {
    const std::string py = pixel(y.map(t));
    svg += "<line x1=\"" + pixel(left) + "\" y1=\"" + py + "\" x2=\"" + pixel(left + plot_w) + "\" y2=\"" + py +
           "\" stroke=\"rgb(220,220,220)\"/>\n";
    svg += "<text x=\"" + pixel(left - 6) + "\" y=\"" + pixel(y.map(t) + 4) + "\" text-anchor=\"end\">" + number(t) +
           "</text>\n";
  }
  svg += "<rect " + area + " fill=\"none\" stroke=\"rgb(30,30,30)\"/>\n";
  svg += "<text x=\"" + pixel(left + plot_w / 2) + "\" y=\"" + pixel(height - 14.0) +
         "\" text-anchor=\"middle\" font-size=\"13\">" + escaped(spec.x_label) + "</text>\n";
  svg += "<text transform=\"translate(18," + pixel(top + plot_h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">" + escaped(spec.y_label) + "</text>\n";
  svg += "</g>\n";

  // The curves, clipped to the plot area.
  svg += "<g id=\"plot-area\" clip-path=\"url(#plot-clip)\" data-x-min=\"" + number(x.lo) + "\" data-x-max=\"" +
         number(x.hi) + "\" data-y-min=\"" + number(y.lo) + "\" data-y-max=\"" + number(y.hi) + "\" data-log-x=\"" +
         (x.log ? "1" : "0") + "\" data-log-y=\"" + (y.log ? "1" : "0") + "\" data-left=\"" + pixel(x.p0) +
         "\" data-right=\"" + pixel(x.p1) + "\" data-bottom=\"" + pixel(y.p0) + "\" data-top=\"" + pixel(y.p1) +
         "\">\n";
  std::vector<size_t> drawn;
  for (size_t k = 0; k < spec.curves.size(); ++k) {
    const auto& c = spec.curves[k];
    std::string points;
    size_t n = 0;
    for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if ((spec.log_x && c.x[i] <= 0) || (spec.log_y && c.y[i] <= 0)) continue;
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) continue;
      if (n++) points += ' ';
      points += pixel(x.map(c.x[i])) + ',' + pixel(y.map(c.y[i]));
    }
    if (n < 2) continue;
    drawn.push_back(k);
    svg += "<polyline class=\"curve\" fill=\"none\" stroke=\"" + rgb(curveColour(c, k)) +
           "\" stroke-width=\"2\" stroke-linejoin=\"round\"" + dashes(c.style) + " points=\"" + points + "\"><title>" +
           escaped(c.label) + "</title></polyline>\n";
  }
  svg += "</g>\n";

  // The legend, top right inside the plot area.
  if (!drawn.empty()) {
    size_t longest = 0;
    for (size_t k : drawn) longest = std::max(longest, spec.curves[k].label.size());
    const double box_w = 44 + 6.5 * static_cast<double>(longest), box_h = 8 + 18 * static_cast<double>(drawn.size());
    const double bx = left + plot_w - box_w - 8, by = top + 8;
    svg += "<g id=\"legend\" font-size=\"12\">\n<rect x=\"" + pixel(bx) + "\" y=\"" + pixel(by) + "\" width=\"" +
           pixel(box_w) + "\" height=\"" + pixel(box_h) +
           "\" fill=\"white\" fill-opacity=\"0.86\" stroke=\"rgb(120,120,120)\"/>\n";
    for (size_t j = 0; j < drawn.size(); ++j) {
      const auto& c = spec.curves[drawn[j]];
      const double ly = by + 16 + 18 * static_cast<double>(j);
      svg += "<line x1=\"" + pixel(bx + 6) + "\" y1=\"" + pixel(ly - 4) + "\" x2=\"" + pixel(bx + 34) + "\" y2=\"" +
             pixel(ly - 4) + "\" stroke=\"" + rgb(curveColour(c, drawn[j])) + "\" stroke-width=\"2\"" +
             dashes(c.style) + "/>\n";
      svg += "<text x=\"" + pixel(bx + 40) + "\" y=\"" + pixel(ly) + "\">" + escaped(c.label) + "</text>\n";
    }
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace railflex::scene
