// A progress bar on stderr, redrawn in place.
#pragma once

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace simauv::cli {

class ProgressBar {
 public:
  void Draw(int done, int total) {
    constexpr int kWidth = 40;
    constexpr double kRedraw_s = 0.1;  // at most ten redraws a second, and the last
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total && std::chrono::duration<double>(now - last_).count() < kRedraw_s) return;
    last_ = now;
    const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
    const int filled = static_cast<int>(std::lround(fraction * kWidth));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    fmt::print(stderr, "\r[{}{}] {}/{} cases  {:.1f} s", std::string(filled, '#'),
        std::string(kWidth - filled, '.'), done, total, wall);
    std::fflush(stderr);
    drawn_ = true;
  }
  void Clear() {
    if (drawn_) fmt::print(stderr, "\r{}\r", std::string(72, ' '));
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
  bool drawn_ = false;
};

}  // namespace simauv::cli
