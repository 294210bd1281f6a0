// NaN and infinities in the track's CSV tables (issue 15 item 3): measured irregularities and user PSDs
// refuse "nan", "inf" and overflowing numbers with the line and the column.
#include <fstream>

#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/track/irregularity.h"
#include "core/track/psd.h"
#include "test_support.h"

namespace railflex::track {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.issues().at(0).location + ": " + e.issues().at(0).message;
  }
  return "no error";
}

TEST(CsvNonFinite, IrregularityAndPsdTablesNameTheLineOfANanOrInfinity) {
  const auto dir = railflex::testing::scratchDir();
  for (const std::string bad : {"nan", "inf", "-Infinity", "1e999"}) {
    const auto measured = (dir / "measured.csv").string();
    std::ofstream(measured) << "s,vertical\n0,0.001\n1," << bad << "\n2,0.002\n";
    const auto e1 = errorOf([&] { Irregularities::fromCsv(measured, 1.0); });
    EXPECT_EQ(e1.rfind("line 3: column \"vertical\"", 0), 0u) << bad << ": " << e1;
    const auto psd = (dir / "psd.csv").string();
    std::ofstream(psd) << "wavenumber,vertical\n0.1,1e-6\n0.2,1e-7\n" << bad << ",1e-8\n";
    const auto e2 = errorOf([&] { IrregularityPsd::fromCsv(psd); });
    EXPECT_EQ(e2.rfind("line 4: column \"wavenumber\"", 0), 0u) << bad << ": " << e2;
  }
}

}  // namespace
}  // namespace railflex::track
