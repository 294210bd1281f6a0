// GUI tests of a plot's SVG export (docs/gui.md "Results", ui/scene/chart_svg.h): the drawing parses as XML
// and its polylines are the plotted curves' points (mapped back through the plot area's stated data range),
// with the axis titles and the legend's labels as text. Drawing in build/screenshots/result_plot.svg, its
// rendering (rsvg-convert, when present) in result_plot_svg.png.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <QFile>
#include <QTest>
#include <QXmlStreamReader>

#include "ui/gui_test_support.h"
#include "ui/scene/snapshot.h"
#include "ui/widgets/main_window.h"
#include "ui/widgets/result_gui_support.h"
#include "ui/widgets/result_plot_panel.h"

namespace railflex {
namespace {

struct SvgPlot {
  std::map<std::string, double> area;                             // the plot area's data-* attributes
  std::vector<std::vector<std::pair<double, double>>> polylines;  // pixel points
  std::vector<std::string> texts;
};

SvgPlot readSvg(const QString& file) {
  QFile f(file);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&f);
  SvgPlot plot;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    const auto attributes = xml.attributes();
    if (xml.name() == u"g" && attributes.value("id") == u"plot-area") {
      for (const auto& a : attributes)
        if (a.name().startsWith(u"data-")) plot.area[a.name().mid(5).toString().toStdString()] = a.value().toDouble();
    } else if (xml.name() == u"polyline") {
      std::vector<std::pair<double, double>> points;
      for (const auto& pair : attributes.value("points").toString().split(' ', Qt::SkipEmptyParts)) {
        const auto xy = pair.split(',');
        points.emplace_back(xy[0].toDouble(), xy[1].toDouble());
      }
      plot.polylines.push_back(std::move(points));
    } else if (xml.name() == u"text") {
      plot.texts.push_back(xml.readElementText().toStdString());
    }
  }
  EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString() << " at line " << xml.lineNumber();
  return plot;
}

TEST(ResultSvgGui, TheDrawingParsesAndHoldsTheCurvesPoints) {
  ASSERT_TRUE(scene::haveDisplay()) << "GUI tests need an X display: run under xvfb-run";
  testing::guiApplication();
  const auto dir = testing::scratchDir();
  const auto file = testing::shortRun(dir, "svg-run", 3.0, 0.004);
  widgets::MainWindow window;
  window.newScenario();
  testing::showWindow(window);
  const auto result = testing::openAndWait(window, file);
  ASSERT_TRUE(result);
  window.plotChannel(result->id, "/wheelset1/y");
  window.plotChannel(result->id, "/wheelset1/contact/left/y");
  ASSERT_TRUE(testing::waitIdle(window));
  auto* plot = window.currentPlot();
  QTest::qWait(200);  // drawn once: the axes have their ranges
  const auto& spec = plot->shownSpec();
  ASSERT_EQ(spec.curves.size(), 2u);

  const QString svg = QString::fromStdString((testing::screenshotFolder() / "result_plot.svg").string());
  ASSERT_EQ(plot->exportSvg(svg), QString());
  SvgPlot drawn = readSvg(svg);
  ASSERT_EQ(drawn.polylines.size(), 2u);
  auto& a = drawn.area;
  ASSERT_TRUE(a.count("x-min") && a.count("x-max") && a.count("y-min") && a.count("y-max"));
  EXPECT_EQ(a["log-x"], 0);
  // Back from pixels to data: every point of each curve, to the drawing's 0.001 px.
  const double x_per_px = (a["x-max"] - a["x-min"]) / (a["right"] - a["left"]);
  const double y_per_px = (a["y-max"] - a["y-min"]) / (a["top"] - a["bottom"]);
  for (size_t k = 0; k < 2; ++k) {
    const auto& curve = spec.curves[k];
    const auto& points = drawn.polylines[k];
    ASSERT_EQ(points.size(), curve.x.size()) << curve.label;
    for (size_t i = 0; i < points.size(); ++i) {
      const double x = a["x-min"] + (points[i].first - a["left"]) * x_per_px;
      const double y = a["y-min"] + (points[i].second - a["bottom"]) * y_per_px;
      ASSERT_NEAR(x, curve.x[i], 1e-3 * std::abs(x_per_px) + 1e-9) << curve.label << " point " << i;
      ASSERT_NEAR(y, curve.y[i], 1e-3 * std::abs(y_per_px) + 1e-9) << curve.label << " point " << i;
    }
  }
  // The drawing's range is the chart's as shown (its axes), so the picture matches the PNG's.
  EXPECT_LE(a["x-min"], spec.curves[0].x.front() + 1e-9);
  EXPECT_GE(a["x-max"], spec.curves[0].x.back() - 1e-9);
  auto has = [&](const std::string& text) {
    return std::find(drawn.texts.begin(), drawn.texts.end(), text) != drawn.texts.end();
  };
  EXPECT_TRUE(has("time t [s]"));
  EXPECT_TRUE(has(spec.y_label));
  EXPECT_TRUE(has(spec.curves[0].label));  // the legend
  EXPECT_TRUE(has(spec.curves[1].label));

  // The PSD view on log axes: points back through the decades.
  plot->setPsd(true);
  ASSERT_TRUE(testing::waitIdle(window));
  QTest::qWait(200);
  const QString psd_svg = QString::fromStdString((testing::screenshotFolder() / "result_psd.svg").string());
  ASSERT_EQ(plot->exportSvg(psd_svg), QString());
  SvgPlot psd = readSvg(psd_svg);
  auto& p = psd.area;
  EXPECT_EQ(p["log-x"], 1);
  EXPECT_EQ(p["log-y"], 1);
  ASSERT_EQ(psd.polylines.size(), 2u);
  const auto& curve = plot->shownSpec().curves[0];
  std::vector<std::pair<double, double>> positive;  // the chart leaves out f = 0 on a log axis
  for (size_t i = 0; i < curve.x.size(); ++i)
    if (curve.x[i] > 0 && curve.y[i] > 0) positive.emplace_back(curve.x[i], curve.y[i]);
  ASSERT_EQ(psd.polylines[0].size(), positive.size());
  const double lx0 = std::log10(p["x-min"]), lx1 = std::log10(p["x-max"]);
  const double ly0 = std::log10(p["y-min"]), ly1 = std::log10(p["y-max"]);
  // Decades per pixel times the drawing's 0.001 px.
  const double x_tol = 1e-3 * (lx1 - lx0) / (p["right"] - p["left"]) + 1e-6;
  const double y_tol = 1e-3 * (ly1 - ly0) / (p["bottom"] - p["top"]) + 1e-6;
  for (size_t i = 0; i < positive.size(); i += 7) {
    const auto [px, py] = psd.polylines[0][i];
    const double f = std::pow(10.0, lx0 + (px - p["left"]) / (p["right"] - p["left"]) * (lx1 - lx0));
    const double v = std::pow(10.0, ly0 + (py - p["bottom"]) / (p["top"] - p["bottom"]) * (ly1 - ly0));
    EXPECT_NEAR(std::log10(f), std::log10(positive[i].first), x_tol) << i;
    EXPECT_NEAR(std::log10(v), std::log10(positive[i].second), y_tol) << i;
  }

  // A look at it as a picture, when librsvg's rsvg-convert (Debian librsvg2-bin) is here.
  const auto png = testing::screenshotFolder() / "result_plot_svg.png";
  const std::string command = "rsvg-convert '" + svg.toStdString() + "' -o '" + png.string() + "' 2>/dev/null";
  if (std::system(command.c_str()) != 0) std::cout << "(no SVG rendering here: rsvg-convert failed or is missing)\n";
}

}  // namespace
}  // namespace railflex
