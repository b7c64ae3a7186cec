// Phase I of exact mode: the kinematics and loads of every station of one
// blade tabulated at N equally spaced source times over one revolution
// (structure of arrays), shared read-only by every Phase II worker. With no
// pitch or roll rate the motion relative to the hub repeats every revolution
// and every blade repeats blade 0 one blade-passage period later, so one
// blade's revolution holds all the source data of the rotor.
#pragma once

#include <span>
#include <vector>

#include "heron/source/kinematics.hpp"
#include "heron/case/case.hpp"

namespace heron {

// The terms a kernel evaluates for one rotor: the loading term unless
// `loading` is false, and the thickness term when `displaced_mass` (rho0 V
// per station, kg) is not empty. The total is their sum, per harmonic.
struct SourceTerms {
  bool loading = true;
  std::span<const double> displaced_mass;
  bool thickness() const { return !displaced_mass.empty(); }
};

struct SourceTable {
  int num_stations = 0;
  int num_samples = 0;   // N per revolution
  double dtau = 0.0;     // 2 pi / (Omega N), s
  // Each column has num_stations * num_samples entries, index [n * N + j],
  // for source time tau_j = j dtau of blade 0.
  std::vector<double> yx, yy, yz;     // position relative to the hub, m
  std::vector<double> vx, vy, vz;     // velocity (hub motion included), m/s
  std::vector<double> ax, ay, az;     // acceleration, m/s^2
  std::vector<double> jx, jy, jz;     // jerk, m/s^3 (thickness term only; else empty)
  std::vector<double> lx, ly, lz;     // force on the air, N
  std::vector<double> ldx, ldy, ldz;  // its rate, N/s
};

// samples_per_revolution / stride must be a multiple of 8 (the kernel's lane
// blocks). With a stride, the table holds every stride-th sample of the
// samples_per_revolution table, bit for bit (Subsample of it, without it).
// The jerk columns are filled only with `jerk` (the thickness term needs them).
SourceTable BuildSourceTable(const Rotor& rotor, int samples_per_revolution, Geometry geometry, int stride = 1,
                             bool jerk = false);

// Every stride-th sample of a table: the table with N / stride samples.
SourceTable Subsample(const SourceTable& table, int stride);

// True when the blade motion relative to the hub is periodic (no pitch or
// roll rate), which the source-time evaluation of exact mode requires.
bool IsPeriodic(const Rotor& rotor);

// Highest harmonic of blade azimuth in any input series of the rotor.
int HighestInputHarmonic(const Rotor& rotor);

}  // namespace heron
