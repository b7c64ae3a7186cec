// Private to src/: the vectorised sample loops of the two Phase II kernels,
// compiled once per x86-64 instruction-set level (src/acoustics/simd/kernels.cpp,
// see CMakeLists.txt) and chosen at run time by src/acoustics/acoustics.cpp.
//
// Bitwise identical at every level: each lane performs the same IEEE
// operations in the same order whatever the register width (no FMA
// contraction: -ffp-contract=off, and AVX-512F does not imply FMA), and the
// source-time sums are reduced over kLogicalLanes = 8 accumulators at every
// level, so the order of the additions does not depend on the width either.
// tests/physics/simd_levels_test.cpp checks it on every level the CPU has.
//
// Only plain structs and pointers cross this boundary. The per-level
// objects must define no inline or template function with external linkage:
// the linker keeps one copy of such a function for the whole program, and
// an AVX-512 copy would then run on machines without AVX-512
// (tests/unit/simd_objects_check.sh lists their symbols).
#pragma once

namespace heron::simd {

constexpr int kLogicalLanes = 8;

// Exact mode, source-time dominant (SourceTimeSpectrum): the tabulated
// source of one rotor (station-major rows of num_samples, see SourceTable)
// and the observer's constants.
struct SourceTimeInputs {
  const double *yx, *yy, *yz, *vx, *vy, *vz, *ax, *ay, *az, *lx, *ly, *lz, *ldx, *ldy, *ldz;
  // The thickness term: the jerk columns and each station's displaced air
  // mass rho0 V_n (kg); nullptr: no thickness term. loading = false leaves
  // the loading term out (then the thickness term must be there).
  const double *jx = nullptr, *jy = nullptr, *jz = nullptr, *displaced_mass = nullptr;
  bool loading = true;
  int num_stations = 0, num_samples = 0;  // num_samples a multiple of 8
  double dtau = 0.0;                      // s between samples
  double V[3] = {0, 0, 0};                // hub velocity, m/s
  double b[3] = {0, 0, 0};                // X_0 - V T/2 - X_H0, m
  double c0 = 0.0, w = 0.0, u_ref = 0.0;  // m/s; Omega B, rad/s; reference propagation time, s
};

// Adds sum over samples j in logical lane l (j mod 8 = l) of
// p dt/dtau cos|sin(k w (t_j - u_ref)) into acc_c|acc_s[(k - 1) * 8 + l],
// k = 1..K; per station the smallest 1 - M_r and distance.
using SourceTimeFn = void (*)(const SourceTimeInputs& in, int K, double* acc_c, double* acc_s,
                              double* min_doppler, double* min_distance);

// heron1 mode, periodic rotors (Heron1Spectrum): the 1969 iteration of
// every (sample, blade) chain and eq. (1) + (2) at its retarded time.
struct Heron1Inputs {
  const double* position = nullptr;  // per station (K + 1) x 6 fixed-axis series (Heron1FixedAxes)
  const double* force = nullptr;
  const double* position_rate = nullptr;  // d/dpsi of the series, the same layout
  const double* force_rate = nullptr;
  int num_stations = 0, K = 0, KX = 0, KF = 0;
  int blades = 0, samples = 0;  // B, M / B
  double omega = 0.0, psi0 = 0.0, dT = 0.0;  // rad/s, rad, s (between samples)
  double V[3] = {0, 0, 0};                            // hub velocity, m/s
  double b[3] = {0, 0, 0};                            // X_0 - X_H0 - V T/2, m
  double c0 = 0.0, tau_hub = 0.0;                     // m/s; the hub's propagation time, s
};

// history[m] (samples entries, zeroed here) receives the pressure at
// observer time m dT; min_doppler / min_distance per station; *failed_station
// the station of the last chain whose iteration did not converge, or -1.
using Heron1Fn = void (*)(const Heron1Inputs& in, double* history, double* min_doppler,
                          double* min_distance, int* failed_station);

#define HERON_SIMD_DECLARE_LEVEL(level)                                                     \
  namespace level {                                                                         \
  void SourceTimeAccumulate(const SourceTimeInputs& in, int K, double* acc_c, double* acc_s, \
                            double* min_doppler, double* min_distance);                     \
  void Heron1History(const Heron1Inputs& in, double* history, double* min_doppler,           \
                     double* min_distance, int* failed_station);                            \
  }
HERON_SIMD_DECLARE_LEVEL(sse2)
HERON_SIMD_DECLARE_LEVEL(avx2)
HERON_SIMD_DECLARE_LEVEL(avx512)
HERON_SIMD_DECLARE_LEVEL(native)
HERON_SIMD_DECLARE_LEVEL(generic)
#undef HERON_SIMD_DECLARE_LEVEL

}  // namespace heron::simd
