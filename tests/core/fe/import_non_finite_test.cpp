// NaN and infinities in FE files (issue 15 item 3): every importer's number reader refuses "nan", "inf"
// and their spellings with the line, where the C library (strtod, from_chars, stod) reads them as numbers.
#include <gtest/gtest.h>

#include "core/fe/import/import_model.h"
#include "import_fixtures.h"
#include "test_support.h"

namespace railflex::fe {
namespace {

using test::fixture;

struct Case {
  std::string mesh, stiffness, shapes;  // fixtures; the one named by `varied` gets the bad number
  std::string varied;
  std::string from, to;  // the replacement in that file
  int line;              // where the error must point
};

TEST(FeImportNonFinite, EveryReaderNamesTheLineOfANanOrInfinity) {
  const auto dir = railflex::testing::scratchDir();
  const std::vector<Case> cases = {
      {"calculix/bar.inp", "", "", "calculix/bar.inp", "2, 0.100000,", "2, nan,", 4},
      {"calculix/bar.inp", "", "", "calculix/bar.inp", "2, 0.100000,", "2, -inf,", 4},
      {"abaqus/bar.inp", "abaqus/bar_MASS1.mtx", "", "abaqus/bar_MASS1.mtx", "7.268518518518501e-02", "inf", 1},
      {"nastran/bar_small.bdf", "", "", "nastran/bar_small.bdf", "      .1      0.      0.", "     NaN      0.      0.",
       8},
      {"ansys/bar.cdb", "", "", "ansys/bar.cdb", "  1.0000000000000E-01", "                  inf", 9},
      {"unv/bar_55.unv", "", "", "unv/bar_55.unv", "   1.0000000000000001e-01", "                 infinity", 12},
      {"calculix/bar_modes.inp", "", "calculix/bar_modes.frd", "calculix/bar_modes.frd", " 1.17412E-02-2.21659E-01",
       "         nan-2.21659E-01", 207},
  };
  for (const auto& c : cases) {
    const auto bad = dir / std::filesystem::path(c.varied).filename();
    const auto text = test::replaced(test::readText(fixture(c.varied)), c.from, c.to);
    ASSERT_EQ(text.find("not found>"), std::string::npos) << c.varied << ": " << c.from;
    test::writeText(bad, text);
    io::ImportRequest r;
    r.mesh = c.varied == c.mesh ? bad : fixture(c.mesh);
    if (!c.stiffness.empty()) r.stiffness = c.varied == c.stiffness ? bad : fixture(c.stiffness);
    if (!c.shapes.empty()) r.shapes = c.varied == c.shapes ? bad : fixture(c.shapes);
    const std::string error = test::inputErrorOf([&] { io::importModel(r); });
    EXPECT_EQ(error.rfind("line " + std::to_string(c.line) + ":", 0), 0u) << c.varied << " " << c.to << ": " << error;
  }
}

}  // namespace
}  // namespace railflex::fe
