// Track CSV tables: the input read as measured irregularities (resampled and evaluated), as a user PSD
// (evaluated, integrated and synthesized into irregularities as a run does) and as a route table
// (s, curvature, cant).
#include "core/track/csv_table.h"
#include "core/track/irregularity.h"
#include "core/track/psd.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  const auto path = fuzz::writeInput(data, size, "table.csv");
  fuzz::guarded([&] {
    const auto irr = track::Irregularities::fromCsv(path.string(), 1.0);
    for (double s : {-1.0, 0.0, 0.5, 10.0, 1e3}) (void)irr.evaluate(irr.start() + s);
  });
  fuzz::guarded([&] {
    const auto psd = track::IrregularityPsd::fromCsv(path.string());
    for (int c = 0; c < 4; ++c) {
      const auto channel = static_cast<track::Channel>(c);
      (void)psd(channel, 0.1);
      (void)psd.bandVariance(channel, 2 * 3.141592653589793 / 120.0, 2 * 3.141592653589793);
    }
    (void)track::Irregularities::synthesize(psd, {}, 200.0, 0.25, 1);
  });
  fuzz::guarded([&] {
    const auto t = track::readCsvTable(path, {"s", "curvature", "cant"}, {"s", "curvature", "cant"});
    track::requireIncreasing(t, "s");
  });
  return 0;
}
