#include "ui/scene/route_irregularity_plot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "core/track/spectrum.h"
#include "core/track/track_geometry.h"
#include "ui/scene/route_chart_style.h"

namespace railflex::scene {

namespace {
constexpr std::array<Rgb, 4> kChannelColour{kRouteBlue, kRouteGreen, kRouteRed, kRoutePurple};
constexpr std::array<const char*, 4> kChannelTitle{"vertical", "alignment", "cross level", "gauge"};
}  // namespace

IrregularityPlotData irregularityPlotData(const track::TrackDescription& description, size_t max_points) {
  IrregularityPlotData out;
  if (description.irregularities.source == track::IrregularitySource::None) return out;
  const track::TrackGeometry g = track::buildTrackGeometry(description);
  out.length = g.alignment.length();
  if (g.irregularities.empty()) return out;
  const double ds = g.irregularities.ds();
  const auto& first = g.irregularities.samples(track::Channel::Vertical);
  const size_t n = first.size();
  const size_t stride = std::max<size_t>(1, (n + max_points - 1) / std::max<size_t>(max_points, 1));
  for (size_t i = 0; i < n; i += stride) out.s.push_back(g.irregularities.start() + ds * static_cast<double>(i));
  if (g.target) out.spectrum = g.target->name();
  const double W_lo = 2 * std::numbers::pi / g.band.wavelength_max, W_hi = 2 * std::numbers::pi / g.band.wavelength_min;
  for (const auto c : track::kChannels) {
    const auto k = static_cast<size_t>(c);
    const auto& x = g.irregularities.samples(c);
    for (size_t i = 0; i < n; i += stride) out.value[k].push_back(x[i]);
    double mean = 0, sq = 0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    for (double v : x) sq += (v - mean) * (v - mean);
    auto& ch = out.channel[k];
    ch.rms_signal = std::sqrt(sq / static_cast<double>(x.size()));
    if (x.size() < 16) continue;
    // Segments of about four longest wavelengths, as the check tool of track-geometry uses.
    const auto segment = static_cast<size_t>(std::ceil(4 * g.band.wavelength_max / ds));
    const track::Spectrum sp = track::welchPsd(x, ds, segment);
    for (size_t j = 1; j < sp.omega.size(); ++j) {
      if (g.target && (sp.omega[j] < W_lo || sp.omega[j] > W_hi)) continue;
      if (!(sp.psd[j] > 0)) continue;
      ch.omega.push_back(sp.omega[j]);
      ch.psd_signal.push_back(sp.psd[j]);
      if (g.target) ch.psd_target.push_back((*g.target)(c, sp.omega[j]));
    }
    if (g.target) ch.rms_target = std::sqrt(g.target->bandVariance(c, W_lo, W_hi));
  }
  return out;
}

RouteIrregularityPlot::RouteIrregularityPlot() {
  view_->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view_->GetScene()->AddItem(matrix_);
  matrix_->SetSize(vtkVector2i(2, 1));
  matrix_->SetBorders(78, 50, 24, 30);
  matrix_->SetGutter(vtkVector2f(96.0f, 30.0f));
  signal_chart_ = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(0, 0)));
  psd_chart_ = vtkChartXY::SafeDownCast(matrix_->GetChart(vtkVector2i(1, 0)));
  for (auto* chart : {signal_chart_.Get(), psd_chart_.Get()}) {
    styleChartTitle(chart);
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(12);
    chart->GetLegend()->GetBrush()->SetColor(255, 255, 255, 220);
  }
  signal_chart_->SetTitle("Irregularities along the route");
  styleChartAxis(signal_chart_->GetAxis(vtkAxis::BOTTOM), "s [m]");
  styleChartAxis(signal_chart_->GetAxis(vtkAxis::LEFT), "irregularity [mm]");
  for (size_t k = 0; k < 4; ++k) {
    signal_[k] = makeXYTable("s", kChannelTitle[k]);
    addLine(signal_chart_, signal_[k], kChannelColour[k], 1.2f)->SetVisible(false);
  }
  psd_chart_->SetTitle("PSD");
  styleChartAxis(psd_chart_->GetAxis(vtkAxis::BOTTOM), "wavenumber [rad/m]");
  styleChartAxis(psd_chart_->GetAxis(vtkAxis::LEFT), "PSD [m^2/(rad/m)]");
  psd_chart_->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  psd_chart_->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  psd_signal_ = makeXYTable("omega", "generated (Welch)");
  psd_target_ = makeXYTable("omega", "target");
  addLine(psd_chart_, psd_signal_, kRouteBlue, 1.5f)->SetVisible(false);
  vtkPlot* target = addLine(psd_chart_, psd_target_, kRouteBlack, 2.5f);
  target->GetPen()->SetLineType(vtkPen::DASH_LINE);
  target->SetVisible(false);
}

RouteIrregularityPlot::~RouteIrregularityPlot() = default;

vtkRenderer* RouteIrregularityPlot::renderer() const {
  return view_->GetRenderer();
}

void RouteIrregularityPlot::clear() {
  setData({});
}

void RouteIrregularityPlot::setData(const IrregularityPlotData& data) {
  data_ = data;
  double lo = 0, hi = 0;
  for (size_t k = 0; k < 4; ++k) {
    std::vector<double> mm(data.value[k].size());
    for (size_t i = 0; i < mm.size(); ++i) {
      mm[i] = 1e3 * data.value[k][i];
      lo = std::min(lo, mm[i]);
      hi = std::max(hi, mm[i]);
    }
    setXY(signal_[k], data.s, mm);
    signal_chart_->GetPlot(static_cast<vtkIdType>(k))->SetVisible(mm.size() >= 2);
  }
  auto* bottom = signal_chart_->GetAxis(vtkAxis::BOTTOM);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(0.0, data.s.empty() ? 1.0 : std::max(data.s.back(), 1.0));
  const double span = std::max(hi - lo, 1e-3);
  auto* left = signal_chart_->GetAxis(vtkAxis::LEFT);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(lo - 0.1 * span, hi + 0.25 * span);  // room for the legend
  left->AutoScale();
  signal_chart_->SetShowLegend(!data.s.empty());
  signal_chart_->Update();
  updateSpectrum();
}

void RouteIrregularityPlot::setChannel(track::Channel channel) {
  channel_ = channel;
  updateSpectrum();
}

void RouteIrregularityPlot::updateSpectrum() {
  const auto k = static_cast<size_t>(channel_);
  const auto& ch = data_.channel[k];
  setXY(psd_signal_, ch.omega, ch.psd_signal);
  setXY(psd_target_, ch.omega, ch.psd_target);
  psd_chart_->GetPlot(0)->SetVisible(ch.omega.size() >= 2);
  psd_chart_->GetPlot(1)->SetVisible(ch.psd_target.size() >= 2);
  psd_chart_->SetShowLegend(ch.omega.size() >= 2);
  std::string title = fmt::format("PSD of the {}", kChannelTitle[k]);
  if (!data_.s.empty()) {
    title += fmt::format(": RMS {:.2f} mm", 1e3 * ch.rms_signal);
    if (!data_.spectrum.empty()) title += fmt::format(" (target {:.2f} mm)", 1e3 * ch.rms_target);
  }
  psd_chart_->SetTitle(title);
  // Fixed decades around the data, so that both curves share readable log axes.
  double x0 = 1e-2, x1 = 10, y0 = 1e-9, y1 = 1e-5;
  if (ch.omega.size() >= 2) {
    x0 = ch.omega.front();
    x1 = ch.omega.back();
    y0 = *std::min_element(ch.psd_signal.begin(), ch.psd_signal.end());
    y1 = *std::max_element(ch.psd_signal.begin(), ch.psd_signal.end());
    for (double v : ch.psd_target)
      if (v > 0) {
        y0 = std::min(y0, v);
        y1 = std::max(y1, v);
      }
  }
  auto* bottom = psd_chart_->GetAxis(vtkAxis::BOTTOM);
  auto* left = psd_chart_->GetAxis(vtkAxis::LEFT);
  bottom->SetBehavior(vtkAxis::FIXED);
  left->SetBehavior(vtkAxis::FIXED);
  bottom->SetUnscaledRange(std::pow(10.0, std::floor(std::log10(x0))), std::pow(10.0, std::ceil(std::log10(x1))));
  left->SetUnscaledRange(std::pow(10.0, std::floor(std::log10(y0))), std::pow(10.0, std::ceil(std::log10(y1)) + 0.5));
  psd_chart_->Update();
}

}  // namespace railflex::scene
