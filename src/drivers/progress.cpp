#include "drivers/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>

namespace vawt::drivers {

namespace {
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT flag must be lock-free");

extern "C" void on_sigint(int) {
  if (g_interrupted.exchange(true)) {
    // the second Ctrl-C: the default action, at once
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}
}  // namespace

const std::atomic<bool>& install_interrupt_handler() {
  std::signal(SIGINT, on_sigint);
  return g_interrupted;
}

bool interrupted() {
  return g_interrupted.load();
}

Progress::Progress(std::string label, long total, bool enabled, double work_exponent)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      enabled_(enabled),
      exponent_(work_exponent),
      tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(long done) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < 2.0 && !shown_) return;
  const double frac = static_cast<double>(done) / static_cast<double>(total_);
  const double work_frac = std::pow(frac, exponent_);
  const double eta = work_frac > 0.0 ? elapsed * (1.0 - work_frac) / work_frac : 0.0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int fill = static_cast<int>(frac * kWidth);
    std::fprintf(stderr, "\r%s [%-*.*s] %5.1f %%  %6.1f s elapsed, ETA %6.1f s ", label_.c_str(),
                 kWidth, fill, "##############################", 100.0 * frac, elapsed, eta);
    std::fflush(stderr);
  } else {
    const int decile = static_cast<int>(frac * 10.0);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %3.0f %%, %.1f s elapsed, ETA %.1f s\n", label_.c_str(), 100.0 * frac,
                 elapsed, eta);
  }
  shown_ = true;
}

void Progress::finish() {
  if (!enabled_ || !shown_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) std::fprintf(stderr, "\n");
  std::fprintf(stderr, "%s: done in %.1f s\n", label_.c_str(), elapsed);
}

}  // namespace vawt::drivers
