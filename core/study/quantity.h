#pragma once
// The quantities of a study evaluated on one run's result file: statistics of a channel (or of the Nadal
// ratio Y/Q of a wheel, derived from the rail force channels) over a time window, or a value at a time.
#include <span>
#include <vector>

#include "core/results/result_file.h"
#include "core/study/study.h"

namespace railflex::study {

// The statistic of `values` (sampled at `time`) over the quantity's window. NaN samples (a derived signal
// where it is undefined) are left out; NaN when no sample is left. Value: linear interpolation at `at`
// (NaN outside the run).
double statistic(std::span<const double> time, std::span<const double> values, const Quantity& quantity);

// Y/Q of a wheel from the force of the wheel on the rail in track axes: Y the lateral force outward on that
// rail (left rail: +fy, right rail: -fy), Q = -fz the vertical load; NaN where Q <= 0 (the wheel is lifted).
std::vector<double> nadalRatio(std::span<const double> fy, std::span<const double> fz, bool left);

// Every quantity of one result file, in order; throws InputError (file, channel) when a channel is missing.
std::vector<double> evaluateQuantities(const results::ResultFile& results, const std::vector<Quantity>& quantities);

}  // namespace railflex::study
