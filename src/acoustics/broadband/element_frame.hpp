// One blade element's emission state and its geometry toward an observer:
// what RotorSelfNoiseAtObserver and the prepared rotor (rotor_broadband.hpp)
// compute alike, written once (the formulation is in rotor_self_noise.hpp).
#pragma once

#include "heron/acoustics/rotor_broadband.hpp"
#include "heron/case/case.hpp"

namespace heron::broadband {

// The element at r on blade psi_b at source time tau (ElementFrame).
ElementFrame BladeElementFrame(const Rotor& rotor, double r, double psi_b, double tau, double c0);

// The line from the element at y to the observer: distance r_e, the
// directivities D_h (B1) and D_l (B2), and M_r = v.(x - y) / (c0 r_e).
// valid: r_e > 0 and the element moves.
struct ObserverLine {
  double distance = 0.0;
  double dh = 0.0, dl = 0.0;
  double mach_r = 0.0;
  bool valid = false;
};

// The element's azimuth step as a span of source time, for D_h's mean over
// it: the line's components r_y = (x - y).s and r_z = (x - y).z at the
// step's two ends (its source times tau -+ dtau / 2), y, s and z the
// element's there.
struct StepEnds {
  double ry_first = 0.0, rz_first = 0.0, ry_last = 0.0, rz_last = 0.0;
};
double LineComponent(const double y[3], const double axis[3], const double observer[3]);
StepEnds EndsOfStep(const ElementFrame& first, const ElementFrame& last, const double observer[3]);

// The mean of sin^2 Phi_e = r_z^2 / (r_y^2 + r_z^2) over a step along which
// (r_y, r_z) runs linearly from its first to its last value: with u the
// distance along that line from its foot nearest the origin, h the foot's
// distance, h_z its r_z and e_z the line's direction's, the integral over u
// of (h_z + u e_z)^2 / (h^2 + u^2) is
//   (h_z^2 / h) atan(u / h) + h_z e_z ln(h^2 + u^2) + e_z^2 (u - h atan(u / h)).
double StepMeanSin2Phi(const StepEnds& ends);

// ends: null for D_h at the step's centre (the midpoint rule); otherwise D_h
// takes the step's mean of sin^2 Phi_e on the leading edge's side of the
// section (cos Theta_e < 0). There, near the chord line (Theta_e -> 180 deg),
// D_h = 2 sin^2 Phi_e / ((1 - M)(1 - M + M_c)^2) and sin^2 Phi_e is a
// Lorentzian in r_y of width r_z: an observer near the element's plane sees
// a lobe narrower than the loads' azimuth step, which the midpoint rule hits
// or misses. The other factors vary slowly there, and on the trailing
// edge's side D_h = (r_z / r_e)^2 / ((1 + cos Theta_e) ...) is smooth, as
// D_l = (r_z / r_e)^2 / (1 + M cos Theta_e)^4 is everywhere: both keep the
// centre's values.
ObserverLine LineToObserver(const ElementFrame& f, const double y[3], const double observer[3], double c0,
                            double convection_ratio, const StepEnds* ends = nullptr);

}  // namespace heron::broadband
