// Tests of the FE commands of the railflex command line (app/cli/cmd_modal.cpp, cmd_reduce.cpp,
// cmd_wheelset_mesh.cpp), run as a user runs them, as a separate process:
// * `modal --json` on a solid round shaft (L = 1 m, D = 0.1 m, revolved hex8i mesh written to .inp)
//   against Timoshenko beam theory and the elementary torsion formula (tests/core/fe/timoshenko_reference.h;
//   Timoshenko, Vibration Problems in Engineering), free and clamped, with the mesh's honest tolerance
//   (measured in tests/core/fe/shaft_validation.cpp: bending +0.3..0.9 %, torsion 0.03 %);
// * `modal` on imported FE-tool data (fixtures of tests/data/fe/<format>/, made by their make_fixture.py
//   with CalculiX, pyNastran, pyuff and scipy) against CalculiX's own frequencies;
// * `reduce` writes a .rfmodal that reads back; `wheelset-mesh` writes .inp and .vtu;
// * bad input exits with code 2 and names the file and line.
#include <array>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/fe/import/calculix.h"
#include "core/fe/mesh_export.h"
#include "core/fe/plane_mesh.h"
#include "core/fe/revolve.h"
#include "core/fe/rfmodal.h"
#include "core/fe/timoshenko_reference.h"
#include "test_support.h"

namespace fs = std::filesystem;
using railflex::testing::binaryDir;
using railflex::testing::scratchDir;
using railflex::testing::sourceDir;

namespace {

struct Result {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

Result runCli(const std::string& args) {
  const auto err_file = fs::temp_directory_path() / fmt::format("railflex_fe_cli_{}.err", ::getpid());
  const std::string command = (binaryDir() / "bin" / "railflex").string() + " " + args + " 2> " + err_file.string();
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  fs::remove(err_file);
  return r;
}

std::string fixture(const std::string& relative) {
  return (sourceDir() / "tests" / "data" / "fe" / relative).string();
}

constexpr double kLength = 1.0, kRadius = 0.05, kE = 2.1e11, kNu = 0.3, kRho = 7850;

// The shaft of tests/core/fe/shaft_validation.cpp (40 x 4 cells, 10 deg), as a CalculiX deck.
fs::path writeShaft(const fs::path& dir) {
  using namespace railflex::fe;
  const auto mesh =
      revolve(rectanglePlaneMesh(0, kLength, 0, kRadius, 40, 4), RevolveOptions{10.0 * std::numbers::pi / 180});
  const auto file = dir / "shaft.inp";
  writeInp(file, mesh, InpOptions{});
  return file;
}

// The 36-gon section the mesh models (as in shaft_validation.cpp).
railflex::fe::test::BeamSection shaftSection() {
  const int n = 36;
  const double a = 2 * std::numbers::pi / n;
  const double A = 0.5 * n * kRadius * kRadius * std::sin(a);
  const double I = n * std::pow(kRadius, 4) * std::sin(a) * (2 + std::cos(a)) / 24.0;
  return {kE, kE / (2 * (1 + kNu)), kRho, A, I, 6 * (1 + kNu) / (7 + 6 * kNu), kLength};
}

// The frequency of `f` nearest `reference`, relative to it, minus 1.
double nearestRelative(const std::vector<double>& f, double reference) {
  double best = 1e9;
  for (double v : f)
    if (std::abs(v / reference - 1) < std::abs(best)) best = v / reference - 1;
  return best;
}

nlohmann::json parseJson(const Result& r) {
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  return nlohmann::json::parse(r.out, nullptr, false);
}

std::vector<double> frequencies(const nlohmann::json& j) {
  return j.at("frequencies").get<std::vector<double>>();
}

TEST(FeCli, ModalJsonReproducesTimoshenkoShaftFreeFree) {
  using railflex::fe::test::BeamSupport;
  const auto dir = scratchDir();
  const auto shaft = writeShaft(dir);
  const auto j = parseJson(runCli("modal " + shaft.string() + " --modes 16 --json"));
  ASSERT_TRUE(j.is_object());
  // Schema of issue 4 item 8.
  for (const char* key : {"frequencies", "rigid_modes", "nodes", "elements", "dofs"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["frequencies"].is_array());
  EXPECT_EQ(j["rigid_modes"].get<int>(), 6);
  EXPECT_EQ(j["dofs"].get<int>(), 3 * j["nodes"].get<int>());
  const auto f = frequencies(j);
  ASSERT_EQ(f.size(), 16u);
  const auto s = shaftSection();
  const auto bending = railflex::fe::test::timoshenkoBendingHz(s, BeamSupport::FreeFree, 2);
  // First bending pair (modes 7, 8): the mesh is +0.29 % stiff (shaft_validation.cpp); 1 % tolerance.
  EXPECT_NEAR(f[6] / bending[0], 1.0, 0.01);
  EXPECT_NEAR(f[7] / bending[0], 1.0, 0.01);
  EXPECT_LT(std::abs(nearestRelative(f, bending[1])), 0.01);
  // First torsion mode, G J / (rho J): 0.03 % in the validation; 0.2 % tolerance.
  EXPECT_LT(std::abs(nearestRelative(f, railflex::fe::test::rodHz(s.G, kRho, kLength, BeamSupport::FreeFree, 1))),
            0.002);
}

TEST(FeCli, ModalClampedShaft) {
  using railflex::fe::test::BeamSupport;
  const auto dir = scratchDir();
  const auto shaft = writeShaft(dir);
  const auto j = parseJson(runCli("modal " + shaft.string() + " --clamp end0 --modes 6 --json"));
  EXPECT_EQ(j["rigid_modes"].get<int>(), 0);
  EXPECT_GT(j["fixed_dofs"].get<int>(), 0);
  const auto f = frequencies(j);
  const auto bending = railflex::fe::test::timoshenkoBendingHz(shaftSection(), BeamSupport::ClampedFree, 1);
  // Clamped-free first bending: +0.71 % in the validation (the solid clamp also holds the Poisson
  // contraction); 1 % tolerance.
  EXPECT_NEAR(f[0] / bending[0], 1.0, 0.01);
  EXPECT_NEAR(f[1] / bending[0], 1.0, 0.01);
  // An unknown set is an input error naming the sets the mesh has.
  const auto bad = runCli("modal " + shaft.string() + " --clamp nowhere");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("no node set \"nowhere\"; the mesh has: "), std::string::npos) << bad.err;
}

TEST(FeCli, ModalReproducesCalculixOnAnUnseenMesh) {
  // A hollow tube (L = 0.8 m, radii 0.02/0.06 m, 16 x 2 cells, 20 deg): C3D8 in ccx 2.20 against
  // `railflex modal --element hex8`; the criterion is 0.5 %.
  if (std::system("command -v ccx > /dev/null 2>&1") != 0) GTEST_SKIP() << "ccx not installed";
  using namespace railflex::fe;
  const auto dir = scratchDir();
  const auto mesh =
      revolve(rectanglePlaneMesh(0, 0.8, 0.02, 0.06, 16, 2), RevolveOptions{20.0 * std::numbers::pi / 180});
  InpOptions o;
  o.formulation = HexFormulation::Standard;
  o.material = {kE, kNu, kRho};
  o.frequency_modes = 16;
  writeInp(dir / "tube.inp", mesh, o);
  ASSERT_EQ(std::system(("cd '" + dir.string() + "' && OMP_NUM_THREADS=1 ccx -i tube > tube.log 2>&1").c_str()), 0);
  const auto ccx = io::readCalculixDatFrequencies(dir / "tube.dat");
  const auto j = parseJson(runCli("modal " + (dir / "tube.inp").string() + " --element hex8 --modes 16 --json"));
  const auto f = frequencies(j);
  ASSERT_EQ(f.size(), 16u);
  EXPECT_EQ(j["rigid_modes"].get<int>(), 6);
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(f[i] / ccx[i], 1.0, 0.005) << "mode " << i + 1;
}

// Elastic frequencies 7..16 against CalculiX's own *FREQUENCY result for the bar (7 digits).
void expectCcxBarFrequencies(const nlohmann::json& j) {
  const auto ccx = railflex::fe::io::readCalculixDatFrequencies(fixture("calculix/bar_modes.dat"));
  const auto f = frequencies(j);
  ASSERT_GE(f.size(), 16u);
  for (int i = 6; i < 16; ++i) EXPECT_NEAR(f[i] / ccx[i], 1.0, 2e-6) << "mode " << i + 1;
}

TEST(FeCli, ModalWithImportedMatricesReproducesCalculix) {
  for (const auto& args : {"calculix/bar.inp --stiffness-matrix " + fixture("calculix/bar.sti") + " --mass-matrix " +
                               fixture("calculix/bar.mas"),
                           "abaqus/bar.inp --format abaqus --stiffness-matrix " + fixture("abaqus/bar_STIF1.mtx") +
                               " --mass-matrix " + fixture("abaqus/bar_MASS1.mtx"),
                           "ansys/bar.cdb --stiffness-matrix " + fixture("ansys/bar_K.hb") + " --mass-matrix " +
                               fixture("ansys/bar_M.hb")}) {
    const auto j = parseJson(runCli("modal " + fixture("") + args + " --modes 16 --json"));
    EXPECT_EQ(j["stiffness"], "imported") << args;
    EXPECT_EQ(j["mass"], "imported") << args;
    EXPECT_EQ(j["nodes"].get<int>(), 99);
    expectCcxBarFrequencies(j);
  }
}

TEST(FeCli, ModalChecksImportedModes) {
  // NASTRAN large field + punch modes; RailFlex's hex8 is the element of the fixture's modes.
  const auto j = parseJson(runCli("modal " + fixture("nastran/bar_large.bdf") + " --shapes " +
                                  fixture("nastran/bar.pch") + " --element hex8 --modes 16 --json"));
  expectCcxBarFrequencies(j);
  ASSERT_TRUE(j.contains("imported_modes"));
  EXPECT_EQ(j["imported_modes"]["count"].get<int>(), 16);
  EXPECT_LT(j["imported_modes"]["mass_normalization_error"].get<double>(), 1e-5);
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"];
  // UNV, format by extension, modes from the file itself, one rod skipped with a warning.
  const auto u = parseJson(runCli("modal " + fixture("unv/bar_2414.unv") + " --element hex8 --modes 16 --json"));
  expectCcxBarFrequencies(u);
  EXPECT_EQ(u["imported_modes"]["count"].get<int>(), 10);
  EXPECT_LT(u["imported_modes"]["mass_normalization_error"].get<double>(), 2e-4);
  ASSERT_EQ(u["warnings"].size(), 1u);
  // CalculiX .frd modes against CalculiX's own matrices.
  const auto c = parseJson(runCli("modal " + fixture("calculix/bar_modes.inp") + " --stiffness-matrix " +
                                  fixture("calculix/bar.sti") + " --mass-matrix " + fixture("calculix/bar.mas") +
                                  " --dof-map " + fixture("calculix/bar.dof") + " --shapes " +
                                  fixture("calculix/bar_modes.frd") + " --modes 16 --json"));
  EXPECT_EQ(c["imported_modes"]["count"].get<int>(), 16);
  EXPECT_LT(c["imported_modes"]["mass_normalization_error"].get<double>(), 1e-4);
  // The stiffness alone: a warning that RailFlex's own mass is used.
  const auto k = runCli("modal " + fixture("calculix/bar.inp") + " --stiffness-matrix " + fixture("calculix/bar.sti") +
                        " --element hex8 --modes 8 --json");
  EXPECT_EQ(k.code, 0);
  EXPECT_NE(k.err.find("warning: no mass matrix given"), std::string::npos) << k.err;
}

// --units: the Patran deck in inches (tests/data/fe/nastran/fsi.bdf, MAT1 1.+7 psi) gives the same
// frequencies whatever the units; a reduction in other units is another body (new hash) with its mass in
// kg and its units in the provenance; an unknown name lists the accepted ones.
TEST(FeCli, UnitsOption) {
  const auto deck = fixture("nastran/fsi.bdf");
  const auto inches = parseJson(runCli("modal " + deck + " --units in-lbf-s --modes 10 --json"));
  const auto plain = parseJson(runCli("modal " + deck + " --modes 10 --json"));
  EXPECT_EQ(inches["units"], "in-lbf-s");
  EXPECT_EQ(inches["nodes"], 27);
  const auto fi = frequencies(inches), fp = frequencies(plain);
  ASSERT_EQ(fi.size(), 10u);
  for (size_t i = 6; i < 10; ++i) EXPECT_NEAR(fi[i] / fp[i], 1.0, 1e-9) << i;
  // The bar (MAT1 7850, 1 m = 1e3 mm long) read as mm-t-s: 78.5 t of mass, 78.5e3 kg.
  const auto dir = scratchDir();
  const auto reduce = [&](const std::string& units) {
    return parseJson(runCli("reduce " + fixture("nastran/bar_free.bdf") + " --interface SPC1_1 --modes 4 --units " +
                            units + " --out " + (dir / "bar.rfmodal").string() + " --json"));
  };
  const auto si = reduce("m-kg-s"), mm = reduce("mm-t-s");
  EXPECT_FALSE(mm["reused"].get<bool>());
  EXPECT_NE(si["input_hash"], mm["input_hash"]);
  EXPECT_NEAR(si["mass"].get<double>() / 78.5, 1.0, 1e-12);
  EXPECT_NEAR(mm["mass"].get<double>() / 78.5e3, 1.0, 1e-12);
  EXPECT_NE(railflex::fe::readRfmodal(dir / "bar.rfmodal").provenance.find("\"source_units\":\"mm-t-s\""),
            std::string::npos);
  const auto bad = runCli("modal " + deck + " --units mm-N-s");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--units: unknown unit system \"mm-N-s\"; expected one of m-kg-s, mm-t-s, mm-kg-ms, "
                         "in-lbf-s"),
            std::string::npos)
      << bad.err;
  const auto wheelset = runCli("modal " + fixture("wheelset_coarse.json") + " --units mm-t-s");
  EXPECT_EQ(wheelset.code, 2);
  EXPECT_NE(wheelset.err.find("a wheelset file is in SI"), std::string::npos) << wheelset.err;
}

TEST(FeCli, ReduceWritesAnRfmodalThatReadsBack) {
  const auto dir = scratchDir();
  const auto out = dir / "bar.rfmodal";
  const auto run = [&] {
    return runCli("reduce " + fixture("calculix/bar.inp") + " --interface X0,X1 --stiffness-matrix " +
                  fixture("calculix/bar.sti") + " --mass-matrix " + fixture("calculix/bar.mas") +
                  " --modes 6 --compare-full --out " + out.string() + " --json");
  };
  const auto j = parseJson(run());
  EXPECT_FALSE(j["reused"].get<bool>());
  const auto body = railflex::fe::readRfmodal(out);
  const auto f = frequencies(j);
  EXPECT_EQ(body.H.cols(), j["modes"].get<int>());
  EXPECT_EQ(static_cast<int>(f.size()), 6 + 12 - 6);  // 6 fixed-interface + 12 interface DOFs - 6 rigid
  for (size_t i = 0; i < f.size(); ++i) EXPECT_DOUBLE_EQ(body.frequencies_hz[static_cast<Eigen::Index>(i)], f[i]);
  EXPECT_EQ(body.mesh.nodeCount(), 99);
  EXPECT_NEAR(body.mass, 7850 * 0.01, 1e-9);  // 1 m x 0.1 m x 0.1 m steel, from the imported mass matrix
  // Craig-Bampton lies above the full model (Rayleigh-Ritz); lowest mode within 1 %.
  const auto full = j["full_model_frequencies"].get<std::vector<double>>();
  EXPECT_GE(f[0], full[0] * (1 - 1e-9));
  EXPECT_NEAR(f[0] / full[0], 1.0, 0.01);
  // The same inputs again: reused.
  EXPECT_TRUE(parseJson(run())["reused"].get<bool>());
  // Every mesh format reduces: the UNV bar (groups X0, X1) with RailFlex's hex8, consistent mass, gives
  // the same body as the CalculiX matrices (equal to round-off for bricks).
  const auto unv = parseJson(runCli("reduce " + fixture("unv/bar_55.unv") +
                                    " --interface X0,X1 --element hex8 --mass consistent --modes 6 --out " +
                                    (dir / "unv.rfmodal").string() + " --json"));
  const auto fu = frequencies(unv);
  ASSERT_EQ(fu.size(), f.size());
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(fu[i] / f[i], 1.0, 1e-8) << i;
  // NASTRAN (interface: the SPC1 set) and ANSYS (node component) meshes.
  EXPECT_EQ(runCli("reduce " + fixture("nastran/bar_small.bdf") + " --interface SPC1_1 --modes 4 --out " +
                   (dir / "nas.rfmodal").string())
                .code,
            0);
  EXPECT_EQ(runCli("reduce " + fixture("ansys/bar.cdb") + " --interface X0,X1 --modes 4 --out " +
                   (dir / "cdb.rfmodal").string())
                .code,
            0);
  // Matrices that hold DOFs fixed cannot be reduced.
  const auto clamped = runCli("reduce " + fixture("abaqus/bar.inp") + " --interface X0,X1 --stiffness-matrix " +
                              fixture("abaqus/bar_clamped_STIF1.mtx") + " --out " + (dir / "x.rfmodal").string());
  EXPECT_EQ(clamped.code, 2);
  EXPECT_NE(clamped.err.find("27 DOFs fixed"), std::string::npos) << clamped.err;
}

// A wheelset file takes the tread static correction by default (12 residual attachment vectors more,
// recorded in the file), --static-correction none reduces as before; a mesh file takes none by default and
// refuses tread, naming the option.
TEST(FeCli, ReduceAddsTheStaticCorrectionForWheelsets) {
  const auto dir = scratchDir();
  auto geometry = nlohmann::json::parse(std::ifstream(sourceDir() / "examples" / "elastic-wheelset-geometry.json"));
  geometry["mesh"]["element_size"] = 0.08;
  geometry["mesh"]["d_alpha"] = std::numbers::pi / 6;
  const auto wheelset = dir / "tiny-wheelset.json";
  std::ofstream(wheelset) << geometry.dump(2);
  const std::string reduce = "reduce " + wheelset.string() + " --interface journal_left,journal_right --modes 4 ";
  const auto tread = parseJson(runCli(reduce + "--out " + (dir / "tread.rfmodal").string() + " --json"));
  EXPECT_EQ(tread["static_correction"], "tread");
  EXPECT_EQ(tread["correction_vectors"], 12);
  EXPECT_EQ(tread["modes"], 4 + 12 - 6 + 12);
  const auto body = railflex::fe::readRfmodal(dir / "tread.rfmodal");
  EXPECT_EQ(body.static_correction, "tread");
  EXPECT_EQ(body.correction_vectors, 12);
  EXPECT_EQ(body.stress_modes.size(), 22u);
  const auto none =
      parseJson(runCli(reduce + "--static-correction none --out " + (dir / "none.rfmodal").string() + " --json"));
  EXPECT_EQ(none["static_correction"], "none");
  EXPECT_EQ(none["modes"], 4 + 12 - 6);
  // The same frequencies up to the first few: the correction only adds to the set (Rayleigh-Ritz: the
  // larger set's frequencies lie at or below the smaller one's).
  const auto f_tread = frequencies(tread), f_none = frequencies(none);
  for (size_t i = 0; i < f_none.size(); ++i) EXPECT_LE(f_tread[i], f_none[i] * (1 + 1e-9)) << i;
  const auto text = runCli(reduce + "--force --out " + (dir / "tread.rfmodal").string());
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("static correction tread: 12 residual attachment vectors"), std::string::npos) << text.out;
  // A mesh: none by default; tread refused.
  const auto bar = parseJson(runCli("reduce " + fixture("calculix/bar.inp") + " --interface X0,X1 --modes 4 --out " +
                                    (dir / "bar.rfmodal").string() + " --json"));
  EXPECT_EQ(bar["static_correction"], "none");
  EXPECT_EQ(bar["modes"], 4 + 12 - 6);
  const auto refused =
      runCli("reduce " + fixture("calculix/bar.inp") + " --interface X0,X1 --modes 4 --static-correction tread --out " +
             (dir / "bar2.rfmodal").string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("--static-correction"), std::string::npos) << refused.err;
}

TEST(FeCli, WheelsetMeshWritesInpAndVtu) {
  const auto dir = scratchDir();
  const auto inp = dir / "ws.inp", vtu = dir / "ws.vtu";
  const auto a = runCli("wheelset-mesh " + fixture("wheelset_coarse.json") + " --out " + inp.string());
  ASSERT_EQ(a.code, 0) << a.err;
  const auto b = runCli("wheelset-mesh " + fixture("wheelset_coarse.json") + " --out " + vtu.string());
  ASSERT_EQ(b.code, 0) << b.err;
  const auto mesh = railflex::fe::io::readCalculixInp(inp);
  EXPECT_NE(a.out.find(fmt::format("{} nodes", mesh.nodeCount())), std::string::npos) << a.out;
  EXPECT_NE(railflex::fe::findNodeSet(mesh, "journal_left"), nullptr);
  std::ifstream in(vtu);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<VTKFile"), std::string::npos);
  EXPECT_NE(text.find(fmt::format("NumberOfPoints=\"{}\"", mesh.nodeCount())), std::string::npos);
  const auto bad = runCli("wheelset-mesh " + fixture("wheelset_coarse.json") + " --out " + (dir / "ws.stl").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("expected a file name ending in .inp or .vtu"), std::string::npos) << bad.err;
}

TEST(FeCli, BadInputExitsWithCode2AndNamesFileAndLine) {
  const auto dir = scratchDir();
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const auto inp = write("bad.inp", "*NODE\n1, 0, 0, 0\n2, 1, zero, 0\n");
  const auto r1 = runCli("modal " + inp);
  EXPECT_EQ(r1.code, 2);
  EXPECT_NE(r1.err.find(inp), std::string::npos) << r1.err;
  EXPECT_NE(r1.err.find("line 3"), std::string::npos) << r1.err;
  EXPECT_NE(r1.err.find("expected a number for y, got \"zero\""), std::string::npos) << r1.err;
  const auto bdf = write("bad.bdf", "BEGIN BULK\nGRID,1,,0.,0.,0.\nCHEXA,1,1,1,2,3,4,5,6,+\n+,7,8\n");
  const auto r2 = runCli("modal " + bdf);
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.err.find("line 3"), std::string::npos) << r2.err;
  EXPECT_NE(r2.err.find("element 1 refers to GRID 2, which is not defined"), std::string::npos) << r2.err;
  const auto r3 = runCli("modal " + fixture("calculix/bar.inp") + " --stiffness-matrix " +
                         write("bad.sti", "1 1 1.0\n1 2 x\n") + " --dof-map " + fixture("calculix/bar.dof"));
  EXPECT_EQ(r3.code, 2);
  EXPECT_NE(r3.err.find("line 2"), std::string::npos) << r3.err;
  EXPECT_NE(r3.err.find("expected a number for the value, got \"x\""), std::string::npos) << r3.err;
  const auto r4 = runCli("modal " + write("mesh.xyz", "nothing\n"));
  EXPECT_EQ(r4.code, 2);
  EXPECT_NE(r4.err.find("cannot tell the format"), std::string::npos) << r4.err;
  const auto r5 = runCli("reduce " +
                         write("bad.unv",
                               "    -1\n  2411\n         1         1         1         1\n"
                               "   0.0   0.0\n    -1\n") +
                         " --interface A --out " + (dir / "x.rfmodal").string());
  EXPECT_EQ(r5.code, 2);
  EXPECT_NE(r5.err.find("line 4"), std::string::npos) << r5.err;
}

}  // namespace
