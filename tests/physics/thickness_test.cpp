// The thickness term: a compact element of volume V moving with the blade,
//   p_T = (rho0 V / 4 pi) d^2/dt^2 [1 / (r |1 - M_r|)]_ret.
//
// 1. The written-out formula (src/acoustics/simd/compact_f1a.hpp, ThicknessSum) against
//    its definition: 1 / (r |1 - M_r|) at the emission time of each observer
//    time (Newton on c (t - tau) = |x - y(tau)|), differenced twice in
//    observer time at a fixed point (steps 2e-4 s and 1e-4 s, Richardson
//    extrapolated: truncation O(h^4 (Omega / D)^4) ~ 1e-8 relative for
//    Omega = 29 rad/s and D >~ 0.5; rounding eps f / h^2 ~ 1e-9 relative).
//    Tolerance 1e-5 of the largest pressure over the samples: a wrong or
//    missing term (the near-field terms are 1e-1 of the far field at
//    r = 5 R) shows at 1e-3 or more.
// 2. Far-field hover (the thickness analogue of Gutin's formula): harmonic m
//    of a B-bladed rotor has peak amplitude
//      p_m = rho0 (m B Omega)^2 B sum_i V_i J_mB(m B Omega r_i sin(theta) / c) / (2 pi S)
//    at distance S and angle theta from the axis. Derivation: far away,
//    p_T = (rho0 V / 4 pi S) d^2/dt^2 [1 / (1 - M_r)]; with dt = (1 - M_r)
//    dtau its Fourier coefficient at m B Omega is (1 / T_rev) times the
//    integral over a revolution of exp(i m B Omega (tau - r_i sin(theta)
//    cos(Omega tau) / c)) dtau, = i^{-mB} J_mB(m B Omega r_i sin(theta) / c)
//    for one blade; the B blades multiply it by B, the peak amplitude of a
//    real harmonic is twice the coefficient, and d^2/dt^2 brings (m B
//    Omega)^2. The stations add with the same phase (a straight blade).
//    Tolerance 0.05 dB at 100 R for every harmonic within 60 dB of the
//    m = 1 level at that angle (as for Gutin's loading formula: the
//    neglected terms are O(R / S) and in quadrature, so O((R / S)^2) in
//    level).
// 3. Per-station volumes read from a case sum to what its file says
//    (checked by reading the file with toml++ directly), and imperial
//    section areas and spans convert by ft^2 and ft.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "heron/acoustics/acoustics.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/base/error.hpp"
#include "heron/source/phase_one.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

double Norm(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Emission time of a station heard at the fixed point x at time t, by Newton.
double EmissionTime(const Rotor& rotor, const StationModel& station, double psi_b, const Vec3& x, double t,
                    double c0) {
  double tau = t - Norm(x.data()) / c0;
  for (int iter = 0; iter < 60; ++iter) {
    const SourceState s = EvaluateExactSource(rotor, station, psi_b, tau, Geometry::kCorrect);
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = x[i] - s.y[i];
    const double r = Norm(d);
    const double g = c0 * (t - tau) - r;
    const double dg = -c0 + (d[0] * s.v[0] + d[1] * s.v[1] + d[2] * s.v[2]) / r;
    const double step = g / dg;
    tau -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(tau))) break;
  }
  return tau;
}

// 1 / (r |1 - M_r|) at the emission time of observer time t.
double Monopole(const Rotor& rotor, const StationModel& station, double psi_b, const Vec3& x, double t,
                double c0) {
  const double tau = EmissionTime(rotor, station, psi_b, x, t, c0);
  const SourceState s = EvaluateExactSource(rotor, station, psi_b, tau, Geometry::kCorrect);
  double d[3];
  for (int i = 0; i < 3; ++i) d[i] = x[i] - s.y[i];
  const double r = Norm(d);
  const double M_r = (d[0] * s.v[0] + d[1] * s.v[1] + d[2] * s.v[2]) / (r * c0);
  return 1.0 / (r * std::abs(1.0 - M_r));
}

TEST(Thickness, FormulaEqualsTheSecondObserverTimeDerivativeOfItsDefinition) {
  const Rotor rotor = ForwardFlightRotor(/*flap_inboard=*/true);
  const std::vector<StationModel> stations = BuildStationModels(rotor);
  const double c0 = 340.0, h = 2e-4, mass = 4.0 * kPi;  // rho0 V = 4 pi kg: p_T = the bracket's d2/dt2
  const Vec3& hub = rotor.hub_position;
  const double R = rotor.radius;
  const std::vector<Vec3> points = {{hub[0] + 4 * R, hub[1] + 2 * R, hub[2] - 1 * R},
                                    {hub[0] - 3 * R, hub[1] - 3 * R, hub[2] - 2 * R},
                                    {hub[0] + 1 * R, hub[1] + 5 * R, hub[2] + 0.3 * R}};
  double scale = 0.0, worst = 0.0;
  struct Sample { double formula, difference; };
  std::vector<Sample> samples;
  for (const Vec3& x : points) {
    for (int n : {0, 2, 4}) {
      for (int i = 0; i < 9; ++i) {
        const double t = 0.5 + 0.0123 * i;
        const double psi_b = rotor.psi0;
        const double tau = EmissionTime(rotor, stations[n], psi_b, x, t, c0);
        const SourceState s = EvaluateExactSource(rotor, stations[n], psi_b, tau, Geometry::kCorrect);
        double d[3];
        for (int k = 0; k < 3; ++k) d[k] = x[k] - s.y[k];
        const double formula = CompactThicknessPressure(d, Norm(d), s.v, s.a, s.j, mass, c0);
        const auto second_difference = [&](double step) {
          return (Monopole(rotor, stations[n], psi_b, x, t + step, c0) -
                  2.0 * Monopole(rotor, stations[n], psi_b, x, t, c0) +
                  Monopole(rotor, stations[n], psi_b, x, t - step, c0)) / (step * step);
        };
        // Richardson: the h^2 term of the truncation cancels.
        const double difference = (4.0 * second_difference(0.5 * h) - second_difference(h)) / 3.0;
        samples.push_back({formula, difference});
        scale = std::max(scale, std::abs(difference));
      }
    }
  }
  for (const Sample& q : samples) worst = std::max(worst, std::abs(q.formula - q.difference) / scale);
  std::cout << "thickness formula vs second difference: worst " << worst << " of " << scale << " Pa\n";
  EXPECT_LT(worst, 1e-5) << "ThicknessSum must equal d^2/dt^2 [1 / (r |1 - M_r|)] at a fixed point (central "
                            "second differences in observer time, h = 2e-4 and 1e-4 s, extrapolated) to 1e-5 "
                            "of the largest value "
                         << scale << " Pa";
}

// A hovering rotor of B blades with stations from 0.3 R to 0.95 R, each a
// NACA 0012-like section of chord 0.4 m; loads as the Gutin case (unused:
// the thickness term alone is run).
Rotor HoverWithVolumes(int blades) {
  HoverRotor h;
  h.blades = blades;
  Rotor rotor = h.Build();
  const BladeStation base = rotor.stations[0];
  rotor.stations.clear();
  for (double x : {0.3, 0.45, 0.6, 0.7, 0.8, 0.88, 0.95}) {
    BladeStation s = base;
    s.r_over_R = x;
    rotor.stations.push_back(s);
  }
  GiveVolumes(rotor, 0.4);
  return rotor;
}

double HoverThicknessAmplitude(const Rotor& rotor, double rho0, double c0, int m, double S, double theta) {
  const double B = rotor.num_blades, W = rotor.omega, mBW = m * B * W;
  double sum = 0.0;
  for (int n = 0; n < static_cast<int>(rotor.stations.size()); ++n) {
    sum += rotor.stations[n].Volume() *
           std::cyl_bessel_j(static_cast<double>(m * rotor.num_blades), mBW * rotor.StationRadius(n) * std::sin(theta) / c0);
  }
  return std::abs(rho0 * mBW * mBW * B * sum / (2.0 * kPi * S));
}

class ThicknessHover : public ::testing::TestWithParam<int> {};

TEST_P(ThicknessHover, HarmonicsMatchTheFarFieldBesselSumAt100R) {
  const int B = GetParam();
  const Rotor rotor = HoverWithVolumes(B);
  const double c0 = 340.0, S = 100.0 * rotor.radius;
  const double angles_deg[] = {30, 60, 80, 90, 100, 120, 150};
  std::vector<Vec3> observers;
  for (double th : angles_deg) observers.push_back(Spherical(S, th * kRadPerDeg, 0.4));
  const Case rc = MakeCase({rotor}, observers, c0);
  RunOptions options;
  options.harmonics = 6;
  options.terms = Terms::kThickness;
  const Footprint fp = EvaluateFootprint(rc, options);
  const RotorSpectra& spec = fp.rotors.at(0);
  double worst = 0.0;
  for (std::size_t j = 0; j < observers.size(); ++j) {
    const double theta = angles_deg[j] * kRadPerDeg;
    const double first = 20.0 * std::log10(HoverThicknessAmplitude(rotor, rc.rho0, c0, 1, S, theta));
    for (int m = 1; m <= 6; ++m) {
      const double expected = 20.0 * std::log10(HoverThicknessAmplitude(rotor, rc.rho0, c0, m, S, theta));
      if (expected < first - 60.0) continue;
      const double found = 20.0 * std::log10(spec.Amplitude(static_cast<int>(j), m));
      worst = std::max(worst, std::abs(found - expected));
      EXPECT_NEAR(found, expected, 0.05)
          << "B = " << B << ", theta = " << angles_deg[j] << " deg from the axis, 100 R, harmonic " << m
          << ": the far-field Bessel sum gives " << expected << " dB re 1 Pa peak; the thickness term must "
          << "agree within 0.05 dB (its near-field and geometry corrections are O((R / S)^2) in level)";
    }
  }
  std::cout << "B = " << B << ": worst |HERON - Bessel sum| at 100 R = " << worst << " dB\n";
}

INSTANTIATE_TEST_SUITE_P(Blades, ThicknessHover, ::testing::Values(2, 4));

TEST(Thickness, StationVolumesSumToWhatTheCaseFileSays) {
  const std::string path = std::string(HERON_SOURCE_DIR) + "/configs/h34-footprint-thickness.toml";
  const Case rc = ReadConfig(path);
  ASSERT_EQ(rc.rotors.size(), 1u);
  const Rotor& rotor = rc.rotors[0];
  ASSERT_TRUE(rotor.HasVolumes());
  // The file read on its own (SI case: m^2 and m).
  const toml::table file = toml::parse_file(path);
  double expected = 0.0, spans = 0.0;
  const toml::array& stations = *file["rotor"][0]["station"].as_array();
  for (const toml::node& node : stations) {
    const toml::table& s = *node.as_table();
    expected += s["section_area"].value_or(0.0) * s["span"].value_or(0.0);
    spans += s["span"].value_or(0.0);
  }
  double volume = 0.0, span = 0.0;
  for (const BladeStation& s : rotor.stations) {
    volume += s.Volume();
    span += s.span;
  }
  EXPECT_NEAR(volume, expected, 1e-15 * expected)
      << "the stations' volumes (section_area x span) must sum to the file's " << expected << " m^3 per blade";
  EXPECT_NEAR(span, spans, 1e-12 * spans) << "the spans must sum to the file's " << spans << " m";
  EXPECT_LE(span, rotor.radius) << "the spans may not exceed the blade";
}

TEST(Thickness, ImperialAreasAndSpansConvertBySquareFeetAndFeet) {
  const std::string text = R"(units = "imperial"
observers = [[500.0, 0.0, 0.0]]
[atmosphere]
speed_of_sound = 1117.0
density = 0.002378
[[rotor]]
rpm = 200.0
radius = 28.0
blades = 4
hub_position = [0.0, 0.0, 0.0]
[[rotor.station]]
r_over_R = 0.5
normal_force = { cos = [100.0] }
section_area = 1.5
span = 4.0
[[rotor.station]]
r_over_R = 0.75
normal_force = { cos = [100.0] }
section_area = 1.0
span = 2.0
)";
  const Case rc = ParseConfig(text, "imperial.toml");
  const double ft = 0.3048;
  const double volume = rc.rotors[0].stations[0].Volume() + rc.rotors[0].stations[1].Volume();
  EXPECT_NEAR(volume, (1.5 * 4.0 + 1.0 * 2.0) * ft * ft * ft, 1e-15)
      << "8 ft^3 per blade (1.5 ft^2 x 4 ft + 1 ft^2 x 2 ft) is 0.2265348 m^3";
  EXPECT_NEAR(rc.rho0, 0.002378 * 515.378818, 1e-9) << "slug/ft^3 -> kg/m^3";
}

// Without station volumes the thickness term cannot be asked for: the error
// names the option.
TEST(Thickness, AskingForThicknessWithoutVolumesNamesTheOption) {
  HoverRotor h;
  const Case rc = MakeCase({h.Build()}, {{500.0, 0.0, 0.0}}, h.c0);
  RunOptions options;
  options.terms = Terms::kLoadingAndThickness;
  try {
    (void)ComputePhaseOne(rc, options);
    FAIL() << "--terms loading,thickness on a case without volumes must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--terms"), std::string::npos) << e.what();
  }
  options.terms = Terms::kCaseDefault;
  EXPECT_EQ(DescribeTerms(rc, options), "") << "a case without volumes says nothing (loading only, as always)";
}

// heron1 mode stays loading-only and says so; asking it for thickness is refused.
TEST(Thickness, Heron1ModeIsLoadingOnlyAndSaysSo) {
  Rotor rotor = HoverWithVolumes(4);
  const Case rc = MakeCase({rotor}, {{500.0, 0.0, 0.0}});
  RunOptions options;
  options.mode = Mode::kHeron1;
  EXPECT_FALSE(ResolveTerms(rc, options).thickness);
  EXPECT_NE(DescribeTerms(rc, options).find("heron1 mode has no thickness term"), std::string::npos)
      << DescribeTerms(rc, options);
  options.terms = Terms::kThickness;
  EXPECT_THROW((void)ResolveTerms(rc, options), InputError) << "--terms thickness with --mode heron1";
}

// The total is the coherent sum of the two terms per harmonic.
TEST(Thickness, TotalIsTheCoherentSumOfLoadingAndThickness) {
  Rotor rotor = ForwardFlightRotor();
  GiveVolumes(rotor, 0.45);
  const Vec3& hub = rotor.hub_position;
  const Case rc = MakeCase({rotor}, {{hub[0] + 30.0, hub[1] + 20.0, hub[2] - 40.0}, {hub[0] - 60.0, hub[1], 0.0}});
  RunOptions options;
  options.samples = 512;  // the same quadrature for the three runs
  options.terms = Terms::kLoading;
  const Footprint loading = EvaluateFootprint(rc, options);
  options.terms = Terms::kThickness;
  const Footprint thickness = EvaluateFootprint(rc, options);
  options.terms = Terms::kCaseDefault;
  const Footprint both = EvaluateFootprint(rc, options);
  const RotorSpectra &L = loading.rotors[0], &T = thickness.rotors[0], &A = both.rotors[0];
  double scale = 0.0;
  for (std::size_t i = 0; i < A.p_cos_pa.size(); ++i) scale = std::max(scale, std::hypot(A.p_cos_pa[i], A.p_sin_pa[i]));
  for (std::size_t i = 0; i < A.p_cos_pa.size(); ++i) {
    EXPECT_NEAR(A.p_cos_pa[i], L.p_cos_pa[i] + T.p_cos_pa[i], 1e-12 * scale) << "C at index " << i;
    EXPECT_NEAR(A.p_sin_pa[i], L.p_sin_pa[i] + T.p_sin_pa[i], 1e-12 * scale) << "S at index " << i;
  }
}

}  // namespace
}  // namespace heron::physics_test
