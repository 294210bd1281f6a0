#include "app/cli/progress_bar.h"

#include <algorithm>

#include <fmt/format.h>

namespace railflex::cli {

namespace {
std::string clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{:02}:{:02}", s / 60, s % 60);
}
}  // namespace

void ProgressBar::update(const Progress& p, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  drawn_ = true;
  if (p.phase == RunPhase::Equilibrium) {
    fmt::print(stderr, "\rstatic equilibrium: iteration {}, residual {:.3g} of the tolerance  wall {}   ",
               p.equilibrium_iterations, p.equilibrium_residual, clock(p.wall_seconds));
    std::fflush(stderr);
    return;
  }
  const double f = std::clamp(p.fraction(), 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(f * kWidth);
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '-');
  const std::string eta = f > 1e-6 ? clock(p.wall_seconds * (1 - f) / f) : "--:--";
  fmt::print(stderr, "\r[{}] {:5.1f}%  t = {:.3f} / {:.3f} s  wall {}  ETA {}  steps {}   ", bar, 100 * f, p.time,
             p.end_time, clock(p.wall_seconds), eta, p.steps);
  std::fflush(stderr);
}

void ProgressBar::finish(const Progress& p) {
  if (!enabled_ || !drawn_) return;
  update(p, true);
  fmt::print(stderr, "\n");
}

}  // namespace railflex::cli
