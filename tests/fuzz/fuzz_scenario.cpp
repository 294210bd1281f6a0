// Scenario JSON: parse, validate (every field), then build the model as `railflex run` does before its
// first step (engine::Model::load: validation, resource checks, vehicle, track, contact, channels).
#include "core/engine/model.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  const auto path = fuzz::writeInput(data, size, "scenario.json");
  return fuzz::guarded([&] { (void)engine::Model::load(path); });
}
