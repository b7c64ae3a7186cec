// heron_direct_flyover: the direct time-domain reference for flyover
// exposure metrics (test-only; tests/physics/README.md).
//
//   heron_direct_flyover CASE --waypoints "x,y,z;x,y,z;..." [--speed V]
//                        --observers "x,y,z;..." [--dt SECONDS] [--harmonics K] [--fade SECONDS]
//                        [--crossfade SECONDS] [--harmonics-only] [--threads N]
//
// Coordinates and speed in the case's units (TOML `units`, imperial for a
// 1969 deck); --speed defaults to |hub_velocity| of rotor 1. The flight
// semantics are those of direct_flyover.hpp. Writes to stdout one CSV row
// per observer (numbered 1..J in input order, coordinates in metres):
//   observer,x_m,y_m,z_m,sel_a_db,sel_z_db,lasmax_db,lafmax_db,t_lasmax_s,duration_10db_s
// Exit status 2 with one message for input it rejects (heron::InputError),
// 1 for other failures, CLI11's code for a command line it cannot parse.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "direct_flyover.hpp"
#include "exposure_metrics.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/base/error.hpp"
#include "base/parallel_for.hpp"

namespace {

using heron::reference::ExposureMetrics;

// The band of SEL_Z and the check that the A filter is accurate over it.
struct Band {
  heron::reference::HarmonicBand harmonics;
  double lowest_heard_hz = 0.0, highest_heard_hz = 0.0;  // harmonics 1 and K, Doppler-shifted
};

Band BandOf(const heron::Case& rc, double speed, int harmonics) {
  double lo = INFINITY, hi = 0.0;
  for (const heron::Rotor& r : rc.rotors) {
    lo = std::min(lo, r.BladePassageFrequencyHz());
    hi = std::max(hi, r.BladePassageFrequencyHz());
  }
  const double mach = speed / rc.c0;
  return {heron::reference::BladePassageBand(lo, hi, harmonics), lo / (1.0 + mach), harmonics * hi / (1.0 - mach)};
}

// The A filter must match IEC 61672-1 Annex E within 0.05 dB wherever a
// harmonic 1..K can be heard; refuse a --dt too coarse for that.
void CheckAWeighting(double dt, const Band& band) {
  if (!(dt > 0.0) || !(dt < 1.0 / 2000.0)) {
    heron::ThrowInputError("--dt", "sample interval", "positive and below 1/2000 s (the A filter's 1 kHz reference)",
                           heron::FormatNumber(dt));
  }
  const heron::reference::IirFilter a = heron::reference::AWeightingFilter(dt);
  const int points = 200;
  for (int i = 0; i <= points; ++i) {
    const double f = band.lowest_heard_hz * std::pow(band.highest_heard_hz / band.lowest_heard_hz, double(i) / points);
    const double error = 20.0 * std::log10(a.Magnitude(f, dt)) - heron::reference::AnnexEWeightingDb(f);
    if (!(std::abs(error) <= 0.05)) {
      heron::ThrowInputError("--dt", "sample interval",
                             "fine enough that the A filter is within 0.05 dB of IEC 61672-1 Annex E up to " +
                                 heron::FormatDouble(band.highest_heard_hz, "%.4g") + " Hz",
                             heron::FormatNumber(dt) + " s (" + heron::FormatDouble(error, "%.3g") + " dB at " +
                                 heron::FormatDouble(f, "%.4g") + " Hz)");
    }
  }
  if (!(band.harmonics.high_hz * dt < 0.5)) {
    heron::ThrowInputError("--dt", "sample interval", "below 1 / (2 (K + 1/2) f_b), the SEL_Z band's upper edge",
                           heron::FormatNumber(dt) + " s");
  }
}

int Run(const std::string& case_path, const std::string& waypoints, double speed, bool speed_given,
        const std::string& observers_text, double dt, int harmonics, double fade, double crossfade, bool harmonics_only) {
  const heron::Case rc = heron::ReadCase(case_path);
  heron::reference::CheckSupported(rc);
  const double unit = heron::reference::MetresPerCaseLength(rc);
  heron::reference::FlightPath path;
  path.waypoints = heron::reference::ParsePoints(waypoints, unit, "--waypoints");
  if (speed_given) {
    path.speed = speed * unit;
  } else {
    const heron::Vec3& v = rc.rotors[0].hub_velocity;
    path.speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(path.speed > 0.0)) {
      heron::ThrowInputError("--speed", "speed", "given (rotor 1 of the case hovers)", "none");
    }
  }
  path.fade_s = fade;
  path.crossfade_s = crossfade;
  heron::reference::CheckPath(path, "--waypoints/--speed/--fade");
  const std::vector<heron::Vec3> observers = heron::reference::ParsePoints(observers_text, unit, "--observers");
  const Band band = BandOf(rc, path.speed, harmonics);
  CheckAWeighting(dt, band);

  // Observers are independent: each is computed by one task into its own
  // slot, so the output does not depend on the thread count.
  std::vector<ExposureMetrics> metrics(observers.size());
  std::vector<heron::Failure> failures(observers.size());
  heron::ParallelFor(observers.size(), 1, [&](const heron::IndexRange& r) {
    for (std::size_t j = r.begin(); j != r.end(); ++j) {
      failures[j] = heron::CaptureFailure([&] {
        const std::string name = "--observers point " + std::to_string(j + 1);
        const heron::reference::PressureHistory h =
            heron::reference::DirectPressure(rc, path, observers[j], dt, name);
        metrics[j] = heron::reference::ComputeExposureMetrics(h.p, h.t0, h.dt, band.harmonics, harmonics_only);
      });
    }
  });
  for (const heron::Failure& f : failures) {
    if (f.code == 2) throw heron::InputError(f.message);
    if (f.code != 0) throw std::runtime_error(f.message);
  }
  std::string out = "observer,x_m,y_m,z_m,sel_a_db,sel_z_db,lasmax_db,lafmax_db,t_lasmax_s,duration_10db_s\n";
  for (std::size_t j = 0; j < observers.size(); ++j) {
    const ExposureMetrics& m = metrics[j];
    const double values[] = {m.sel_a_db, m.sel_z_db, m.lasmax_db, m.lafmax_db, m.t_lasmax_s, m.duration_10db_s};
    for (double v : values) {
      if (!std::isfinite(v)) {
        throw heron::InputError("--observers point " + std::to_string(j + 1) +
                                ": receives no sound from the path (a level would be -inf)");
      }
    }
    char line[512];
    std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", j + 1, observers[j][0],
                  observers[j][1], observers[j][2], m.sel_a_db, m.sel_z_db, m.lasmax_db, m.lafmax_db, m.t_lasmax_s,
                  m.duration_10db_s);
    out += line;
  }
  std::cout << out << std::flush;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Direct time-domain flyover exposure (test reference for HERON)", "heron_direct_flyover"};
  std::string case_path, waypoints, observers;
  double speed = 0.0;
  double dt = 1.0 / 4000.0;
  int harmonics = 10;
  int threads = 0;
  double fade = 0.0;
  double crossfade = 0.0;
  bool harmonics_only = false;
  app.add_option("CASE", case_path, "case file: *.toml, or a HERON 1 card deck")->required();
  app.add_option("--waypoints", waypoints, "rotor 1's hub path \"x,y,z;x,y,z;...\" (case units)")->required();
  CLI::Option* speed_option = app.add_option("--speed", speed, "speed along the path (case units; default |hub_velocity| of rotor 1)");
  app.add_option("--observers", observers, "fixed observers \"x,y,z;...\" (case units)")->required();
  app.add_option("--dt", dt, "sample interval of p(t), s (default 1/4000)");
  app.add_option("--harmonics", harmonics, "blade-passage harmonics 1..K in SEL_Z (default 10)")->check(CLI::Range(1, 1000));
  app.add_option("--fade", fade, "raised-cosine fade of the sources over the path's first and last SECONDS (default 0: abrupt)");
  app.add_option("--crossfade", crossfade,
                 "energy-keeping fade centred on the path's ends over SECONDS (the end segments flown on by half; default 0)");
  app.add_flag("--harmonics-only", harmonics_only,
               "the A-weighted metrics of harmonics 1..K only (the SEL_Z band): no end clicks, no k = 0 pulse");
  app.add_option("--threads", threads, "worker threads, 0 = all cores (default)")->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  int status = 0;
  const heron::Failure failure = heron::CaptureFailure([&] {
    status = Run(case_path, waypoints, speed, speed_option->count() > 0, observers, dt, harmonics, fade, crossfade, harmonics_only);
  });
  if (failure.code != 0) {
    std::cerr << "heron_direct_flyover: " << failure.message << "\n";
    return failure.code;
  }
  return status;
}
