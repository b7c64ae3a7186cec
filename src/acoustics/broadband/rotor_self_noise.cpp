// The rotor sum of the section self-noise model (formulation in
// heron/acoustics/rotor_self_noise.hpp).
#include "heron/acoustics/rotor_self_noise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "heron/acoustics/acoustics.hpp"
#include "heron/base/units.hpp"
#include "acoustics/broadband/element_frame.hpp"

namespace heron {


RotorSelfNoise RotorSelfNoiseAtObserver(const Rotor& rotor, const BladeAerodynamics& aero,
                                        const Vec3& observer, double c0, double nu,
                                        std::span<const double> band_hz,
                                        const RotorSelfNoiseOptions& options) {
  const int E = aero.elements, A = aero.azimuths, B = rotor.num_blades;
  const std::size_t per_step = static_cast<std::size_t>(E) * static_cast<std::size_t>(A);
  if (E <= 0 || A <= 0 || aero.r_over_R.size() != static_cast<std::size_t>(E) ||
      aero.chord.size() != static_cast<std::size_t>(E) || aero.span.size() != static_cast<std::size_t>(E) ||
      aero.speed.size() != per_step || aero.alpha.size() != per_step)
    throw std::invalid_argument("RotorSelfNoiseAtObserver: BladeAerodynamics arrays do not match elements x azimuths");
  if (!(rotor.omega > 0.0) || !(rotor.radius > 0.0) || rotor.num_blades < 1 || !(c0 > 0.0) || !(nu > 0.0))
    throw std::invalid_argument("RotorSelfNoiseAtObserver: needs Omega, R, c0, nu > 0 and at least one blade");
  if (options.boundary_layer.size() != 1 && options.boundary_layer.size() != static_cast<std::size_t>(E))
    throw std::invalid_argument("RotorSelfNoiseAtObserver: boundary_layer must hold 1 or `elements` entries");

  const int nb = static_cast<int>(band_hz.size());
  RotorSelfNoise out;
  out.bands = nb;
  out.mean_square.assign(static_cast<std::size_t>(kSelfNoiseMechanisms) * nb, 0.0);
  std::vector<double> acc(out.mean_square.size());  // one element and blade over the revolution
  std::vector<double> log_f(band_hz.size());
  for (int i = 0; i < nb; ++i) log_f[i] = band_hz[i] > 0.0 ? std::log10(band_hz[i]) : -1e300;

  const double T = 2.0 * kPi / rotor.omega;
  const double dtau = T / A;  // one azimuth step
  // The revolution of emission centred on the hub's emission time for
  // reception at t = 0, as the tonal evaluator's snapshot.
  const double tau_c = -RetardHub(rotor, observer, c0).tau0;
  const int tip_element = static_cast<int>(
      std::max_element(aero.r_over_R.begin(), aero.r_over_R.end()) - aero.r_over_R.begin());

  SelfNoiseSection s;
  s.c0 = c0;
  s.nu = nu;
  s.te_thickness = options.mechanisms[4] ? options.te_thickness : 0.0;
  s.te_angle = options.te_angle;
  s.tip_alpha_factor = options.tip_alpha_factor;
  s.convection_ratio = options.convection_ratio;
  double ms[kSelfNoiseMechanisms];
  // Per step, the element's spectrum without an observer: the blades pass
  // through the same loads, so each is found once per element.
  std::vector<SelfNoisePrepared> unit(static_cast<std::size_t>(A));

  for (int e = 0; e < E; ++e) {
    const double r = rotor.radius * aero.r_over_R[e];
    s.chord = aero.chord[e];
    s.span = aero.span[e];
    s.boundary_layer = options.boundary_layer.size() == 1 ? options.boundary_layer[0] : options.boundary_layer[e];
    s.tip = (e == tip_element && options.mechanisms[5]) ? options.tip : BladeTip::kNone;
    for (int m = 0; m < A; ++m) {
      const std::size_t k = static_cast<std::size_t>(m) * E + e;
      s.speed = aero.speed[k];
      s.alpha_star = aero.alpha[k];
      unit[m] = PrepareSectionSource(s);
    }
    for (int b = 0; b < B; ++b) {
      const double psi_b = rotor.psi0 + 2.0 * kPi * b / B;
      std::fill(acc.begin(), acc.end(), 0.0);
      double weights = 0.0;
      for (int m = 0; m < A; ++m) {
        // The source time at which blade b is at psi_m, in the centred revolution.
        double tau = (2.0 * kPi * m / A - psi_b) / rotor.omega;
        tau += T * std::round((tau_c - tau) / T);
        const ElementFrame frame = broadband::BladeElementFrame(rotor, r, psi_b, tau, c0);
        broadband::StepEnds ends;
        if (options.step_mean_directivity) {
          const ElementFrame first = broadband::BladeElementFrame(rotor, r, psi_b, tau - 0.5 * dtau, c0);
          const ElementFrame last = broadband::BladeElementFrame(rotor, r, psi_b, tau + 0.5 * dtau, c0);
          ends = broadband::EndsOfStep(first, last, observer.data());
        }
        const broadband::ObserverLine line =
            broadband::LineToObserver(frame, frame.y, observer.data(), c0, options.convection_ratio,
                                      options.step_mean_directivity ? &ends : nullptr);
        if (!line.valid) continue;
        const SelfNoisePrepared prepared = AtObserver(unit[m], line.dh, line.dl, line.distance);
        const double mr = line.mach_r;
        const double shift = options.doppler ? 1.0 - mr : 1.0;  // f_emitted / f_received
        const double w = options.doppler ? 1.0 - mr : 1.0;     // d t / d tau
        weights += w;
        const double log_shift = std::log10(shift);
        for (int i = 0; i < nb; ++i) {
          SectionBandMeanSquareLog(prepared, log_f[i] + log_shift, ms);
          for (int j = 0; j < kSelfNoiseMechanisms; ++j) acc[static_cast<std::size_t>(j) * nb + i] += w * ms[j];
        }
      }
      for (int j = 0; j < kSelfNoiseMechanisms; ++j) {
        if (!options.mechanisms[j]) continue;
        for (int i = 0; i < nb; ++i) {
          const std::size_t idx = static_cast<std::size_t>(j) * nb + i;
          if (weights > 0.0) out.mean_square[idx] += acc[idx] / weights;
        }
      }
    }
  }
  return out;
}

}  // namespace heron
