#include "core/study/quantity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace railflex::study {

double statistic(std::span<const double> time, std::span<const double> values, const Quantity& quantity) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const size_t n = std::min(time.size(), values.size());
  if (quantity.statistic == Statistic::Value) {
    const double t = quantity.at;
    for (size_t i = 0; i < n; ++i) {
      if (std::abs(time[i] - t) <= 1e-12 * std::max(1.0, std::abs(t))) return values[i];
      if (time[i] > t) {
        if (i == 0) return kNaN;
        const double w = (t - time[i - 1]) / (time[i] - time[i - 1]);
        return values[i - 1] + w * (values[i] - values[i - 1]);
      }
    }
    return kNaN;
  }
  const double from = quantity.from.value_or(-std::numeric_limits<double>::infinity());
  const double to = quantity.to.value_or(std::numeric_limits<double>::infinity());
  double max = -std::numeric_limits<double>::infinity(), min = -max, sum = 0, sum2 = 0;
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (time[i] < from - 1e-12 || time[i] > to + 1e-12 || std::isnan(values[i])) continue;
    const double v = values[i];
    max = std::max(max, v);
    min = std::min(min, v);
    sum += v;
    sum2 += v * v;
    ++count;
  }
  if (count == 0) return kNaN;
  switch (quantity.statistic) {
    case Statistic::Max:
      return max;
    case Statistic::Min:
      return min;
    case Statistic::AbsMax:
      return std::max(std::abs(max), std::abs(min));
    case Statistic::Rms:
      return std::sqrt(sum2 / static_cast<double>(count));
    case Statistic::Mean:
      return sum / static_cast<double>(count);
    case Statistic::Value:
      break;
  }
  return kNaN;
}

std::vector<double> nadalRatio(std::span<const double> fy, std::span<const double> fz, bool left) {
  std::vector<double> ratio(std::min(fy.size(), fz.size()));
  for (size_t i = 0; i < ratio.size(); ++i) {
    const double q = -fz[i];
    ratio[i] = q > 0 ? (left ? fy[i] : -fy[i]) / q : std::numeric_limits<double>::quiet_NaN();
  }
  return ratio;
}

std::vector<double> evaluateQuantities(const results::ResultFile& results, const std::vector<Quantity>& quantities) {
  const auto time = results.read("/time");
  std::vector<double> out;
  out.reserve(quantities.size());
  for (const auto& q : quantities) {
    if (q.derived == "nadal_ratio") {
      const auto paths = q.channels();
      const auto ratio = nadalRatio(results.read(paths[0]), results.read(paths[1]), q.side == "left");
      out.push_back(statistic(time, ratio, q));
    } else {
      out.push_back(statistic(time, results.read(q.channel), q));
    }
  }
  return out;
}

}  // namespace railflex::study
