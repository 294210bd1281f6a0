// railflex campbell MODAL.rfmodal --speeds RAD/S,... [--modes N] [--frame rotating|fixed] [--json]: the
// Campbell diagram of a reduced elastic body, the eigenfrequencies of the free body spinning about its axle
// at each speed, labelled by nodal diameters and followed from speed to speed (core/engine/campbell_study.h,
// docs/methods/campbell.md).
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/command.h"
#include "core/base/error.h"
#include "core/engine/campbell_study.h"
#include "core/fe/rfmodal.h"

namespace railflex::cli {
namespace {

struct Options {
  std::string modal;
  std::vector<std::string> speed_text;
  int modes = -1;
  std::string frame = "rotating";
  bool json = false;
};

// The spin speeds of --speeds: numbers >= 0, finite; an empty list or entry is an error.
std::vector<double> parseSpeeds(const std::vector<std::string>& text) {
  std::vector<double> speeds;
  for (size_t k = 0; k < text.size(); ++k) {
    const std::string& t = text[k];
    char* end = nullptr;
    const double v = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size())
      throw InputError("", "--speeds", fmt::format("speed {} is \"{}\": expected a number [rad/s]", k + 1, t));
    if (!std::isfinite(v) || v < 0)
      throw InputError("", "--speeds",
                       fmt::format("speed {} is {}: expected a spin speed >= 0 rad/s (finite)", k + 1, t));
    speeds.push_back(v + 0.0);  // -0 is 0
  }
  if (speeds.empty()) throw InputError("", "--speeds", "expected at least one spin speed [rad/s]");
  return speeds;
}

std::string curveName(const mbs::CampbellCurve& c, mbs::CampbellFrame frame) {
  if (c.nodal_diameters < 0) return "n = ?";
  std::string s = fmt::format("n = {} {}", c.nodal_diameters, c.family);
  if (c.nodal_diameters > 0 && (frame == mbs::CampbellFrame::Fixed || c.wave != mbs::WaveDirection::Standing))
    s += fmt::format(" {}", c.wave == mbs::WaveDirection::Standing ? "standing" : mbs::toString(c.wave));
  return s;
}

int campbell(const Options& o) {
  const std::vector<double> speeds = parseSpeeds(o.speed_text);
  if (o.modes == 0) throw InputError("", "--modes", "expected at least one mode");
  const fe::ModalBody body = fe::readRfmodal(o.modal);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<engine::CampbellStudy> study;
  try {
    study = std::make_unique<engine::CampbellStudy>(body, o.modes);
  } catch (const InputError& e) {
    throw InputError(o.modal, "", fmt::format("not a usable elastic body: {}", e.what()));
  }
  const auto frame = o.frame == "fixed" ? mbs::CampbellFrame::Fixed : mbs::CampbellFrame::Rotating;
  const auto& h = study->harmonics();
  if (frame == mbs::CampbellFrame::Fixed && !h.available)
    throw InputError(o.modal, "--frame",
                     "the non-rotating frame needs the nodal diameters of the modes (a mesh revolved about the "
                     "axle), and they are not known: " +
                         h.note);
  const mbs::CampbellDiagram d = study->diagram(speeds, frame);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!d.labelled) std::cerr << "note: nodal diameters not known (label -1): " << d.label_note << '\n';
  for (const auto& w : d.warnings) std::cerr << "warning: " << w << '\n';

  if (o.json) {
    nlohmann::json j;
    j["file"] = o.modal;
    j["speeds"] = d.speeds;
    j["frame"] = mbs::toString(frame);
    j["modes_used"] = study->modes();
    j["labelled"] = d.labelled;
    if (!d.labelled) j["label_note"] = d.label_note;
    j["sections"] = h.available ? h.section_count : 0;
    if (h.available) j["ring_mass_fraction"] = h.ring_mass_fraction;
    nlohmann::json modes = nlohmann::json::array();
    for (const auto& c : d.curves) {
      nlohmann::json m;
      m["nodal_diameters"] = c.nodal_diameters;
      m["family"] = c.family;
      m["wave"] = mbs::toString(c.wave);
      m["frequencies"] = c.frequencies_hz;
      if (frame == mbs::CampbellFrame::Fixed) m["rotating_frequencies"] = c.rotating_hz;
      m["min_mac"] = c.min_mac;
      if (d.labelled) m["purity"] = c.purity;
      if (c.from_standing_wave) m["from_standing_wave"] = true;
      bool unstable = false;
      for (double g : c.growth_rate) unstable = unstable || g != 0;
      if (unstable) m["growth_rate"] = c.growth_rate;
      modes.push_back(std::move(m));
    }
    j["modes"] = std::move(modes);
    j["warnings"] = d.warnings;
    j["seconds"] = seconds;
    std::cout << j.dump(1) << '\n';
    return kOk;
  }
  std::cout << fmt::format("{}: {} modes, {} frame, {}\n", o.modal, study->modes(), mbs::toString(frame),
                           d.labelled ? fmt::format("nodal diameters from {} sections", h.section_count)
                                      : std::string("nodal diameters not known"));
  std::string header = fmt::format("{:>5}  {:<28}", "curve", "shape");
  for (double s : d.speeds) header += fmt::format(" {:>10}", fmt::format("{:.4g}", s));
  std::cout << header << "   <- spin speed [rad/s]; frequencies [Hz]\n";
  for (size_t i = 0; i < d.curves.size(); ++i) {
    const auto& c = d.curves[i];
    std::string line = fmt::format("{:5d}  {:<28}", i + 1, curveName(c, frame));
    for (size_t k = 0; k < c.frequencies_hz.size(); ++k)
      line += c.growth_rate[k] > 0 ? fmt::format(" {:>10}", "diverges") : fmt::format(" {:10.3f}", c.frequencies_hz[k]);
    std::cout << line << '\n';
  }
  std::cout << fmt::format("{} curves in {:.3f} s\n", d.curves.size(), seconds);
  return kOk;
}

const RegisterCommand registration{
    "campbell",
    "Campbell diagram of a reduced elastic body (.rfmodal): eigenfrequencies of the free body spinning about its "
    "axle, per mode with its nodal diameters, in the rotating or the non-rotating frame",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("MODAL", o->modal, "Reduced elastic body (.rfmodal, railflex reduce)")->required();
      app.add_option("--speeds", o->speed_text, "Spin speeds about the axle [rad/s], comma-separated, e.g. 0,50,100")
          ->required()
          ->delimiter(',');
      app.add_option("--modes", o->modes, "Use the lowest N modes of the file, as elastic.max_modes (default: all)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--frame", o->frame,
                     "rotating: frequencies in the body frame; fixed: as seen from the non-rotating frame, "
                     "|f_r +- n Omega / 2 pi| (needs a revolved mesh)")
          ->check(CLI::IsMember({"rotating", "fixed"}));
      app.add_flag("--json", o->json,
                   "print JSON {speeds, frame, modes: [{nodal_diameters, family, wave, frequencies, ...}], ...}");
      return [o] { return campbell(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
