#pragma once
/// A one-line progress display on stderr (only when stderr is a terminal and not --quiet):
/// "simulate  0.42 / 1.00 s simulated  (2.1 /s)  ETA 0:00:03".
#include <chrono>
#include <string>

namespace touchdown::cli {

class ProgressLine {
 public:
  ProgressLine(std::string label, bool quiet);
  /// done of total units (e.g. simulated seconds, evaluations).
  void Update(double done, double total, const std::string& unit);
  /// Clears the line.
  void Done();

 private:
  std::string label_;
  bool active_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace touchdown::cli
