#include "progress.h"

#include <fmt/format.h>

#include <cstdio>

namespace graphrun {

using Clock = std::chrono::steady_clock;

ProgressReporter::ProgressReporter(bool terminal, bool quiet) : terminal_(terminal), quiet_(quiet) {}
ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::update(const std::string& node, double fraction) {
  if (quiet_) return;
  std::lock_guard lock(mutex_);
  auto now = Clock::now();
  auto [it, fresh] = tracks_.try_emplace(node, Track{now, -1});
  Track& t = it->second;
  double elapsed = std::chrono::duration<double>(now - t.start).count();
  if (elapsed < 0.5) return;  // short nodes show nothing
  fraction = std::min(std::max(fraction, 0.0), 1.0);
  double eta = fraction > 0.01 ? elapsed * (1 - fraction) / fraction : 0;
  if (terminal_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && fraction < 1) return;
    last_draw_ = now;
    int width = 30, filled = int(fraction * width);
    std::string bar(size_t(filled), '#');
    bar.append(size_t(width - filled), '-');
    std::fprintf(stderr, "\r\033[K%-16s [%s] %3d%%  %5.1fs  ETA %4.0fs", node.c_str(), bar.c_str(),
                 int(fraction * 100), elapsed, eta);
    drawn_ = true;
  } else {
    int step = int(fraction * 4);  // a line at each quarter
    if (step <= t.last_step) return;
    t.last_step = step;
    std::fprintf(stderr, "%s: %d%% (%.1fs, ETA %.0fs)\n", node.c_str(), step * 25, elapsed, eta);
  }
}

void ProgressReporter::finish() {
  std::lock_guard lock(mutex_);
  if (drawn_) std::fprintf(stderr, "\r\033[K");
  drawn_ = false;
}

}  // namespace graphrun
