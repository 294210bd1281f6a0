#pragma once
// A chart of result channels (channel_chart.h) as an SVG drawing, written from its data rather than from
// the OpenGL picture: the curves as polylines (the points the chart draws, e.g. the plot panel's decimated
// curves), axes with ticks and tick labels, axis titles, the title and a legend, in the chart's colours and
// line styles. No GL context is needed. The plot area's data range is stated on its group
// (data-x-min, data-x-max, data-y-min, data-y-max, data-log-x, data-log-y) so that a reader can map points back.
#include <limits>
#include <string>

#include "ui/scene/channel_chart.h"

namespace railflex::scene {

struct SvgRange {
  // The axes' ranges (e.g. the zoomed view); NaN: the data's own range, widened to whole ticks.
  double x_min = std::numeric_limits<double>::quiet_NaN(), x_max = x_min, y_min = x_min, y_max = x_min;
};

// The SVG document of `spec` at width x height pixels. Points outside the range are clipped by the plot
// area. On log axes the points with x <= 0 or y <= 0 are left out (as the chart does).
std::string chartSvg(const ChartSpec& spec, int width, int height, const SvgRange& range = {});

}  // namespace railflex::scene
