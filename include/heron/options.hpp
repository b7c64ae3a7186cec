// What a run is asked to do, independent of where its results go: the
// algorithm (mode), its discretisation and the worker threads. Every driver
// (heron run, heron sweep, the MPI driver) validates them here, once.
#pragma once

#include <stdexcept>
#include <utility>
#include <string>

namespace heron {

enum class Mode { kExact, kHeron1 };
const char* ToString(Mode mode);
bool FromString(const std::string& text, Mode& mode);

// A rejected option: which one (as on the command line) and why.
class OptionError : public std::invalid_argument {
 public:
  OptionError(std::string option, const std::string& reason)
      : std::invalid_argument(option + " " + reason), option_(std::move(option)), reason_(reason) {}
  const std::string& option() const { return option_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string option_;
  std::string reason_;
};

struct RunOptions {
  Mode mode = Mode::kExact;
  bool as_printed = false;   // heron1 only: emulate the two 1969 defects
  int harmonics = 10;        // exact mode: blade-passage harmonics reported
  int threads = 0;           // 0: all cores
  int samples = 0;           // exact mode: source-time samples per revolution, 0 = automatic

  // Throws OptionError for a combination no run accepts (--as-printed
  // without heron1, harmonics < 1, samples not 0 or a multiple of 8 >= 16,
  // negative threads).
  void Validate() const;
};

}  // namespace heron
