// Wall-clock intervals for the summaries a run prints (never for results).
#pragma once

#include <chrono>

namespace heron {

inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace heron
