// The exact source model: derivatives and geometry.
//
// EvaluateExactSource carries time derivatives by forward-mode jets. The
// independent reference is a central finite difference in source time of
// the same function's values (step h = 1e-5 s): velocity vs FD of position,
// acceleration vs FD of velocity, ldot vs FD of the force on the air.
// Tolerance: 1e-6 of the scale of the derivative (its largest norm over the
// samples). The FD truncation error is h^2 |f'''| / 6, with |f'''| ~
// Omega^2 |f'|, i.e. ~1e-8 relative for Omega ~ 30 rad/s; rounding adds
// ~eps |f| / h ~ 1e-9 relative. So 1e-6 leaves margin yet catches any wrong
// or missing derivative term (those are O(1e-3) or larger: the smallest
// inputs here, e.g. the roll rate, change velocities by > 1e-3 relative).
//
// Geometry (docs/EQUATIONS.md, "Axes" and "Blade geometry"): with no flap, lag or
// deflection the station is at distance r in the x'y' plane and blade 0 at
// psi = 0 points along -x'; the flap-inboard geometry with e_f = e_l puts the
// station at e_f + (r - e_f) cos(beta) in plane, while the 1969 equation
// list's version (Geometry::kAsPrinted1969) puts it at
// e_f + e_l cos(beta) + (r + e_l) cos(beta). Tolerance 1e-12 m (rounding).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "heron/source/kinematics.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

constexpr double kStep = 1e-5;            // s
constexpr double kRelativeTolerance = 1e-6;

double Norm(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

struct Variant {
  std::string name;
  Rotor rotor;
};

std::vector<Variant> Variants() {
  std::vector<Variant> out;
  out.push_back({"lag hinge inboard (e_f > e_l)", ForwardFlightRotor(false, true)});
  out.push_back({"flap hinge inboard (e_f < e_l)", ForwardFlightRotor(true, true)});
  Rotor equal = ForwardFlightRotor(false, true);
  equal.flap_hinge = equal.lag_hinge = 0.35;
  out.push_back({"coincident hinges (e_f = e_l)", equal});
  out.push_back({"no pitch or roll rate", ForwardFlightRotor(false, false)});
  return out;
}

// Worst FD-vs-jet difference of one derivative over all samples, relative
// to the scale (largest norm) of that derivative.
struct Residual {
  double worst = 0.0;
  double scale = 0.0;
};

TEST(Kinematics, ExactDerivativesMatchFiniteDifferences) {
  for (const Variant& variant : Variants()) {
    const Rotor& rotor = variant.rotor;
    ASSERT_NE(rotor.hub_velocity[1], 0.0) << "the heading chi must not be zero here";
    ASSERT_NE(rotor.zeta.cos.size(), 1u) << "the lag series must not be trivial";
    const std::vector<StationModel> stations = BuildStationModels(rotor);
    Residual vel, acc, jerk, force;
    // Samples: every station, every blade, source times over two revolutions.
    struct Sample { SourceState s, minus, plus; };
    std::vector<Sample> samples;
    const double revolution = 2.0 * kPi / rotor.omega;
    for (std::size_t n = 0; n < stations.size(); ++n) {
      for (int b = 0; b < rotor.num_blades; ++b) {
        const double psi_b = rotor.psi0 + 2.0 * kPi * b / rotor.num_blades;
        for (int i = 0; i < 7; ++i) {
          const double tau = -0.3 * revolution + 0.31 * revolution * i;
          samples.push_back({EvaluateExactSource(rotor, stations[n], psi_b, tau, Geometry::kCorrect),
                             EvaluateExactSource(rotor, stations[n], psi_b, tau - kStep, Geometry::kCorrect),
                             EvaluateExactSource(rotor, stations[n], psi_b, tau + kStep, Geometry::kCorrect)});
        }
      }
    }
    for (const Sample& q : samples) {
      vel.scale = std::max(vel.scale, Norm(q.s.v));
      acc.scale = std::max(acc.scale, Norm(q.s.a));
      jerk.scale = std::max(jerk.scale, Norm(q.s.j));
      force.scale = std::max(force.scale, Norm(q.s.ldot));
    }
    for (const Sample& q : samples) {
      double dv[3], da[3], dj[3], dl[3];
      for (int i = 0; i < 3; ++i) {
        dv[i] = (q.plus.y[i] - q.minus.y[i]) / (2 * kStep) - q.s.v[i];
        da[i] = (q.plus.v[i] - q.minus.v[i]) / (2 * kStep) - q.s.a[i];
        dj[i] = (q.plus.a[i] - q.minus.a[i]) / (2 * kStep) - q.s.j[i];
        dl[i] = (q.plus.l[i] - q.minus.l[i]) / (2 * kStep) - q.s.ldot[i];
      }
      vel.worst = std::max(vel.worst, Norm(dv) / vel.scale);
      acc.worst = std::max(acc.worst, Norm(da) / acc.scale);
      jerk.worst = std::max(jerk.worst, Norm(dj) / jerk.scale);
      force.worst = std::max(force.worst, Norm(dl) / force.scale);
    }
    std::cout << variant.name << ": velocity " << vel.worst << ", acceleration " << acc.worst
              << ", jerk " << jerk.worst << ", force rate " << force.worst << " (relative to " << vel.scale << " m/s, "
              << acc.scale << " m/s^2, " << force.scale << " N/s)\n";
    EXPECT_LT(vel.worst, kRelativeTolerance)
        << variant.name << ": the jet velocity must equal the central difference of the "
           "position (h = 1e-5 s) to 1e-6 of the velocity scale " << vel.scale << " m/s";
    EXPECT_LT(acc.worst, kRelativeTolerance)
        << variant.name << ": the jet acceleration must equal the central difference of the "
           "velocity to 1e-6 of the acceleration scale " << acc.scale << " m/s^2";
    EXPECT_LT(jerk.worst, kRelativeTolerance)
        << variant.name << ": the jet jerk (third derivative, the thickness term's) must equal the "
           "central difference of the acceleration to 1e-6 of the jerk scale " << jerk.scale << " m/s^3";
    EXPECT_LT(force.worst, kRelativeTolerance)
        << variant.name << ": the jet force rate must equal the central difference of the force "
           "on the air to 1e-6 of the force-rate scale " << force.scale << " N/s";
  }
}

// A rotor with given hinges and nothing else, for the geometry checks.
Rotor Bare(double ef, double el) {
  Rotor rotor;
  rotor.radius = 5.0;
  rotor.omega = 30.0;
  rotor.num_blades = 4;
  rotor.flap_hinge = ef;
  rotor.lag_hinge = el;
  return rotor;
}

BladeElementJets Element(double psi, double beta, double zeta = 0.0) {
  BladeElementJets e;
  e.psi = Constant(psi);
  e.beta = e.beta_prime = Constant(beta);
  e.zeta = e.zeta_prime = Constant(zeta);
  return e;
}

TEST(Kinematics, RigidBladeLiesInShaftPlaneAtItsRadius) {
  for (const auto& [ef, el] : {std::pair{0.0, 0.0}, {0.3, 0.6}, {0.6, 0.3}, {0.5, 0.5}}) {
    const Rotor rotor = Bare(ef, el);
    const double r = 3.7;
    for (double psi_deg : {0.0, 37.0, 90.0, 200.0, 315.0}) {
      const double psi = psi_deg * kRadPerDeg;
      const ShaftState s = ShaftAxes(rotor, r, Element(psi, 0.0), Geometry::kCorrect);
      EXPECT_NEAR(std::hypot(s.x[0].v, s.x[1].v), r, 1e-12)
          << "e_f = " << ef << ", e_l = " << el << ", psi = " << psi_deg
          << " deg: with beta = zeta = 0 and no deflection the station must be r from the hub";
      EXPECT_NEAR(s.x[2].v, 0.0, 1e-12) << "and in the x'y' plane";
      // e_r(psi) = (-cos psi, -sin psi, 0): psi from -x', clockwise from above.
      EXPECT_NEAR(s.x[0].v, -r * std::cos(psi), 1e-12) << "psi = " << psi_deg << " deg";
      EXPECT_NEAR(s.x[1].v, -r * std::sin(psi), 1e-12) << "psi = " << psi_deg << " deg";
    }
  }
}

TEST(Kinematics, BladeZeroAtZeroAzimuthPointsAft) {
  Rotor rotor = Bare(0.0, 0.0);
  BladeStation st;
  st.r_over_R = 0.8;
  rotor.stations.push_back(st);
  const std::vector<StationModel> models = BuildStationModels(rotor);
  // Hub at rest at the origin, shaft vertical: X = x', Y = -y', Z = -z'.
  const SourceState s = EvaluateExactSource(rotor, models[0], rotor.psi0, 0.0, Geometry::kCorrect);
  EXPECT_NEAR(s.y[0], -4.0, 1e-12) << "blade 0 at psi = 0 points along -x' (aft): azimuth is "
                                      "measured from -x' (EQUATIONS.md)";
  EXPECT_NEAR(s.y[1], 0.0, 1e-12);
  EXPECT_NEAR(s.y[2], 0.0, 1e-12);
  // Direction of motion e_psi(0) = (0, -1, 0) in shaft axes: port, i.e. +Y.
  EXPECT_NEAR(s.v[0], 0.0, 1e-9);
  EXPECT_NEAR(s.v[1], rotor.omega * 4.0, 1e-9)
      << "at psi = 0 the blade moves along e_psi = (0, -1, 0) in shaft axes, +Y in fixed axes "
         "(clockwise seen from above)";
}

TEST(Kinematics, FlapInboardGeometryCorrectAndAsPrinted) {
  const double ef = 1.0, el = 1.0, r = 4.0, beta = 10.0 * kRadPerDeg, psi = 0.7;
  const Rotor rotor = Bare(ef, el);
  const ShaftState correct = ShaftAxes(rotor, r, Element(psi, beta), Geometry::kCorrect);
  const ShaftState printed = ShaftAxes(rotor, r, Element(psi, beta), Geometry::kAsPrinted1969);
  const double expect_correct = ef + (r - ef) * std::cos(beta);
  const double expect_printed = ef + el * std::cos(beta) + (r + el) * std::cos(beta);
  EXPECT_NEAR(std::hypot(correct.x[0].v, correct.x[1].v), expect_correct, 1e-12)
      << "flap hinge at e_f, then the flapped blade: in-plane distance e_f + (r - e_f) cos beta";
  EXPECT_NEAR(std::hypot(printed.x[0].v, printed.x[1].v), expect_printed, 1e-12)
      << "the 1969 equation list prints e_f + e_l cos beta + (r + e_l) cos beta";
  EXPECT_NEAR(correct.x[2].v, -(r - ef) * std::sin(beta), 1e-12)
      << "flap up (beta > 0) lifts the station by (r - e_f) sin beta against +z' (down)";
  EXPECT_NEAR(printed.x[2].v, correct.x[2].v, 1e-12) << "z' is printed correctly";
  // The emulated defect moves the loads (2 e_l + e_f) cos beta = 2.95 m outward here
  // (docs/EQUATIONS.md: "about 3 ft further out" for e_f = e_l = 1 ft).
  EXPECT_NEAR(std::hypot(printed.x[0].v, printed.x[1].v) -
                  std::hypot(correct.x[0].v, correct.x[1].v),
              (2 * el + ef) * std::cos(beta), 1e-12);
}

TEST(Kinematics, LagInboardGeometryWithFlapAndLag) {
  // Eq. (8a): lag hinge at e_l e_r(psi), flap hinge (e_f - e_l) along
  // e_r(psi + zeta), then (r - e_f)(cos beta e_r(psi + zeta) - sin beta e_z').
  const double ef = 0.8, el = 0.3, r = 4.0, beta = 0.1, zeta = 0.05, psi = 1.1;
  const Rotor rotor = Bare(ef, el);
  const ShaftState s = ShaftAxes(rotor, r, Element(psi, beta, zeta), Geometry::kCorrect);
  const double A = psi + zeta;
  const double out = (ef - el) + (r - ef) * std::cos(beta);
  EXPECT_NEAR(s.x[0].v, -el * std::cos(psi) - out * std::cos(A), 1e-12);
  EXPECT_NEAR(s.x[1].v, -el * std::sin(psi) - out * std::sin(A), 1e-12);
  EXPECT_NEAR(s.x[2].v, -(r - ef) * std::sin(beta), 1e-12);
}

}  // namespace
}  // namespace heron::physics_test
