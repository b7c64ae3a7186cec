// D_h's mean over each azimuth step (StepMeanSin2Phi; the rotor sum's
// default, RotorSelfNoiseOptions::step_mean_directivity) against a
// different quadrature of the same integral: the midpoint rule over S times
// as many azimuth steps, each loads step's section state held over its S
// sub-steps (S odd, so the sub-steps tile each step symmetrically)
// (docs/BROADBAND.md, "Near the disk's plane").
//
// 1. The closed form against composite Simpson quadrature of
//    r_z^2 / (r_y^2 + r_z^2) along the step's line (1e-9 relative): across
//    the lobe, on one side, far out, reversed, r_z through zero, the line
//    through the origin, and a step of almost no length (the centre's value).
// 2. One blade of the prepared sum's test rotor (bpm_rotor_fixture.hpp, 12
//    elements x 36 steps, 60 kt, every mechanism), exact shapes (no Doppler
//    ladder), 40 observers 20 R from the hub from 8 degrees above to 10
//    degrees below the disk's plane, swept over one step's period of
//    azimuth: every band within 40 dB of the strongest, against the
//    midpoint rule over 75 times the steps (converged: 125 change the worst
//    by 0.001 dB). Tolerance 0.2 dB (found 0.11: the other factors of D_h,
//    the distance and the Doppler factor are the step centre's, second
//    order in the step). The midpoint rule on the loads' own steps is 4.9
//    dB off there (the lobe hit or missed), and the test checks that it is
//    more than 3 dB off, so that it tells the two apart. 40 degrees below
//    the plane both are within 0.1 dB of the reference (found 0.04).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <sstream>
#include <vector>

#include "acoustics/broadband/element_frame.hpp"
#include "bpm_rotor_fixture.hpp"
#include "heron/acoustics/rotor_broadband.hpp"
#include "heron/base/units.hpp"

namespace heron {
namespace {

// The mean of r_z^2 / (r_y^2 + r_z^2) along the straight line from (y0, z0)
// to (y1, z1), by composite Simpson quadrature fine enough for the lobe.
double SimpsonMean(double y0, double z0, double y1, double z1) {
  const int n = 400000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const double y = y0 + t * (y1 - y0), z = z0 + t * (z1 - z0);
    const double f = y * y + z * z > 0.0 ? z * z / (y * y + z * z) : 0.0;
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return sum / (3.0 * n);
}

TEST(StepMeanSin2Phi, EqualsTheQuadratureAlongTheStep) {
  // (r_y, r_z) first and last: across the lobe with r_z held, on one side,
  // reversed, far out, r_z through zero, both through zero, the line through
  // the origin, and a diagonal passing near it.
  const double cases[][4] = {{-3.0, 0.5, 5.0, 0.5},   {2.0, 0.1, 9.0, 0.1},    {5.0, 0.5, -3.0, 0.5},
                             {-10.0, 0.01, 10.0, 0.01}, {40.0, 0.2, 41.0, 0.2}, {-2.0, 0.3, 3.0, -0.4},
                             {1.0, -1.0, 2.0, 1.5},    {-1.0, -2.0, 1.2, 2.4},  {-4.0, 1.0, 3.0, -0.9}};
  for (const auto& c : cases) {
    const double want = SimpsonMean(c[0], c[1], c[2], c[3]);
    const broadband::StepEnds ends{c[0], c[1], c[2], c[3]};
    EXPECT_NEAR(broadband::StepMeanSin2Phi(ends), want, 1e-9 * want + 1e-15)
        << c[0] << " " << c[1] << " " << c[2] << " " << c[3];
    const broadband::StepEnds mirrored{c[0], -c[1], c[2], -c[3]};
    EXPECT_NEAR(broadband::StepMeanSin2Phi(mirrored), want, 1e-9 * want + 1e-15) << "r_z's sign";
  }
  // A step of almost no length: the value at its centre.
  EXPECT_NEAR(broadband::StepMeanSin2Phi({4.0, 1.0, 4.0 + 1e-12, 1.0}), 1.0 / 17.0, 1e-13);
  EXPECT_EQ(broadband::StepMeanSin2Phi({4.0, 1.0, 4.0, 1.0}), 1.0 / 17.0);
  EXPECT_EQ(broadband::StepMeanSin2Phi({-1.0, 0.0, 1.0, 0.0}), 0.0);
}

// One blade of the fixture rotor; refine > 1: its loads held over `refine`
// sub-steps each.
bpm_test::Fixture OneBlade(int refine) {
  bpm_test::Fixture x = bpm_test::MakeRotor();
  x.rotor.num_blades = 1;
  if (refine == 1) return x;
  const int E = x.aero.elements, A = x.aero.azimuths;
  BladeAerodynamics fine = x.aero;
  fine.azimuths = A * refine;
  fine.speed.clear();
  fine.alpha.clear();
  for (int m = 0; m < A * refine; ++m) {
    const int loads = ((m + refine / 2) / refine) % A;
    for (int e = 0; e < E; ++e) {
      fine.speed.push_back(x.aero.speed[static_cast<std::size_t>(loads) * E + e]);
      fine.alpha.push_back(x.aero.alpha[static_cast<std::size_t>(loads) * E + e]);
    }
  }
  x.aero = fine;
  return x;
}

std::vector<double> BandSums(const RotorBroadband& t, const Vec3& o) {
  RotorBroadbandScratch w;
  std::vector<double> ms(kSelfNoiseMechanisms * static_cast<std::size_t>(t.bands));
  RotorBroadbandAtObserver(t, o, w, ms);
  std::vector<double> sum(static_cast<std::size_t>(t.bands), 0.0);
  for (int i = 0; i < t.bands; ++i)
    for (int j = 0; j < kSelfNoiseMechanisms; ++j) sum[i] += ms[static_cast<std::size_t>(j) * t.bands + i];
  return sum;
}

struct Deviation {
  double step_mean = 0.0, midpoint = 0.0;
};

// The largest |dB| of the step mean and of the midpoint rule on the loads'
// steps against the refined midpoint rule, over bands within 40 dB of the
// reference's strongest, at observers 20 R from the hub at these
// elevations below the disk (deg) and azimuths over one step's period.
Deviation Sweep(const std::vector<double>& elevations_deg, std::string& where) {
  constexpr int kRefine = 75;
  const bpm_test::Fixture base = OneBlade(1), fine = OneBlade(kRefine);
  RotorSelfNoiseOptions mid = base.options;
  mid.step_mean_directivity = false;
  const std::vector<double> bands = bpm_test::Bands();
  const RotorBroadband stepped = PrepareRotorBroadband(base.rotor, base.aero, 340.0, 1.5e-5, bands, base.options, 0);
  const RotorBroadband midpoint = PrepareRotorBroadband(base.rotor, base.aero, 340.0, 1.5e-5, bands, mid, 0);
  const RotorBroadband reference = PrepareRotorBroadband(fine.rotor, fine.aero, 340.0, 1.5e-5, bands, mid, 0);
  const double distance = 20.0 * base.rotor.radius;
  const double step_deg = 360.0 / base.aero.azimuths;
  Deviation d;
  std::ostringstream worst;
  for (double elevation : elevations_deg) {
    for (int k = 0; k < 5; ++k) {
      const double az = (30.0 + step_deg * k / 5.0) * kRadPerDeg, el = elevation * kRadPerDeg;
      const Vec3 o{base.rotor.hub_position[0] + distance * std::cos(el) * std::cos(az),
                   base.rotor.hub_position[1] + distance * std::cos(el) * std::sin(az),
                   base.rotor.hub_position[2] - distance * std::sin(el)};
      const std::vector<double> want = BandSums(reference, o), a = BandSums(stepped, o), b = BandSums(midpoint, o);
      const double peak = *std::max_element(want.begin(), want.end());
      for (std::size_t i = 0; i < want.size(); ++i) {
        if (!(want[i] > 1e-4 * peak)) continue;
        const double ea = std::abs(10.0 * std::log10(a[i] / want[i]));
        const double eb = std::abs(10.0 * std::log10(b[i] / want[i]));
        if (ea > d.step_mean) {
          d.step_mean = ea;
          worst.str("");
          worst << "elevation " << elevation << " deg, azimuth " << az / kRadPerDeg << " deg, band " << bands[i]
                << " Hz";
        }
        d.midpoint = std::max(d.midpoint, eb);
      }
    }
  }
  where = worst.str();
  return d;
}

TEST(BroadbandStepMean, ConvergesNearTheDiskPlaneWhereTheMidpointRuleDoesNot) {
  std::string where;
  const Deviation d = Sweep({-8.0, -3.0, -1.0, 1.0, 2.0, 4.0, 7.0, 10.0}, where);
  EXPECT_LT(d.step_mean, 0.2) << "the step mean, worst at " << where;
  EXPECT_GT(d.midpoint, 3.0) << "the midpoint rule on the loads' steps should miss the lobe here";
  std::printf("near the disk plane: step mean %.3f dB (worst at %s), midpoint rule %.3f dB\n", d.step_mean,
              where.c_str(), d.midpoint);
}

TEST(BroadbandStepMean, AwayFromTheDiskPlaneBothRulesAgree) {
  std::string where;
  const Deviation d = Sweep({40.0}, where);
  EXPECT_LT(d.step_mean, 0.1) << where;
  EXPECT_LT(d.midpoint, 0.1);
  std::printf("40 deg below the disk: step mean %.3f dB, midpoint rule %.3f dB\n", d.step_mean, d.midpoint);
}

}  // namespace
}  // namespace heron
