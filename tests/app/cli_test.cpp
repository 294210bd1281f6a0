// Tests of the railflex command line (app/cli): exit codes and messages for good and bad input,
// as a user meets them. The binary is run as a separate process.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/results/result_file.h"
#include "test_support.h"

namespace fs = std::filesystem;
using railflex::testing::binaryDir;
using railflex::testing::exampleScenario;
using railflex::testing::scratchDir;

namespace {
struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result runCli(const std::string& args) {
  const std::string command = (binaryDir() / "bin" / "railflex").string() + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path writeScenario(const fs::path& dir, const std::string& text) {
  const auto file = dir / "case.json";
  std::ofstream(file) << text;
  return file;
}

std::string exampleWith(const std::string& from, const std::string& to) {
  std::ifstream in(exampleScenario());
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}
}  // namespace

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(runCli("--version").code, 0);
  EXPECT_NE(runCli("--version").output.find("railflex 0."), std::string::npos);
  // The linked libraries with their licences, for bug reports (core/base/third_party.cpp).
  EXPECT_NE(runCli("--version").output.find("SUNDIALS (CVODE, IDA) 6.4.1 (BSD-3-Clause)"), std::string::npos);
  for (const char* sub : {"run", "validate", "export", "schema"}) {
    const auto r = runCli(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << sub;
  }
}

// railflex psd on a run of the Klingel example: the lateral motion's PSD peaks at Klingel's frequency
// V / (2 pi sqrt(r0 s / lambda)) (5 m/s, r0 = 0.46 m, s = 0.75 m, lambda = 0.1: 0.428 Hz) within one bin, and
// its rms is the rms of the time signal within 3 %: the 7 s window holds 3 periods, so the 5.12 s segment
// (0.195 Hz bins) weights 2.2 periods by the Hann window (the estimator's Parseval consistency on
// well-resolved signals, 1 %, is checked in tests/core/results/power_spectrum_validation.cpp).
TEST(Cli, PsdOfARunPeaksAtTheKlingelFrequency) {
  const auto dir = scratchDir();
  ASSERT_EQ(runCli("run " + exampleScenario().string() + " --out " + dir.string()).code, 0);
  const auto result = dir / "results.h5";
  ASSERT_TRUE(fs::exists(result)) << "the example writes results.h5";
  const auto r = runCli("psd " + result.string() + " --channel /wheelset1/y --from 1 --resolution 0.2 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["unit"], "m^2/Hz");
  const std::vector<double> f = j["frequency"], psd = j["psd"];
  size_t peak = 1;
  for (size_t k = 1; k < psd.size(); ++k)
    if (psd[k] > psd[peak]) peak = k;
  const double klingel = 5.0 / (2 * M_PI * std::sqrt(0.46 * 0.75 / 0.1));
  EXPECT_NEAR(f[peak], klingel, j["df"].get<double>()) << "peak at " << f[peak] << " Hz";
  const railflex::results::ResultFile file(result);
  const auto t = file.read("/time"), y = file.read("/wheelset1/y");
  double mean = 0, square = 0, n = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 1 - 1e-12) mean += y[i], n += 1;
  mean /= n;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 1 - 1e-12) square += (y[i] - mean) * (y[i] - mean);
  const double rms = std::sqrt(square / n);
  EXPECT_NEAR(j["rms"].get<double>(), rms, 0.03 * rms);
  // Bad input: an unknown channel and a window too short, each named.
  const auto unknown = runCli("psd " + result.string() + " --channel /nope");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("/nope"), std::string::npos) << unknown.output;
  const auto short_window = runCli("psd " + result.string() + " --channel /wheelset1/y --from 7.99");
  EXPECT_EQ(short_window.code, 2);
  EXPECT_NE(short_window.output.find("at least 16"), std::string::npos) << short_window.output;
  const auto both = runCli("psd " + result.string() + " --channel /wheelset1/y --csv --json");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.output.find("--csv"), std::string::npos) << both.output;
  const auto negative = runCli("psd " + result.string() + " --channel /wheelset1/y --resolution -1");
  EXPECT_EQ(negative.code, 2);
  EXPECT_NE(negative.output.find("--resolution"), std::string::npos) << negative.output;
}

// railflex plot: time series and PSD charts as PNG files of the size asked for (the picture itself is pinned
// by tests/ui/scene/channel_chart_render.cpp).
TEST(Cli, PlotWritesTimeAndPsdCharts) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "plot renders: run under xvfb-run";
  const auto dir = scratchDir();
  ASSERT_EQ(runCli("run " + exampleScenario().string() + " --out " + dir.string()).code, 0);
  const auto result = (dir / "results.h5").string();
  auto pngSize = [](const fs::path& png) {  // width and height from the IHDR chunk
    std::ifstream in(png, std::ios::binary);
    std::array<unsigned char, 24> h{};
    in.read(reinterpret_cast<char*>(h.data()), h.size());
    auto be = [&](int i) { return (h[i] << 24) | (h[i + 1] << 16) | (h[i + 2] << 8) | h[i + 3]; };
    return std::pair<int, int>{be(16), be(20)};
  };
  const auto time_png = dir / "y.png", psd_png = dir / "psd.png";
  const auto t = runCli("plot " + result + " --channel /wheelset1/y --channel /wheelset1/z --size 640x400 --out " +
                        time_png.string());
  ASSERT_EQ(t.code, 0) << t.output;
  EXPECT_EQ(pngSize(time_png), std::make_pair(640, 400));
  const auto p = runCli("plot " + result + " --channel /wheelset1/y --psd --from 1 --out " + psd_png.string());
  ASSERT_EQ(p.code, 0) << p.output;
  EXPECT_EQ(pngSize(psd_png), std::make_pair(1200, 700));
  const auto bad = runCli("plot " + result + " --channel /nope --out " + (dir / "x.png").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("/nope"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  // Runs compared: the same channel from two result files in one chart; a missing second file is an error
  // naming it.
  const auto both = dir / "both.png";
  const auto two = runCli("plot " + result + " " + result + " --channel /wheelset1/y --out " + both.string());
  ASSERT_EQ(two.code, 0) << two.output;
  EXPECT_TRUE(fs::exists(both));
  const auto missing = runCli("plot " + result + " " + (dir / "none.h5").string() + " --channel /wheelset1/y --out " +
                              (dir / "y2.png").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("none.h5"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir / "y2.png"));
}

TEST(Cli, RunWritesResultFileAndSaysWhere) {
  const auto dir = scratchDir();
  const auto file = writeScenario(dir, exampleWith("\"end_time\": 8", "\"end_time\": 0.5"));
  const auto r = runCli("run " + file.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("results: " + (dir / "out" / "results.h5").string()), std::string::npos) << r.output;
  railflex::results::ResultFile results(dir / "out" / "results.h5");
  EXPECT_EQ(results.runInfo().status, "completed");
  EXPECT_EQ(fs::path(results.runInfo().scenario_file), fs::absolute(file));

  // The run for ParaView (tests/ui/scene/run_export_validation.cpp checks the fields).
  const auto vtk = runCli("export " + (dir / "out" / "results.h5").string() + " --vtk " + (dir / "vtk").string() +
                          " --from 0.1 --to 0.2 --every 10");
  ASSERT_EQ(vtk.code, 0) << vtk.output;
  EXPECT_NE(vtk.output.find("vtk: " + (dir / "vtk" / "results.pvd").string() + " (3 times; parts wheelset1 rails)"),
            std::string::npos)
      << vtk.output;
  const auto bad =
      runCli("export " + (dir / "out" / "results.h5").string() + " --vtk " + (dir / "vtk").string() + " --every 0");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--every: expected a whole number >= 1, got 0"), std::string::npos) << bad.output;
}

TEST(Cli, ValidateReportsAllErrorsWithPointers) {
  const auto dir = scratchDir();
  auto text = exampleWith("\"mass\": 1500", "\"mass\": -1500, \"colour\": 1");
  const auto file = writeScenario(dir, text);
  const auto r = runCli("validate " + file.string() + " " + exampleScenario().string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/vehicle/wheelsets/0/mass: must be >= 0 kg, <= 10000000 kg, got -1500"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("/vehicle/wheelsets/0/colour: unknown field"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wheelset-klingel.json: valid"), std::string::npos) << r.output;
}

// Each bad input: exit code 2, a message naming the place, and no result file left behind.
TEST(Cli, BadInputsGiveClearMessagesAndNoOutput) {
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"malformed", "{ \"format\": \"railflex-scenario\", ", "line 1, column 34: malformed JSON"},
      {"unknown_field", exampleWith("\"radius\"", "\"radious\""), "/vehicle/wheelsets/0/radious: unknown field"},
      {"wrong_type", exampleWith("\"speed\": 5", "\"speed\": \"5\""), "/simulation/speed: expected a number [m/s]"},
      {"negative_mass", exampleWith("\"mass\": 1500", "\"mass\": -1"), "/vehicle/wheelsets/0/mass: must be >= 0 kg"},
      // A rigid wheelset's mass is required by the model (an elastic one takes its reduced body's).
      {"missing_mass", exampleWith("\"mass\": 1500,", ""),
       "/vehicle/wheelsets/0/mass: a rigid wheelset needs a positive mass"},
      {"missing_required", exampleWith("\"name\": \"wheelset1\",", ""), "missing required field \"name\""},
      {"missing_referenced_file",
       exampleWith("\"wheelsets\": [",
                   "\"bodies\": [{\"name\": \"b\", \"mass\": 1, \"inertia\": [1, 1, 1], "
                   "\"visual\": \"meshes/car.stl\"}], \"wheelsets\": ["),
       "/vehicle/bodies/0/visual: referenced file \"meshes/car.stl\" does not exist"},
  };
  for (const auto& c : cases) {
    const auto dir = scratchDir() / c.name;
    fs::create_directories(dir);
    const auto file = writeScenario(dir, c.text);
    const auto r = runCli("run " + file.string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << c.name << ": the message names the file";
    EXPECT_FALSE(fs::exists(dir / "out" / "results.h5")) << c.name;
  }
}

TEST(Cli, MissingScenarioFile) {
  const auto r = runCli("run /nonexistent/case.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent/case.json: file does not exist"), std::string::npos) << r.output;
}

TEST(Cli, UnwritableOutputFolder) {
  const auto dir = scratchDir();
  std::ofstream(dir / "plainfile") << "x";  // a file where the folder should be (root can write anywhere else)
  const auto r = runCli("run " + exampleScenario().string() + " --out " + (dir / "plainfile" / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("the output folder cannot be created"), std::string::npos) << r.output;
}

TEST(Cli, NumericalFailureSaysWhereAndWhyAndKeepsResults) {
  const auto dir = scratchDir();
  // A tolerance below round-off makes CVODE give up at once.
  const auto file =
      writeScenario(dir, exampleWith("\"output_rate\": 200", "\"output_rate\": 200, \"rtol\": 1e-18, \"atol\": 1e-30"));
  const auto r = runCli("run " + file.string() + " --out " + dir.string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("numerical failure at t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("CVODE"), std::string::npos) << r.output;
  railflex::results::ResultFile results(dir / "results.h5");
  EXPECT_EQ(results.runInfo().status, "failed");
  EXPECT_GE(results.read("/time").size(), 1u);
}

TEST(Cli, InterruptStopsCleanlyAndKeepsResults) {
  const auto dir = scratchDir();
  // Long enough that the interrupt arrives mid-run.
  const auto file = writeScenario(dir, exampleWith("\"end_time\": 8", "\"end_time\": 2000"));
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string exe = (binaryDir() / "bin" / "railflex").string();
    freopen("/dev/null", "w", stdout);
    execl(exe.c_str(), exe.c_str(), "run", file.c_str(), "--out", dir.c_str(), "--quiet", nullptr);
    _exit(127);
  }
  // Wait until the run has written its first flush, then press Ctrl-C.
  for (int i = 0; i < 100 && !fs::exists(dir / "results.h5"); ++i) usleep(50000);
  usleep(1000000);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  railflex::results::ResultFile results(dir / "results.h5");
  EXPECT_EQ(results.runInfo().status, "cancelled");
  EXPECT_GE(results.read("/time").size(), 1u);  // at least the initial sample, whatever the machine load
}

TEST(Cli, TrackOfAScenarioInTrackGeometryValidateAndRun) {
  const auto curve = railflex::testing::sourceDir() / "examples" / "curve-bogie.json";
  // track-geometry reads the scenario's route: 20 + 40 + 300 + 40 + 200 m.
  auto r = runCli("track-geometry " + curve.string() + " --json --ds 10");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"length\": 600"), std::string::npos) << r.output.substr(0, 200);
  // A scenario without a route runs on a straight of its track length.
  r = runCli("track-geometry " + exampleScenario().string() + " --json --ds 50");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"length\": 100"), std::string::npos);
  // A track model the engine cannot run as given: exit 2 with the pointer and the reason.
  const auto dir = scratchDir();
  std::ifstream in(exampleScenario());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find("\"track\": {");
  ASSERT_NE(pos, std::string::npos);
  text.insert(pos + 10, "\"model\": {\"type\": \"elastic\", \"elastic\": {\"sleepers\": 5}}, ");
  const auto file = writeScenario(dir, text);
  r = runCli("validate " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/track/model/elastic/sleepers: the section of 5 sleepers (2.40 m) is too short"),
            std::string::npos)
      << r.output;
  r = runCli("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(dir / "out" / "results.h5"));
}
