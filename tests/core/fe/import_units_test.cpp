// Unit systems of imported FE files (core/fe/import/unit_system.*). The bar fixtures in SI (Abaqus deck
// with CalculiX's matrices as .mtx, NASTRAN free-field deck with MAT1 and the SOL 103 punch file) are
// rewritten here in mm-t-s, mm-kg-ms and in-lbf-s, as a tool working in those units would have written
// them (coordinates / L, K / (F/L), M / m, E / (F/L^2), rho / (m/L^3), eigenvalues / T^-2, mass-normalized
// mode shapes x sqrt(m)), with 13 or more significant digits; importing them with the unit system declared
// must give back the SI import. Reference: the SI import itself and the bar's mass rho V = 7850 x 0.01 kg.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/fe/import/import_model.h"
#include "core/fe/import/text_fields.h"
#include "core/fe/import/unit_system.h"
#include "import_fixtures.h"

namespace railflex::fe {
namespace {

using io::UnitSystem;
using test::fixture;

constexpr double kBarMass = 7850 * 1.0 * 0.1 * 0.1;  // rho V [kg]

// `text` with `scale(values)` applied to the numbers from field `first_value` on of every comma-separated
// line for which `wanted(line)` holds (blank fields stay blank, as NaN in `values`).
std::string rewriteCsvLines(const std::string& text, const std::function<bool(const std::string&)>& wanted,
                            const std::function<void(std::vector<double>&)>& scale, size_t first_value) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    if (wanted(line)) {
      auto fields = io::splitFields(line, ',');
      std::vector<double> values;
      for (size_t i = first_value; i < fields.size(); ++i)
        values.push_back(io::trimmed(fields[i]).empty() ? NAN : std::stod(fields[i]));
      scale(values);
      line.clear();
      for (size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) line.push_back(',');
        if (i < first_value)
          line.append(fields[i]);
        else if (!std::isnan(values[i - first_value]))
          line.append(fmt::format("{:.17g}", values[i - first_value]));
      }
    }
    out += line + '\n';
  }
  return out;
}

// The Abaqus deck and .mtx matrices of the bar written in `units`, into `dir`.
void writeAbaqusIn(UnitSystem units, const std::filesystem::path& dir) {
  const auto f = io::unitFactors(units);
  bool in_nodes = false;
  const auto deck = rewriteCsvLines(
      test::readText(fixture("abaqus/bar.inp")),
      [&](const std::string& line) {
        if (!line.empty() && line[0] == '*') in_nodes = io::upperCase(line).rfind("*NODE", 0) == 0;
        return in_nodes && !line.empty() && line[0] != '*';
      },
      [&](std::vector<double>& xyz) {
        for (auto& x : xyz) x /= f.length;
      },
      1);
  test::writeText(dir / "bar.inp", deck);
  // "row node,row dof, column node,column dof,  value": the value is field 4.
  const auto all = [](const std::string& line) { return !line.empty(); };
  test::writeText(dir / "bar_STIF1.mtx", rewriteCsvLines(
                                             test::readText(fixture("abaqus/bar_STIF1.mtx")), all,
                                             [&](std::vector<double>& v) { v[0] /= f.stiffness(); }, 4));
  test::writeText(dir / "bar_MASS1.mtx", rewriteCsvLines(
                                             test::readText(fixture("abaqus/bar_MASS1.mtx")), all,
                                             [&](std::vector<double>& v) { v[0] /= f.mass; }, 4));
}

// The NASTRAN free-field deck (GRID, MAT1) and the punch file of the bar written in `units`, into `dir`.
void writeNastranIn(UnitSystem units, const std::filesystem::path& dir) {
  const auto f = io::unitFactors(units);
  const auto starts = [](const char* card) {
    return [card](const std::string& line) { return line.rfind(card, 0) == 0; };
  };
  auto deck = rewriteCsvLines(
      test::readText(fixture("nastran/bar_free.bdf")), starts("GRID,"),
      [&](std::vector<double>& v) {  // CP (blank), X1, X2, X3
        for (size_t i = 1; i < v.size(); ++i) v[i] /= f.length;
      },
      2);
  deck = rewriteCsvLines(
      deck, starts("MAT1,"),
      [&](std::vector<double>& v) {  // E, G (blank), NU, RHO
        v[0] /= f.stress();
        v[3] /= f.density();
      },
      2);
  test::writeText(dir / "bar.bdf", deck);
  // Punch: eigenvalues in 1/T^2, mass-normalized shapes x sqrt(m); whitespace fields within 72 columns.
  std::istringstream in(test::readText(fixture("nastran/bar.pch")));
  std::string out, line;
  while (std::getline(in, line)) {
    const auto t = io::trimmed(line.substr(0, 72));
    if (t.rfind("$EIGENVALUE", 0) == 0) {
      const auto eq = t.find('='), mode = t.find("MODE");
      const double lambda = std::stod(t.substr(eq + 1, mode - eq - 1)) * f.time * f.time;
      out += fmt::format("$EIGENVALUE = {:.13E}  {}\n", lambda, t.substr(mode));
    } else if (!t.empty() && t[0] != '$' && t.rfind("-CONT-", 0) != 0) {
      const auto w = io::splitWhitespace(t);
      const double s = std::sqrt(f.mass);
      out += fmt::format("{} G {:.13E} {:.13E} {:.13E}\n", w[0], std::stod(w[2]) * s, std::stod(w[3]) * s,
                         std::stod(w[4]) * s);
    } else {
      out += t + '\n';
    }
  }
  test::writeText(dir / "bar.pch", out);
}

std::filesystem::path scratchDir(UnitSystem units) {
  const auto dir = std::filesystem::path(testing::TempDir()) / ("railflex_units_" + io::toString(units));
  std::filesystem::create_directories(dir);
  return dir;
}

double relativeDifference(const SparseMatrix& a, const SparseMatrix& b) {
  return (a - b).norm() / b.norm();
}

// The elastic frequencies (7..16) of K x = lambda M x by the dense solver (round-off level, no iteration
// tolerance between the two imports).
Eigen::VectorXd denseFrequencies(const SparseMatrix& K, const SparseMatrix& M) {
  const Eigen::MatrixXd Kd(K), Md(M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kd, Md);
  return es.eigenvalues().segment(6, 10).cwiseSqrt() / (2 * std::numbers::pi);
}

// Mass along a rigid translation in x: e^T M e with e = 1 on every x DOF [kg].
double translationMass(const SparseMatrix& M) {
  Eigen::VectorXd e = Eigen::VectorXd::Zero(M.rows());
  for (Eigen::Index i = 0; i < e.size(); i += 3) e[i] = 1;
  return e.dot(M * e);
}

class FeImportUnits : public testing::TestWithParam<UnitSystem> {};

TEST_P(FeImportUnits, AbaqusMatricesImportToTheSiOnes) {
  const auto units = GetParam();
  const auto dir = scratchDir(units);
  writeAbaqusIn(units, dir);
  io::ImportRequest si;
  si.mesh = fixture("abaqus/bar.inp");
  si.stiffness = fixture("abaqus/bar_STIF1.mtx");
  si.mass = fixture("abaqus/bar_MASS1.mtx");
  io::ImportRequest file = si;
  file.mesh = dir / "bar.inp";
  file.stiffness = dir / "bar_STIF1.mtx";
  file.mass = dir / "bar_MASS1.mtx";
  file.units = units;
  const auto a = io::importModel(si), b = io::importModel(file);
  // The files really are in other units (guards against a conversion that does nothing).
  io::ImportRequest raw = file;
  raw.units = UnitSystem::MeterKilogramSecond;
  EXPECT_GT(relativeDifference(io::importModel(raw).K, a.K), 0.5);

  ASSERT_EQ(b.mesh.nodeCount(), 99);
  for (int k = 0; k < 99; ++k) EXPECT_LT((b.mesh.nodes[k] - a.mesh.nodes[k]).norm(), 1e-12) << "node " << k;
  EXPECT_DOUBLE_EQ(b.mesh.nodes[98].x(), 1.0);
  EXPECT_LT(relativeDifference(b.K, a.K), 1e-12);
  EXPECT_LT(relativeDifference(b.M, a.M), 1e-12);
  EXPECT_NEAR(translationMass(b.M) / kBarMass, 1.0, 1e-12);
  // The entries agree to an ulp or two; the eigenvalues then agree to that times the condition
  // lambda_max / lambda_i (large for the lowest elastic modes): measured 1.9e-12.
  const auto fa = denseFrequencies(a.K, a.M), fb = denseFrequencies(b.K, b.M);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(fb[i] / fa[i], 1.0, 1e-11) << "mode " << i + 7;
  EXPECT_GT(fa[0], 100.0);  // an elastic mode, not a rigid one
}

TEST_P(FeImportUnits, NastranMaterialMeshAndModesImportToTheSiOnes) {
  const auto units = GetParam();
  const auto dir = scratchDir(units);
  writeNastranIn(units, dir);
  io::ImportRequest si;
  si.mesh = fixture("nastran/bar_free.bdf");
  si.shapes = fixture("nastran/bar.pch");
  io::ImportRequest file;
  file.mesh = dir / "bar.bdf";
  file.shapes = dir / "bar.pch";
  file.units = units;
  const auto a = io::importModel(si), b = io::importModel(file);
  ASSERT_TRUE(b.material.has_value());
  EXPECT_NEAR(b.material->E / 2.1e11, 1.0, 1e-12);
  EXPECT_NEAR(b.material->rho / 7850, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(b.material->nu, 0.3);
  for (int k = 0; k < 99; ++k) EXPECT_LT((b.mesh.nodes[k] - a.mesh.nodes[k]).norm(), 1e-12) << "node " << k;
  // RailFlex's own mass matrix of the converted mesh and material: rho V in kg.
  const auto own = test::barSystem(b.mesh);
  EXPECT_NEAR(translationMass(own.M) / kBarMass, 1.0, 1e-12);
  ASSERT_EQ(b.modeCount(), 16);
  EXPECT_LT((b.modes - a.modes).cwiseAbs().maxCoeff(), 1e-12 * a.modes.cwiseAbs().maxCoeff());
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(b.frequencies_hz[i] / a.frequencies_hz[i], 1.0, 1e-12) << "mode " << i + 1;
  // The converted shapes are mass-normalized in SI (the punch file's 7 digits).
  const auto check = io::checkImport(b, own.K, own.M);
  EXPECT_LT(check.mass_normalization_error, 1e-5);
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(check.rayleigh_hz[i] / b.frequencies_hz[i], 1.0, 1e-5) << "mode " << i + 1;
}

INSTANTIATE_TEST_SUITE_P(Systems, FeImportUnits,
                         testing::Values(UnitSystem::MillimeterTonneSecond, UnitSystem::MillimeterKilogramMillisecond,
                                         UnitSystem::InchPoundForceSecond),
                         [](const testing::TestParamInfo<UnitSystem>& param) {
                           auto name = io::toString(param.param);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(FeImportUnitSystem, FactorsOfTheDerivedUnits) {
  const auto mm_t_s = io::unitFactors(UnitSystem::MillimeterTonneSecond);
  EXPECT_DOUBLE_EQ(mm_t_s.force(), 1.0);      // N
  EXPECT_DOUBLE_EQ(mm_t_s.stress(), 1e6);     // MPa
  EXPECT_DOUBLE_EQ(mm_t_s.density(), 1e12);   // t/mm^3
  EXPECT_DOUBLE_EQ(mm_t_s.stiffness(), 1e3);  // N/mm
  const auto mm_kg_ms = io::unitFactors(UnitSystem::MillimeterKilogramMillisecond);
  EXPECT_DOUBLE_EQ(mm_kg_ms.force(), 1e3);      // kN
  EXPECT_DOUBLE_EQ(mm_kg_ms.stress(), 1e9);     // GPa
  EXPECT_DOUBLE_EQ(mm_kg_ms.density(), 1e9);    // kg/mm^3
  EXPECT_DOUBLE_EQ(mm_kg_ms.frequency(), 1e3);  // 1/ms = kHz
  const auto in_lbf_s = io::unitFactors(UnitSystem::InchPoundForceSecond);
  EXPECT_NEAR(in_lbf_s.force(), 4.4482216152605, 1e-13);           // lbf
  EXPECT_NEAR(in_lbf_s.stress() / 6894.757293168361, 1.0, 1e-14);  // psi
  EXPECT_NEAR(in_lbf_s.mass / 175.12683524647636, 1.0, 1e-14);     // lbf s^2/in
  // Steel: 7850 kg/m^3 is 7.345e-4 lbf s^2/in^4 (the value US decks carry).
  EXPECT_NEAR(7850 / in_lbf_s.density(), 7.345e-4, 5e-7);
}

TEST(FeImportUnitSystem, NamesRoundTripAndUnknownOnesAreListed) {
  for (const auto& name : io::unitSystemNames()) EXPECT_EQ(io::toString(io::parseUnitSystem(name)), name);
  const auto error = test::inputErrorOf([] { io::parseUnitSystem("mm-N-s", "case.json", "/units"); });
  EXPECT_EQ(error,
            "/units: unknown unit system \"mm-N-s\"; expected one of m-kg-s, mm-t-s, mm-kg-ms, in-lbf-s "
            "(length-mass-time of the file)");
}

}  // namespace
}  // namespace railflex::fe
