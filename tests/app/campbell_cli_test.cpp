// Tests of `railflex campbell` (app/cli/cmd_campbell.cpp) run as a user runs it, as a separate process, on
// the coarse elastic wheelset of the engine tests (tests/core/wheelrail/elastic_wheelset_fixture.h) and on
// a non-revolved mesh (the CalculiX bar fixture reduced with `railflex reduce`): the JSON's documented
// shape, the frequencies at zero speed against the .rfmodal's own, forward above backward in the fixed
// frame, --modes, the table, and bad input with exit code 2 naming the file or the option.
#include <array>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/fe/rfmodal.h"
#include "core/wheelrail/elastic_wheelset_fixture.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

Result runCli(const std::string& args) {
  const auto err_file = fs::temp_directory_path() / fmt::format("railflex_campbell_cli_{}.err", ::getpid());
  const std::string command =
      (railflex::testing::binaryDir() / "bin" / "railflex").string() + " " + args + " 2> " + err_file.string();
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

std::string wheelset() {
  return railflex::testing::coarseWheelsetModal().string();
}

TEST(CampbellCli, JsonHasTheDocumentedShape) {
  const auto body = railflex::fe::readRfmodal(wheelset());
  const auto r = runCli("campbell " + wheelset() + " --speeds 0,50,100 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("speeds").get<std::vector<double>>(), (std::vector<double>{0, 50, 100}));
  EXPECT_EQ(j.at("frame"), "rotating");
  EXPECT_EQ(j.at("labelled"), true);
  EXPECT_EQ(j.at("sections"), 24);
  const auto& modes = j.at("modes");
  ASSERT_EQ(modes.size(), static_cast<size_t>(body.H.cols()));
  for (size_t i = 0; i < modes.size(); ++i) {
    const auto& m = modes[i];
    EXPECT_GE(m.at("nodal_diameters").get<int>(), 0);
    EXPECT_NE(m.at("family"), "unknown");
    const auto f = m.at("frequencies").get<std::vector<double>>();
    ASSERT_EQ(f.size(), 3u);
    // Sorted by the frequency at the lowest speed: the .rfmodal's order.
    EXPECT_NEAR(f[0] / body.frequencies_hz[static_cast<Eigen::Index>(i)], 1.0, 1e-6);
    EXPECT_GT(m.at("min_mac").get<double>(), 0.99);
  }
  // The non-rotating frame: each n >= 1 pair as a forward wave above a backward one by about 2 n Omega.
  const auto rf = runCli("campbell " + wheelset() + " --speeds 0,50,100 --frame fixed --json");
  ASSERT_EQ(rf.code, 0) << rf.err;
  const auto jf = nlohmann::json::parse(rf.out);
  EXPECT_EQ(jf.at("frame"), "fixed");
  int pairs = 0;
  for (const auto& fw : jf.at("modes"))
    for (const auto& bw : jf.at("modes"))
      if (fw.at("wave") == "forward" && bw.at("wave") == "backward" &&
          fw.at("nodal_diameters") == bw.at("nodal_diameters") &&
          fw.at("rotating_frequencies")[0] == bw.at("rotating_frequencies")[0]) {
        const double split = fw.at("frequencies")[1].get<double>() - bw.at("frequencies")[1].get<double>();
        EXPECT_GT(split, 0);
        ++pairs;
      }
  EXPECT_GE(pairs, 5);
}

TEST(CampbellCli, TableAndModes) {
  const auto r = runCli("campbell " + wheelset() + " --speeds 0,100 --modes 5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("5 modes, rotating frame, nodal diameters from 24 sections"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("n = 0 torsional"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("n = 1 bending forward"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5 curves in"), std::string::npos) << r.out;
}

TEST(CampbellCli, BadInputExitsWithCode2AndNamesTheFileOrOption) {
  const auto dir = railflex::testing::scratchDir();
  const auto missing = (dir / "missing.rfmodal").string();
  const auto r1 = runCli("campbell " + missing + " --speeds 0,10");
  EXPECT_EQ(r1.code, 2);
  EXPECT_NE(r1.err.find(missing), std::string::npos) << r1.err;
  EXPECT_NE(r1.err.find("file not found"), std::string::npos) << r1.err;
  for (const std::string speeds : {"0,-5", "nan", "0,inf", "\"\"", "fast"}) {
    const auto r = runCli("campbell " + wheelset() + " --speeds " + speeds);
    EXPECT_EQ(r.code, 2) << speeds;
    EXPECT_NE(r.err.find("--speeds"), std::string::npos) << speeds << ": " << r.err;
  }
  const auto r2 = runCli("campbell " + wheelset());
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.err.find("--speeds is required"), std::string::npos) << r2.err;
  const auto r3 = runCli("campbell " + wheelset() + " --speeds 0 --frame inertial");
  EXPECT_EQ(r3.code, 2);
  EXPECT_NE(r3.err.find("--frame"), std::string::npos) << r3.err;
  const auto text = dir / "not-hdf5.rfmodal";
  std::ofstream(text) << "not a modal body\n";
  const auto r4 = runCli("campbell " + text.string() + " --speeds 0");
  EXPECT_EQ(r4.code, 2);
  EXPECT_NE(r4.err.find("not an HDF5 file"), std::string::npos) << r4.err;
}

TEST(CampbellCli, NonRevolvedMeshHasLabelMinusOneAndNoFixedFrame) {
  const auto dir = railflex::testing::scratchDir();
  const auto bar = (dir / "bar.rfmodal").string();
  const auto fixture = (railflex::testing::sourceDir() / "tests/data/fe/calculix/bar_modes.inp").string();
  ASSERT_EQ(runCli("reduce " + fixture + " --interface X0 X1 --modes 6 --out " + bar).code, 0);
  const auto r = runCli("campbell " + bar + " --speeds 0,10 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("note: nodal diameters not known (label -1): the mesh is not revolved"), std::string::npos)
      << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("labelled"), false);
  EXPECT_FALSE(j.at("label_note").get<std::string>().empty());
  for (const auto& m : j.at("modes")) EXPECT_EQ(m.at("nodal_diameters"), -1);
  const auto rf = runCli("campbell " + bar + " --speeds 0,10 --frame fixed");
  EXPECT_EQ(rf.code, 2);
  EXPECT_NE(rf.err.find(bar), std::string::npos) << rf.err;
  EXPECT_NE(rf.err.find("--frame"), std::string::npos) << rf.err;
}

}  // namespace
