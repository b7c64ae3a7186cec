#include "heron/case/model_options.hpp"

namespace heron {

const char* ToString(Mode mode) { return mode == Mode::kExact ? "exact" : "heron1"; }

bool FromString(const std::string& text, Mode& mode) {
  if (text == "exact") { mode = Mode::kExact; return true; }
  if (text == "heron1") { mode = Mode::kHeron1; return true; }
  return false;
}

const char* ToString(Terms terms) {
  switch (terms) {
    case Terms::kLoading: return "loading";
    case Terms::kThickness: return "thickness";
    case Terms::kLoadingAndThickness: return "loading,thickness";
    case Terms::kCaseDefault: break;
  }
  return "default";
}

bool FromString(const std::string& text, Terms& terms) {
  if (text == "loading") { terms = Terms::kLoading; return true; }
  if (text == "thickness") { terms = Terms::kThickness; return true; }
  if (text == "loading,thickness" || text == "thickness,loading") {
    terms = Terms::kLoadingAndThickness;
    return true;
  }
  if (text == "default") { terms = Terms::kCaseDefault; return true; }
  return false;
}

void ModelOptions::Validate() const {
  if (as_printed && mode != Mode::kHeron1) {
    throw OptionError("--as-printed", "is only valid with --mode heron1 (it emulates the 1969 program)");
  }
  if (harmonics < 1) throw OptionError("--harmonics", "must be at least 1, found " + std::to_string(harmonics));
  if (samples != 0 && (samples < 16 || samples % 8 != 0)) {
    throw OptionError("--samples", "must be 0 (automatic) or a multiple of 8, at least 16, found " +
                                       std::to_string(samples));
  }
}

}  // namespace heron
