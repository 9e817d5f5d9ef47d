#pragma once
// Progress for long nodes: a redrawn bar with percentage and ETA on a terminal, plain lines otherwise.
#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace graphrun {

class ProgressReporter {
 public:
  ProgressReporter(bool terminal, bool quiet);
  ~ProgressReporter();
  // Thread-safe; called from node kernels.
  void update(const std::string& node, double fraction);
  void finish();

 private:
  struct Track {
    std::chrono::steady_clock::time_point start;
    int last_step = -1;
  };
  bool terminal_, quiet_;
  std::mutex mutex_;
  std::map<std::string, Track> tracks_;
  std::chrono::steady_clock::time_point last_draw_{};
  bool drawn_ = false;
};

}  // namespace graphrun
