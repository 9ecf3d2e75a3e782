#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace touchdown::cli {

ProgressLine::ProgressLine(std::string label, bool quiet)
    : label_(std::move(label)),
      active_(!quiet && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()) {}

void ProgressLine::Update(double done, double total, const std::string& unit) {
  if (!active_) return;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = wall > 0 ? done / wall : 0;
  const double eta = rate > 0 ? (total - done) / rate : 0;
  const int e = static_cast<int>(eta);
  std::fprintf(stderr, "\r%s  %.3g / %.3g %s  (%.3g /s)  ETA %d:%02d:%02d   ", label_.c_str(), done,
               total, unit.c_str(), rate, e / 3600, (e / 60) % 60, e % 60);
  std::fflush(stderr);
  shown_ = true;
}

void ProgressLine::Done() {
  if (active_ && shown_) std::fprintf(stderr, "\r%80s\r", "");
}

}  // namespace touchdown::cli
