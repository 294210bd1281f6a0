#pragma once
// Designs of experiments on the unit hypercube: Latin hypercube (one sample in each of `count` equal strata of
// every variable) and plain random sampling, both from a seeded generator whose output is the same on every
// platform (a 64-bit Mersenne twister, uniform numbers from its top 53 bits).
#include <cstdint>
#include <vector>

namespace railflex::study {

// `count` points of `dimensions` coordinates in [0, 1): result[i][d].
std::vector<std::vector<double>> latinHypercube(int count, int dimensions, std::uint64_t seed);
std::vector<std::vector<double>> randomSamples(int count, int dimensions, std::uint64_t seed);

// `count` points evenly from `from` to `to` (both included; one point: `from`).
std::vector<double> linearPoints(double from, double to, int count);
// from, from + step, ... up to `to` (included within a millionth of a step).
std::vector<double> steppedPoints(double from, double to, double step);

}  // namespace railflex::study
