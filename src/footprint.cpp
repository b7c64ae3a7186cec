#include "heron/footprint.hpp"

#include <cmath>
#include <stdexcept>

#include "heron/units.hpp"

namespace heron {

const char* ToString(Mode mode) { return mode == Mode::kExact ? "exact" : "heron1"; }

bool FromString(const std::string& text, Mode& mode) {
  if (text == "exact") { mode = Mode::kExact; return true; }
  if (text == "heron1") { mode = Mode::kHeron1; return true; }
  return false;
}

double SplFromAmplitude(double amplitude_pa) {
  return 20.0 * std::log10(amplitude_pa / std::sqrt(2.0) / kReferencePressurePa);
}

double RotorSpectra::Amplitude(int j, int k) const {
  const std::size_t i = static_cast<std::size_t>(j) * num_harmonics + (k - 1);
  return std::hypot(p_cos_pa[i], p_sin_pa[i]);
}

double RotorSpectra::SplDb(int j, int k) const { return SplFromAmplitude(Amplitude(j, k)); }

Footprint EvaluateFootprint(const RotorCase&, const RunOptions&) {
  throw std::logic_error("EvaluateFootprint: engine under construction");  // TEMPORARY STUB
}

}  // namespace heron
