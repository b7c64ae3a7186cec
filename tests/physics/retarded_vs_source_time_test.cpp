// Two independent algorithms for the same harmonics must agree.
//
// Exact mode (SourceTimeSpectrum, reached through EvaluateFootprint) works in
// source time: it tabulates one blade over a revolution, finds each sample's
// arrival time in closed form and integrates p (dt/dtau) e^{-i k w t} dtau.
// RetardedTimeSpectrum works in observer time: at each node it finds every
// blade's and station's emission time by Newton's method, sums the
// pressures of all blades and takes the discrete Fourier sum. They share
// only the kinematics and the pressure kernel; the blade sum, the
// retarded-time relation, the Jacobian dt/dtau = (1 - M_r) / (1 - M_o,r)
// (M_o,r: the Mach number along the ray of the observer, which moves with
// the hub), the observer motion and the phase origin of the harmonics are
// done differently, so agreement pins the conventions of all of them (a
// wrong sign of the observer drift, the mid-period convention or the
// Jacobian shows at 1e-2 or more).
//
// Tolerance: C_k and S_k (k = 1..10) agree to 1e-6 of the largest harmonic
// amplitude at that observer. Both quadratures are spectrally accurate for
// these smooth periodic integrands, so their own errors at 256 / 512 nodes
// and at exact mode's converged sample count are far below that; 1e-6 is
// what the level criterion of exact mode (0.001 dB on halving, i.e. ~1e-4
// relative for the coarser estimate, squared by spectral convergence)
// guarantees with margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "heron/acoustics/acoustics.hpp"
#include "heron/input/deck_reader.hpp"
#include "heron/source/phase_one.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

constexpr int kHarmonics = 10;
constexpr double kRelativeTolerance = 1e-6;

struct Comparison {
  double worst_relative = 0.0;  // max over k of |dC|, |dS| / max_k P_k
  int worst_k = 0;
};

Comparison Compare(const std::vector<double>& C1, const std::vector<double>& S1,
                   const std::vector<double>& C2, const std::vector<double>& S2) {
  double scale = 0.0;
  for (int k = 0; k < kHarmonics; ++k) scale = std::max(scale, std::hypot(C1[k], S1[k]));
  Comparison out;
  for (int k = 0; k < kHarmonics; ++k) {
    const double d = std::max(std::abs(C1[k] - C2[k]), std::abs(S1[k] - S2[k])) / scale;
    if (d > out.worst_relative) {
      out.worst_relative = d;
      out.worst_k = k + 1;
    }
  }
  return out;
}

// Runs both algorithms on every observer of `rc` (one rotor) and checks them.
// `terms`: the noise terms both evaluate (the thickness term needs station
// volumes).
void ExpectAlgorithmsAgree(const Case& rc, const std::string& name, Terms terms = Terms::kCaseDefault) {
  RunOptions options;  // exact mode, automatic (converged) sample count
  options.harmonics = kHarmonics;
  options.terms = terms;
  const NoiseTerms resolved = ResolveTerms(rc, options);
  std::vector<double> displaced_mass;
  if (resolved.thickness)
    for (const BladeStation& s : rc.rotors.at(0).stations) displaced_mass.push_back(rc.rho0 * s.Volume());
  const SourceTerms source_terms{resolved.loading, displaced_mass};
  const Footprint fp = EvaluateFootprint(rc, options);
  const RotorSpectra& spec = fp.rotors.at(0);
  const Rotor& rotor = rc.rotors.at(0);
  const std::vector<StationModel> stations = BuildStationModels(rotor);
  const double T = 2.0 * kPi / (rotor.omega * rotor.num_blades);

  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    std::vector<double> Cs(spec.p_cos_pa.begin() + j * kHarmonics,
                           spec.p_cos_pa.begin() + (j + 1) * kHarmonics);
    std::vector<double> Ss(spec.p_sin_pa.begin() + j * kHarmonics,
                           spec.p_sin_pa.begin() + (j + 1) * kHarmonics);
    std::vector<double> Cr[2], Sr[2];
    const int counts[2] = {256, 512};
    for (int i = 0; i < 2; ++i) {
      std::vector<double> nodes, weights;
      UniformNodes(T, counts[i], nodes, weights);
      Cr[i].assign(kHarmonics, 0.0);
      Sr[i].assign(kHarmonics, 0.0);
      KernelDiagnostics diagnostics;
      RetardedTimeSpectrum(rotor, stations, Geometry::kCorrect, rc.c0, rc.observers[j].position,
                           nodes, weights, kHarmonics, Cr[i].data(), Sr[i].data(), diagnostics, source_terms);
      ASSERT_FALSE(diagnostics.emission_failed)
          << name << ", observer " << j + 1 << ": Newton's emission-time solve must converge";
      ASSERT_FALSE(diagnostics.non_finite) << name << ", observer " << j + 1;
    }
    const Comparison nodes_change = Compare(Cr[1], Sr[1], Cr[0], Sr[0]);
    std::cout << name << ", observer " << j + 1 << ": exact mode used " << fp.convergence.samples_min
              << ".." << fp.convergence.samples_max << " samples; retarded 256 vs 512 nodes "
              << nodes_change.worst_relative;
    EXPECT_LT(nodes_change.worst_relative, 0.1 * kRelativeTolerance)
        << name << ", observer " << j + 1
        << ": the observer-time reference must be converged (256 vs 512 uniform nodes, worst "
           "harmonic k = "
        << nodes_change.worst_k << ") before it can judge exact mode";
    for (int i = 0; i < 2; ++i) {
      const Comparison c = Compare(Cs, Ss, Cr[i], Sr[i]);
      std::cout << "; source vs retarded(" << counts[i] << ") " << c.worst_relative << " (k = "
                << c.worst_k << ")";
      const int w = c.worst_k - 1;
      const double level_change =
          20.0 * std::log10(std::hypot(Cs[w], Ss[w]) / std::hypot(Cr[i][w], Sr[i][w]));
      EXPECT_LT(c.worst_relative, kRelativeTolerance)
          << name << ", observer " << j + 1 << ": source-time (exact mode) and retarded-time ("
          << counts[i] << " uniform nodes, Newton emission times) C_k, S_k must agree to "
          << kRelativeTolerance << " of the largest amplitude; worst at k = " << c.worst_k
          << ", where exact mode's level is " << level_change
          << " dB off. A large difference means a convention differs between the two (observer "
             "drift, mid-period origin, blade offsets, or the Jacobian dt/dtau = (1 - M_r) / "
             "(1 - M_o,r) of the observer moving with the hub)";
    }
    std::cout << "\n";
  }
}

TEST(RetardedVsSourceTime, AgreeOnH151Deck) {
  const Case rc = ReadDeck(DataPath("h151.deck"));
  ASSERT_EQ(rc.rotors.size(), 1u);
  ExpectAlgorithmsAgree(rc, "h151");
}

// Observers relative to the hub of the forward-flight rotor: below and
// ahead, on the ground behind, to port, and near the (tilted) rotor plane.
std::vector<Vec3> ForwardFlightObservers(const Rotor& rotor) {
  const Vec3& h = rotor.hub_position;
  const double R = rotor.radius;
  return {
      {h[0] + 6 * R, h[1] + 2 * R, h[2] - 8 * R},     // below, ahead
      {h[0] - 20 * R, h[1] + 5 * R, 0.0},             // on the ground behind
      {h[0] + 1 * R, h[1] - 10 * R, h[2] - 3 * R},    // to port, below
      {h[0] + 4 * R, h[1] + 3 * R, h[2] + 0.2 * R},   // near the rotor plane, 5 R out
      {h[0] - 3 * R, h[1] - 2.5 * R, h[2] - 0.1 * R}, // near the plane, behind to port
  };
}

TEST(RetardedVsSourceTime, AgreeInForwardFlightWithLagHingeInboard) {
  const Rotor rotor = ForwardFlightRotor(/*flap_inboard=*/false);
  ASSERT_GT(rotor.flap_hinge, rotor.lag_hinge);
  ExpectAlgorithmsAgree(MakeCase({rotor}, ForwardFlightObservers(rotor)), "forward flight, e_f > e_l");
}

TEST(RetardedVsSourceTime, AgreeInForwardFlightWithFlapHingeInboard) {
  const Rotor rotor = ForwardFlightRotor(/*flap_inboard=*/true);
  ASSERT_LT(rotor.flap_hinge, rotor.lag_hinge);
  ExpectAlgorithmsAgree(MakeCase({rotor}, ForwardFlightObservers(rotor)), "forward flight, e_f < e_l");
}

// The thickness term (compact monopole: position, velocity, acceleration
// and jerk of each station) by both algorithms, alone and with the loading
// term, in forward flight with flap, lag and elastic deflections.
TEST(RetardedVsSourceTime, AgreeOnTheThicknessTermInForwardFlight) {
  for (bool flap_inboard : {false, true}) {
    Rotor rotor = ForwardFlightRotor(flap_inboard);
    GiveVolumes(rotor, 0.45);
    ASSERT_TRUE(rotor.HasVolumes());
    const Case rc = MakeCase({rotor}, ForwardFlightObservers(rotor));
    const std::string hinges = flap_inboard ? "e_f < e_l" : "e_f > e_l";
    ExpectAlgorithmsAgree(rc, "forward flight, thickness only, " + hinges, Terms::kThickness);
    ExpectAlgorithmsAgree(rc, "forward flight, loading and thickness, " + hinges, Terms::kCaseDefault);
  }
}

}  // namespace
}  // namespace heron::physics_test
