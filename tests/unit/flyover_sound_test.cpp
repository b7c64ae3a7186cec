// The flyover's sound synthesised from a history (heron/flyover/sound.hpp)
// against histories whose signal is known in closed form: a level held
// for T seconds, a frequency ramp, two harmonics at once; the history CSV's
// header and the emitting hub's defining equation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "heron/flyover/sound.hpp"

namespace {

constexpr double kP0 = 20e-6;  // Pa

// A history of `steps` steps of dt from t = 0, one source, harmonics with
// the levels and frequencies the functions give at each step's centre.
heron::ObserverHistory MakeHistory(int steps, double dt, std::vector<double (*)(double)> level_db,
                                   std::vector<double (*)(double)> frequency_hz) {
  heron::ObserverHistory h;
  h.observer = 1;
  h.sources = {"1"};
  h.harmonics = static_cast<int>(level_db.size());
  for (int i = 0; i < steps; ++i) {
    heron::HistoryStep s;
    s.sample.t_end = (i + 1) * dt;
    s.sample.dt = dt;
    const double t = (i + 0.5) * dt;
    for (std::size_t k = 0; k < level_db.size(); ++k) {
      s.spl_db.push_back(level_db[k](t));
      s.frequency_hz.push_back(frequency_hz[k](t));
      s.phase_rad.push_back(0.3 * static_cast<double>(k));
    }
    double ms = 0.0;
    for (double L : s.spl_db) ms += kP0 * kP0 * std::pow(10.0, L / 10.0);
    s.sample.ms_a = s.sample.ms_z = ms;
    h.steps.push_back(s);
  }
  return h;
}

double Energy(const heron::FlyoverSound& sound) {
  double e = 0.0;
  for (double p : sound.pressure_pa) e += p * p / sound.sample_rate_hz;
  return e;
}

// The energy the two raised-cosine fades take: each keeps int w^2 = 3/8 of
// its length.
constexpr double kFadeLossS = 2.0 * (1.0 - 3.0 / 8.0) * heron::kWavFadeS;

TEST(FlyoverSound, ALevelHeldForTSecondsHasExposureLPlus10LgT) {
  const heron::ObserverHistory h =
      MakeHistory(20, 0.5, {[](double) { return 80.0; }}, {[](double) { return 100.0; }});
  const heron::FlyoverSound sound = heron::SynthesiseFlyover(h);
  ASSERT_EQ(sound.pressure_pa.size(), 480000u) << "10 s at 48 kHz";
  EXPECT_EQ(sound.t_start_s, 0.0);
  const double sel = 10.0 * std::log10(Energy(sound) / (kP0 * kP0));
  // SEL = L + 10 lg(T / 1 s), T the record less what the fades take; the
  // rest is the sine's incomplete last cycle, < 1e-4 dB.
  EXPECT_NEAR(sel, 80.0 + 10.0 * std::log10(10.0 - kFadeLossS), 1e-4);
  // Amplitude sqrt(2) p_rms at 80 dB: 0.2828 Pa.
  EXPECT_NEAR(sound.peak_pa, std::sqrt(2.0) * kP0 * 1e4, 1e-6);
}

TEST(FlyoverSound, AFrequencyRampHasThePhaseOfItsIntegralWithNoJump) {
  // f from 100 Hz to 200 Hz linearly over 10 s: the monotone interpolant of
  // points on a line is the line, so the phase is 2 pi (100 t + 5 t^2),
  // 1500 cycles.
  const heron::ObserverHistory h = MakeHistory(20, 0.5, {[](double) { return 80.0; }},
                                               {[](double t) { return 100.0 + 10.0 * t; }});
  const heron::FlyoverSound sound = heron::SynthesiseFlyover(h);
  const std::vector<double>& p = sound.pressure_pa;
  int crossings = 0;
  double largest_step = 0.0;
  for (std::size_t n = 1; n < p.size(); ++n) {
    if (p[n - 1] < 0.0 && p[n] >= 0.0) ++crossings;
    largest_step = std::max(largest_step, std::abs(p[n] - p[n - 1]));
  }
  // Before the first knot (0.25 s) and after the last (9.75 s) the
  // frequency is held (102.5 Hz, 197.5 Hz): +0.3125 and -0.3125 cycles
  // against the line, which cancel.
  EXPECT_NEAR(crossings, 1500, 1) << "zero crossings = int f dt";
  // A continuous phase: no sample-to-sample step beyond 2 pi f_max A / fs.
  const double amplitude = std::sqrt(2.0) * kP0 * 1e4;
  EXPECT_LE(largest_step, 2.0 * std::numbers::pi * 200.0 * amplitude / 48000.0 * 1.001);
}

TEST(FlyoverSound, TwoHarmonicsAddByEnergyAndAHarmonicAboveNyquistIsLeftOut) {
  const heron::ObserverHistory h =
      MakeHistory(40, 0.25, {[](double) { return 70.0; }, [](double) { return 76.0; }, [](double) { return 60.0; }},
                  {[](double) { return 15.0; }, [](double) { return 30.0; }, [](double) { return 30000.0; }});
  const heron::FlyoverSound sound = heron::SynthesiseFlyover(h);
  EXPECT_EQ(sound.dropped_harmonics, 1);
  // Away from the fades, over [0.5 s, 9.5 s) = 135 periods of the 15 Hz
  // fundamental, the cross term averages out: the mean square is the sum.
  double energy = 0.0;
  for (std::size_t n = 24000; n < 456000; ++n) energy += sound.pressure_pa[n] * sound.pressure_pa[n] / 48000.0;
  const double expected = 10.0 * std::log10(std::pow(10.0, 7.0) + std::pow(10.0, 7.6)) + 10.0 * std::log10(9.0);
  EXPECT_NEAR(10.0 * std::log10(energy / (kP0 * kP0)), expected, 1e-4);
}

TEST(FlyoverHistory, HarmonicColumnsArePrefixedPerSourceOnlyWhenThereAreSeveral) {
  EXPECT_EQ(heron::FlyoverHistoryCsvSink::Header({"1"}, 2),
            "observer,t_s,t_end_s,dt_s,hub_x_m,hub_y_m,hub_z_m,la_db,las_db,laf_db,l1_db,f1_hz,l2_db,f2_hz");
  EXPECT_EQ(heron::FlyoverHistoryCsvSink::Header({"2", "1+3"}, 1),
            "observer,t_s,t_end_s,dt_s,hub_x_m,hub_y_m,hub_z_m,la_db,las_db,laf_db,s2_l1_db,s2_f1_hz,s1+3_l1_db,"
            "s1+3_f1_hz");
}

TEST(FlyoverHistory, TheEmittingHubIsWhereSoundLeavingItThenArrivesAtTheReceptionTime) {
  // A climbing, turned leg at 60 m/s: the hub at t - s with |x_o - x_h(t - s)| = c0 s.
  heron::FlightLeg leg;
  leg.start = {-500.0, 100.0, 80.0};
  leg.velocity = {48.0, -30.0, 18.0};
  leg.t_start = 0.0;
  leg.t_end = 20.0;
  const double c0 = 340.0;
  for (const heron::Vec3& x_o : {heron::Vec3{0.0, 0.0, 1.2}, heron::Vec3{-900.0, 400.0, 0.0}}) {
    for (double t : {0.5, 7.0, 19.0}) {
      const heron::Vec3 hub = heron::EmittingHub(leg, x_o, t, c0);
      const double r = std::hypot(x_o[0] - hub[0], x_o[1] - hub[1], x_o[2] - hub[2]);
      const heron::Vec3 expected = leg.Position(t - r / c0);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(hub[i], expected[i], 1e-9) << "emitted r / c0 before t, on the leg's line";
    }
  }
}

}  // namespace
