// The rotor sum of broadband self-noise with its observer-independent part
// prepared once (heron/acoustics/rotor_broadband.hpp); the same sum as
// RotorSelfNoiseAtObserver (rotor_self_noise.cpp), term for term.
#include "heron/acoustics/rotor_broadband.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "acoustics/broadband/element_frame.hpp"
#include "heron/acoustics/acoustics.hpp"
#include "heron/acoustics/propagation.hpp"
#include "heron/acoustics/reflection.hpp"
#include "heron/base/units.hpp"

namespace heron {

namespace {

double UnitAmplitude(const SelfNoisePrepared& p, int mechanism) {
  const double amp[kSelfNoiseMechanisms] = {p.amp_p, p.amp_s, p.amp_alpha, p.amp_lbl, p.amp_blunt, p.amp_tip};
  return amp[mechanism];
}

}  // namespace

RotorBroadband PrepareRotorBroadband(const Rotor& rotor, const BladeAerodynamics& aero, double c0, double nu,
                                     std::span<const double> band_hz, const RotorSelfNoiseOptions& options,
                                     int points_per_band) {
  const int E = aero.elements, A = aero.azimuths, B = rotor.num_blades;
  const std::size_t per_step = static_cast<std::size_t>(E) * static_cast<std::size_t>(A);
  if (E <= 0 || A <= 0 || aero.r_over_R.size() != static_cast<std::size_t>(E) ||
      aero.chord.size() != static_cast<std::size_t>(E) || aero.span.size() != static_cast<std::size_t>(E) ||
      aero.speed.size() != per_step || aero.alpha.size() != per_step)
    throw std::invalid_argument("PrepareRotorBroadband: BladeAerodynamics arrays do not match elements x azimuths");
  if (!(rotor.omega > 0.0) || !(rotor.radius > 0.0) || rotor.num_blades < 1 || !(c0 > 0.0) || !(nu > 0.0))
    throw std::invalid_argument("PrepareRotorBroadband: needs Omega, R, c0, nu > 0 and at least one blade");
  if (options.boundary_layer.size() != 1 && options.boundary_layer.size() != static_cast<std::size_t>(E))
    throw std::invalid_argument("PrepareRotorBroadband: boundary_layer must hold 1 or `elements` entries");
  const int nb = static_cast<int>(band_hz.size());
  if (nb < 2 || points_per_band < 0) throw std::invalid_argument("PrepareRotorBroadband: needs two bands or more");
  RotorBroadband t;
  t.rotor = &rotor;
  t.c0 = c0;
  t.convection_ratio = options.convection_ratio;
  t.doppler = options.doppler;
  t.periodic = rotor.theta_dot == 0.0 && rotor.phi_dot == 0.0;
  t.elements = E, t.azimuths = A, t.blades = B, t.bands = nb;
  for (double f : band_hz) {
    if (!(f > 0.0)) throw std::invalid_argument("PrepareRotorBroadband: band centres must be positive");
    t.log_band.push_back(std::log10(f));
  }
  const double spacing = t.log_band[1] - t.log_band[0];
  for (int i = 1; i < nb; ++i)
    if (!(spacing > 0.0) || std::abs(t.log_band[i] - t.log_band[i - 1] - spacing) > 1e-9)
      throw std::invalid_argument("PrepareRotorBroadband: band centres must be equally spaced in log10 f");
  t.period = 2.0 * kPi / rotor.omega;
  for (int j = 0; j < kSelfNoiseMechanisms; ++j) t.mechanisms[j] = options.mechanisms[j];

  // The sources' frames at their raw source times.
  for (int e = 0; e < E; ++e) t.radius.push_back(rotor.radius * aero.r_over_R[e]);
  for (int b = 0; b < B; ++b) t.psi.push_back(rotor.psi0 + 2.0 * kPi * b / B);
  const std::size_t S = static_cast<std::size_t>(E) * B * A;
  t.tau.resize(S);
  t.frame.resize(S);
  t.step_mean_directivity = options.step_mean_directivity;
  if (t.step_mean_directivity && t.periodic) t.step_ends.resize(S);
  const double dtau = t.period / A;
  double mach_max = 0.0;
  for (int e = 0; e < E; ++e)
    for (int b = 0; b < B; ++b)
      for (int m = 0; m < A; ++m) {
        const std::size_t s = (static_cast<std::size_t>(e) * B + b) * A + m;
        t.tau[s] = (2.0 * kPi * m / A - t.psi[b]) / rotor.omega;
        t.frame[s] = broadband::BladeElementFrame(rotor, t.radius[e], t.psi[b], t.tau[s], c0);
        mach_max = std::max(mach_max, std::sqrt(Dot(t.frame[s].v, t.frame[s].v)) / c0);
        if (t.step_ends.empty()) continue;
        const ElementFrame first =
            broadband::BladeElementFrame(rotor, t.radius[e], t.psi[b], t.tau[s] - 0.5 * dtau, c0);
        const ElementFrame last =
            broadband::BladeElementFrame(rotor, t.radius[e], t.psi[b], t.tau[s] + 0.5 * dtau, c0);
        RotorBroadband::StepEndAxes& a = t.step_ends[s];
        for (int i = 0; i < 3; ++i) {
          a.y_first[i] = first.y[i], a.s_first[i] = first.s[i], a.z_first[i] = first.z[i];
          a.y_last[i] = last.y[i], a.s_last[i] = last.s[i], a.z_last[i] = last.z[i];
        }
      }

  // The sections' spectra for unit directivity at 1 m, as RotorSelfNoiseAtObserver's.
  const int tip_element = static_cast<int>(
      std::max_element(aero.r_over_R.begin(), aero.r_over_R.end()) - aero.r_over_R.begin());
  SelfNoiseSection sec;
  sec.c0 = c0;
  sec.nu = nu;
  sec.te_thickness = options.mechanisms[4] ? options.te_thickness : 0.0;
  sec.te_angle = options.te_angle;
  sec.tip_alpha_factor = options.tip_alpha_factor;
  sec.convection_ratio = options.convection_ratio;
  t.exact.resize(per_step);
  t.points_per_band = points_per_band;
  if (points_per_band > 0) {
    // The Doppler factors 1 - M_r the sources can have, |M_r| <= |v| / c0,
    // with a rung to spare either side.
    t.rung_step = spacing / points_per_band;
    const double lo = std::log10(std::max(1.0 - mach_max, 0.05)) - t.rung_step;
    const double hi = std::log10(1.0 + mach_max) + t.rung_step;
    t.rungs = static_cast<int>(std::ceil((hi - lo) / t.rung_step)) + 2;
    t.rung_first = lo;
    // Rung r of band i is the spectrum at log10 f = log_band[0] +
    // rung_first + (i points_per_band + r) h: the rungs of neighbouring bands
    // overlap, so each row holds the spectrum once on that grid, in
    // points_per_band phases of `phase_length` (phase p, node j: grid point
    // j points_per_band + p), each rung's bands then contiguous in one phase.
    t.phase_length = nb + (t.rungs - 1) / points_per_band + 1;
  }
  t.row_begin.assign(per_step + 1, 0);
  std::size_t active_rows = 0;  // to size the table once
  for (int e = 0; e < E; ++e) {
    sec.chord = aero.chord[e];
    sec.span = aero.span[e];
    sec.boundary_layer = options.boundary_layer.size() == 1 ? options.boundary_layer[0] : options.boundary_layer[e];
    sec.tip = (e == tip_element && options.mechanisms[5]) ? options.tip : BladeTip::kNone;
    for (int m = 0; m < A; ++m) {
      const std::size_t k = static_cast<std::size_t>(m) * E + e;
      sec.speed = aero.speed[k];
      sec.alpha_star = aero.alpha[k];
      SelfNoisePrepared& unit = t.exact[static_cast<std::size_t>(e) * A + m];
      unit = PrepareSectionSource(sec);
      for (int j = 0; j < kSelfNoiseMechanisms; ++j) active_rows += options.mechanisms[j] && UnitAmplitude(unit, j) > 0.0;
    }
  }
  const std::size_t row_size = static_cast<std::size_t>(points_per_band) * static_cast<std::size_t>(t.phase_length);
  if (points_per_band > 0) {
    t.rows.reserve(active_rows);
    t.table.reserve(active_rows * row_size);
  }
  double ms[kSelfNoiseMechanisms];
  for (int e = 0; e < E; ++e) {
    for (int m = 0; m < A; ++m) {
      const std::size_t em = static_cast<std::size_t>(e) * A + m;
      const SelfNoisePrepared& unit = t.exact[em];
      t.row_begin[em] = static_cast<std::uint32_t>(t.rows.size());
      if (points_per_band == 0) continue;
      const std::size_t first_row = t.rows.size();
      for (int j = 0; j < kSelfNoiseMechanisms; ++j) {
        if (!options.mechanisms[j] || !(UnitAmplitude(unit, j) > 0.0)) continue;
        RotorBroadband::Row row;
        row.mechanism = j;
        row.low = j == static_cast<int>(SelfNoiseMechanism::kSeparation) && unit.stalled;
        row.offset = t.table.size();
        t.rows.push_back(row);
        t.table.resize(t.table.size() + row_size);
      }
      for (int p = 0; p < points_per_band; ++p)
        for (int j = 0; j < t.phase_length; ++j) {
          const int k = j * points_per_band + p;
          SectionBandMeanSquareLog(unit, t.log_band[0] + t.rung_first + k * t.rung_step, ms);
          for (std::size_t q = first_row; q < t.rows.size(); ++q)
            t.table[t.rows[q].offset + static_cast<std::size_t>(p) * t.phase_length + j] =
                static_cast<float>(ms[t.rows[q].mechanism]);
        }
    }
  }
  t.row_begin[per_step] = static_cast<std::uint32_t>(t.rows.size());
  return t;
}

void RotorBroadbandAtObserver(const RotorBroadband& t, const Vec3& observer, RotorBroadbandScratch& w,
                              std::span<double> out, const BroadbandSubset& subset) {
  const bool one_blade = subset.one_blade;
  const int E = t.elements, A = t.azimuths, B = one_blade ? 1 : t.blades, nb = t.bands;

  const Rotor& rotor = *t.rotor;
  if (out.size() != static_cast<std::size_t>(kSelfNoiseMechanisms) * nb)
    throw std::invalid_argument("RotorBroadbandAtObserver: out must hold 6 x bands mean squares");
  std::fill(out.begin(), out.end(), 0.0);
  w.amp_h.resize(A), w.amp_l.resize(A), w.frac.resize(A), w.rung.resize(A);
  const double T = t.period;
  // The revolution of emission centred on the hub's emission time for
  // reception at t = 0 (RotorSelfNoiseAtObserver's).
  const double tau_c = -RetardHub(rotor, observer, t.c0).tau0;
  double ms[kSelfNoiseMechanisms];
  for (int e = 0; e < E; ++e) {
    for (int b = 0; b < B; ++b) {
      // Pass 1: each step's line to the observer and its weight (1 - M_r) dtau.
      double weights = 0.0;
      for (int m = 0; m < A; ++m) {
        const std::size_t s = (static_cast<std::size_t>(e) * t.blades + b) * A + m;
        const double n = std::round((tau_c - t.tau[s]) / T);
        broadband::ObserverLine line;
        broadband::StepEnds ends;
        const broadband::StepEnds* step = t.step_mean_directivity ? &ends : nullptr;
        if (t.periodic) {
          const ElementFrame& f = t.frame[s];
          const double shift[3] = {n * T * rotor.hub_velocity[0], n * T * rotor.hub_velocity[1],
                                   n * T * rotor.hub_velocity[2]};
          const double y[3] = {f.y[0] + shift[0], f.y[1] + shift[1], f.y[2] + shift[2]};
          if (step) {
            // The observer relative to the unshifted sources: the same lines.
            const double o[3] = {observer[0] - shift[0], observer[1] - shift[1], observer[2] - shift[2]};
            const RotorBroadband::StepEndAxes& a = t.step_ends[s];
            ends.ry_first = broadband::LineComponent(a.y_first, a.s_first, o);
            ends.rz_first = broadband::LineComponent(a.y_first, a.z_first, o);
            ends.ry_last = broadband::LineComponent(a.y_last, a.s_last, o);
            ends.rz_last = broadband::LineComponent(a.y_last, a.z_last, o);
          }
          line = broadband::LineToObserver(f, y, observer.data(), t.c0, t.convection_ratio, step);
        } else {
          const double tau = t.tau[s] + T * n;
          const ElementFrame f = broadband::BladeElementFrame(rotor, t.radius[e], t.psi[b], tau, t.c0);
          if (step) {
            const double dtau = T / A;
            const ElementFrame first = broadband::BladeElementFrame(rotor, t.radius[e], t.psi[b], tau - 0.5 * dtau, t.c0);
            const ElementFrame last = broadband::BladeElementFrame(rotor, t.radius[e], t.psi[b], tau + 0.5 * dtau, t.c0);
            ends = broadband::EndsOfStep(first, last, observer.data());
          }
          line = broadband::LineToObserver(f, f.y, observer.data(), t.c0, t.convection_ratio, step);
        }
        w.amp_h[m] = w.amp_l[m] = 0.0;
        w.rung[m] = -1;
        if (!line.valid) continue;
        const double weight = t.doppler ? 1.0 - line.mach_r : 1.0;  // d t / d tau
        if (!(weight > 0.0)) continue;  // a source at or above Mach 1 toward the observer: no finite level
        weights += weight;
        const double r2 = line.distance * line.distance;
        w.amp_h[m] = weight * line.dh / r2;
        w.amp_l[m] = weight * line.dl / r2;
        // f_emitted / f_received = 1 - M_r: the rung below and the fraction.
        const double log_shift = t.doppler ? std::log10(1.0 - line.mach_r) : 0.0;
        w.frac[m] = log_shift;
        if (t.points_per_band > 0) {
          const double pos = (log_shift - t.rung_first) / t.rung_step;
          const double k = std::floor(pos);
          if (k >= 0.0 && k + 1.0 < t.rungs) {
            w.rung[m] = static_cast<int>(k);
            w.frac[m] = pos - k;
          }
        }
      }
      if (!(weights > 0.0)) continue;
      // Pass 2: the time average over the received window, per mechanism and band.
      for (int m = 0; m < A; ++m) {
        if (w.amp_h[m] == 0.0 && w.amp_l[m] == 0.0) continue;
        const std::size_t em = static_cast<std::size_t>(e) * A + m;
        if (w.rung[m] < 0) {
          // The exact shapes: RotorSelfNoiseAtObserver's arithmetic (and the
          // fallback outside the ladder, which the rotor's speeds exclude).
          const double dh = w.amp_h[m], dl = w.amp_l[m];
          const SelfNoisePrepared p = AtObserver(t.exact[em], dh / weights, dl / weights, 1.0);
          for (int i = 0; i < nb; ++i) {
            SectionBandMeanSquareLog(p, t.log_band[i] + w.frac[m], ms);
            for (int j = 0; j < kSelfNoiseMechanisms; ++j)
              if (t.mechanisms[j]) out[static_cast<std::size_t>(j) * nb + i] += ms[j];
          }
          continue;
        }
        const double f1 = w.frac[m], f0 = 1.0 - f1;
        // Rung r = c points_per_band + p: phase p from node c; rung r + 1 the next phase, or phase 0 from c + 1.
        const int ppb = t.points_per_band, c = w.rung[m] / ppb, p = w.rung[m] % ppb;
        const std::size_t lo_at = static_cast<std::size_t>(p) * t.phase_length + c;
        const std::size_t hi_at = p + 1 < ppb ? lo_at + t.phase_length : static_cast<std::size_t>(c) + 1;
        for (std::uint32_t q = t.row_begin[em]; q < t.row_begin[em + 1]; ++q) {
          const RotorBroadband::Row& row = t.rows[q];
          const double a = (row.low ? w.amp_l[m] : w.amp_h[m]) / weights;
          const double a0 = a * f0, a1 = a * f1;
          const float* lo = t.table.data() + row.offset + lo_at;
          const float* hi = t.table.data() + row.offset + hi_at;
          double* o = out.data() + static_cast<std::size_t>(row.mechanism) * nb;
          for (int i = 0; i < nb; ++i) o[i] += a0 * lo[i] + a1 * hi[i];
        }
      }
    }
  }
  if (one_blade && t.blades > 1)
    for (double& v : out) v *= t.blades;
}

double BroadbandPropagation::Reflection(int i, double d2, double cos_theta) const {
  if (admittance.empty() || !(d2 > 0.0)) return 1.0;  // rigid ground
  const double f = frequency_hz[static_cast<std::size_t>(i)];
  return std::norm(SphericalReflectionCoefficient(2.0 * kPi * f / c0, d2, cos_theta,
                                                  admittance[static_cast<std::size_t>(i)]));
}

BroadbandPropagation PrepareBroadbandPropagation(const RotorBroadband& t, const std::optional<Air>& air,
                                                 const std::optional<Ground>& ground) {
  BroadbandPropagation p;
  p.ground = ground;
  p.c0 = t.c0;
  for (double lf : t.log_band) p.frequency_hz.push_back(std::pow(10.0, lf));
  for (double f : p.frequency_hz) {
    // dB/m -> the natural-log energy attenuation: 10^(-a d / 10) = exp(-a ln(10) / 10 d).
    if (air) p.attenuation.push_back(AbsorptionDbPerM(f, *air) * std::log(10.0) / 10.0);
    if (ground && !ground->rigid())
      p.admittance.push_back(GroundAdmittance(ground->impedance_model, f, ground->flow_resistivity_kpa_s_m2));
  }
  return p;
}

Vec3 ImageObserver(const Vec3& observer, double plane_z) {
  return Vec3{observer[0], observer[1], 2.0 * plane_z - observer[2]};
}

double ImageIncidenceCosine(const double hub[3], const Vec3& observer, double plane_z, double d2) {
  // The image ray's incidence, cos(theta) = (h_s + h_r) / R2, as the tonal evaluator's.
  return d2 > 0.0 ? (hub[2] - plane_z + observer[2] - plane_z) / d2 : 1.0;
}

void ReceivedRotorBroadband(const RotorBroadband& t, const BroadbandPropagation& paths, const Vec3& observer,
                            double image_plane_z, RotorBroadbandScratch& w, std::span<double> out) {
  const int nb = t.bands;
  RotorBroadbandAtObserver(t, observer, w, out);
  const HubRetardation direct = RetardHub(*t.rotor, observer, t.c0);
  const double d1 = Distance(direct.retarded_hub, observer.data());
  if (!paths.attenuation.empty())
    for (int i = 0; i < nb; ++i) {
      const double factor = paths.Absorption(i, d1);
      for (int j = 0; j < kSelfNoiseMechanisms; ++j) out[static_cast<std::size_t>(j) * nb + i] *= factor;
    }
  if (!paths.ground) return;
  const Vec3 image = ImageObserver(observer, image_plane_z);
  w.image.resize(out.size());
  RotorBroadbandAtObserver(t, image, w, w.image);
  const HubRetardation reflected = RetardHub(*t.rotor, image, t.c0);
  const double d2 = Distance(reflected.retarded_hub, image.data());
  const double cos_theta = ImageIncidenceCosine(reflected.retarded_hub, observer, image_plane_z, d2);
  for (int i = 0; i < nb; ++i) {
    const double factor = paths.Reflection(i, d2, cos_theta) * paths.Absorption(i, d2);
    for (int j = 0; j < kSelfNoiseMechanisms; ++j) {
      const std::size_t k = static_cast<std::size_t>(j) * nb + i;
      out[k] += factor * w.image[k];
    }
  }
}

}  // namespace heron
