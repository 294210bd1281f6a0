// Robustness of the importers (core/fe/import): every fixture of tests/data/fe truncated at many places
// and with single characters overwritten must either import or raise InputError (file and line) —
// never crash or throw anything else.
#include <gtest/gtest.h>

#include <random>

#include "ccx_runner.h"
#include "core/fe/import/import_model.h"
#include "import_fixtures.h"

namespace railflex::fe {
namespace {

using test::fixture;

struct Case {
  std::string mesh, stiffness, shapes;
};

// Imports `request`; returns "" on success or an InputError, else the unexpected exception's text.
std::string importOutcome(const io::ImportRequest& request) {
  try {
    io::importModel(request);
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

TEST(FeImportRobustness, TruncatedAndCorruptedFilesGiveInputErrors) {
  const auto dir = test::freshTempDir("import_fuzz");
  const std::vector<Case> cases = {{"calculix/bar.inp", "calculix/bar.sti", ""},
                                   {"abaqus/bar.inp", "abaqus/bar_MASS1.mtx", ""},
                                   {"nastran/bar_small.bdf", "", "nastran/bar.pch"},
                                   {"nastran/bar_large.bdf", "", ""},
                                   {"nastran/bar_free.bdf", "", ""},
                                   {"ansys/bar.cdb", "ansys/bar_M.hb", ""},
                                   {"unv/bar_55.unv", "", ""},
                                   {"unv/bar_2414.unv", "", ""},
                                   {"calculix/bar_modes.inp", "", "calculix/bar_modes.frd"}};
  std::mt19937 rng(12345);
  const char noise[] = {'x', '-', ',', ' ', '\n', '9', '*', '.'};
  for (const auto& c : cases) {
    // Vary one file at a time; the others are the intact fixtures.
    for (const std::string* varied : {&c.mesh, &c.stiffness, &c.shapes}) {
      if (varied->empty()) continue;
      const auto text = test::readText(fixture(*varied));
      const auto ext = std::filesystem::path(*varied).extension().string();
      for (int trial = 0; trial < 24; ++trial) {
        std::string t = text;
        if (trial < 12) {
          t = t.substr(0, text.size() * static_cast<size_t>(trial) / 12 + rng() % 97);
        } else {
          for (int k = 0; k < 3; ++k) t[rng() % t.size()] = noise[rng() % sizeof(noise)];
        }
        const auto file = dir / ("f" + ext);
        test::writeText(file, t);
        io::ImportRequest r;
        r.mesh = varied == &c.mesh ? file : fixture(c.mesh);
        if (!c.stiffness.empty()) {
          r.stiffness = varied == &c.stiffness ? file : fixture(c.stiffness);
          auto map = fixture(c.stiffness);
          const auto matrix_ext = std::filesystem::path(c.stiffness).extension();
          map.replace_extension(matrix_ext == ".hb" ? ".mapping" : ".dof");
          if (matrix_ext != ".mtx") r.dof_map = map;
        }
        if (!c.shapes.empty()) r.shapes = varied == &c.shapes ? file : fixture(c.shapes);
        EXPECT_EQ(importOutcome(r), "") << *varied << " trial " << trial;
      }
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railflex::fe
