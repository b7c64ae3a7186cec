// Kernel diagnostics as input errors: the case asks for something outside
// the model (an observer too near a source, a source Mach number toward it
// near 1, an emission time not found).

#include "acoustics/diagnostics.hpp"

#include <string>

#include "heron/base/error.hpp"

namespace heron {
void CheckDiagnostics(const Case& rc, const std::vector<ObserverOutcome>& outcomes,
                      std::size_t J, const ObserverNamer& name_of) {
  const int H = static_cast<int>(rc.rotors.size());
  for (std::size_t j = 0; j < J; ++j) {
    for (int h = 0; h < H; ++h) {
      const KernelDiagnostics& d = outcomes[j * H + h].diagnostics;
      const Rotor& rotor = rc.rotors[h];
      // Names are built only for an observer that fails (building them for
      // every one cost 7,000 instructions each, serially: measured).
      if (!d.emission_failed && !(d.min_distance < 0.5 * rotor.radius) && !(d.min_doppler <= 0.05) &&
          !d.non_finite) {
        continue;
      }
      const auto [name, where] = name_of(j);
      const std::string who = name + ", rotor " + std::to_string(h + 1);
      if (d.emission_failed) {
        ThrowInputError(where, who + ", station " + std::to_string(d.emission_failed_station + 1),
                        "an emission time (retarded-time iteration converging)", "no convergence");
      }
      if (d.min_distance < 0.5 * rotor.radius) {
        ThrowInputError(where, who + ", station " + std::to_string(d.min_distance_station + 1),
                        "an observer at least 0.5 R = " + FormatDouble(0.5 * rotor.radius, "%.4g") +
                            " m from every blade station (compact sources)",
                        "a distance of " + FormatDouble(d.min_distance, "%.4g") + " m");
      }
      if (d.min_doppler <= 0.05) {
        ThrowInputError(where, who + ", station " + std::to_string(d.min_doppler_station + 1),
                        "a source Mach number toward the observer below 0.95 (the compact "
                        "formulation fails as it approaches 1)",
                        "M_r = " + FormatDouble(1.0 - d.min_doppler, "%.4g"));
      }
      if (d.non_finite) {
        ThrowInputError(where, who, "finite pressure harmonics", "a non-finite value");
      }
    }
  }
}

}  // namespace heron
