#pragma once
// Every output sample of a run (engine::runModel, the path of the CLI and the GUI), kept in memory by the
// tests that compare runs channel by channel.
#include <span>
#include <vector>

#include "core/engine/run.h"

namespace railflex::testing {

class RunSamples : public engine::RunObserver {
 public:
  void onSample(double t, std::span<const double> values) override {
    times.push_back(t);
    rows.emplace_back(values.begin(), values.end());
  }
  std::vector<double> times;
  std::vector<std::vector<double>> rows;  // channel values in the model's channels() order
};

}  // namespace railflex::testing
