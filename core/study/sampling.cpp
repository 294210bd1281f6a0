#include "core/study/sampling.h"

#include <cmath>
#include <numeric>
#include <random>

namespace railflex::study {
namespace {

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

std::vector<std::vector<double>> latinHypercube(int count, int dimensions, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> points(static_cast<size_t>(count), std::vector<double>(dimensions));
  std::vector<int> strata(static_cast<size_t>(count));
  for (int d = 0; d < dimensions; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    for (int i = count - 1; i > 0; --i) {  // Fisher-Yates with the generator's own draws
      const auto j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
      std::swap(strata[i], strata[j]);
    }
    for (int i = 0; i < count; ++i) points[i][d] = (strata[i] + uniform(rng)) / count;
  }
  return points;
}

std::vector<std::vector<double>> randomSamples(int count, int dimensions, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> points(static_cast<size_t>(count), std::vector<double>(dimensions));
  for (auto& p : points)
    for (auto& u : p) u = uniform(rng);
  return points;
}

std::vector<double> linearPoints(double from, double to, int count) {
  std::vector<double> points;
  if (count == 1) return {from};
  for (int i = 0; i < count; ++i) points.push_back(i == count - 1 ? to : from + (to - from) * i / (count - 1));
  return points;
}

std::vector<double> steppedPoints(double from, double to, double step) {
  std::vector<double> points;
  const double n = std::floor((to - from) / step + 1e-6);
  for (long i = 0; i <= static_cast<long>(n); ++i) points.push_back(from + static_cast<double>(i) * step);
  return points;
}

}  // namespace railflex::study
