#include "acoustics/broadband/element_frame.hpp"

#include <algorithm>
#include <cmath>

#include "heron/acoustics/self_noise.hpp"
#include "heron/source/kinematics.hpp"

namespace heron::broadband {

namespace {

// The element's point on the blade axis, with the rotor's flapping and lag
// (no elastic deflection: the broadband source sits on the rigid blade's axis).
SourceState AxisPoint(const Rotor& rotor, double r, double psi_b, double tau) {
  BladeElementJets e;
  const double psi = psi_b + rotor.omega * tau;
  e.psi = {psi, rotor.omega, 0.0, 0.0};
  e.beta = SeriesJet(rotor.beta, psi, rotor.omega);
  e.zeta = SeriesJet(rotor.zeta, psi, rotor.omega);
  e.beta_prime = e.beta;
  e.zeta_prime = e.zeta;
  return ShaftToFixed(rotor, tau, ShaftAxes(rotor, r, e, Geometry::kCorrect));
}

}  // namespace

ElementFrame BladeElementFrame(const Rotor& rotor, double r, double psi_b, double tau, double c0) {
  ElementFrame f;
  const SourceState p = AxisPoint(rotor, r, psi_b, tau);
  const double dr = 1e-4 * rotor.radius;  // the span direction, a central difference
  const SourceState out = AxisPoint(rotor, r + dr, psi_b, tau);
  const SourceState in = AxisPoint(rotor, r - dr, psi_b, tau);
  for (int i = 0; i < 3; ++i) f.y[i] = p.y[i], f.v[i] = p.v[i], f.s[i] = out.y[i] - in.y[i];
  const double ns = std::sqrt(Dot(f.s, f.s));
  for (double& c : f.s) c /= ns;
  const double vs = Dot(f.v, f.s);
  double vn[3];
  for (int i = 0; i < 3; ++i) vn[i] = f.v[i] - vs * f.s[i];
  const double speed_n = std::sqrt(Dot(vn, vn));
  if (!(speed_n > 0.0)) return f;  // a source at rest
  for (int i = 0; i < 3; ++i) f.x[i] = -vn[i] / speed_n;
  f.z[0] = f.x[1] * f.s[2] - f.x[2] * f.s[1];
  f.z[1] = f.x[2] * f.s[0] - f.x[0] * f.s[2];
  f.z[2] = f.x[0] * f.s[1] - f.x[1] * f.s[0];
  f.mach = speed_n / c0;
  f.valid = true;
  return f;
}

double LineComponent(const double y[3], const double axis[3], const double observer[3]) {
  const double R[3] = {observer[0] - y[0], observer[1] - y[1], observer[2] - y[2]};
  return Dot(R, axis);
}

StepEnds EndsOfStep(const ElementFrame& first, const ElementFrame& last, const double observer[3]) {
  return StepEnds{LineComponent(first.y, first.s, observer), LineComponent(first.y, first.z, observer),
                  LineComponent(last.y, last.s, observer), LineComponent(last.y, last.z, observer)};
}

double StepMeanSin2Phi(const StepEnds& ends) {
  const double p0[2] = {ends.ry_first, ends.rz_first};
  const double d[2] = {ends.ry_last - ends.ry_first, ends.rz_last - ends.rz_first};
  const double length = std::hypot(d[0], d[1]);
  const double reach = std::hypot(p0[0], p0[1]) + std::hypot(ends.ry_last, ends.rz_last);
  if (!(reach > 0.0)) return 0.0;
  if (!(length > 1e-9 * reach)) {  // a step of no extent: the value at its centre
    const double y = p0[0] + 0.5 * d[0], z = p0[1] + 0.5 * d[1];
    return y * y + z * z > 0.0 ? z * z / (y * y + z * z) : 0.0;
  }
  const double e[2] = {d[0] / length, d[1] / length};
  const double u1 = p0[0] * e[0] + p0[1] * e[1], u2 = u1 + length;
  const double foot[2] = {p0[0] - u1 * e[0], p0[1] - u1 * e[1]};
  const double h = std::hypot(foot[0], foot[1]), hz = foot[1];
  // atan(u2 / h) - atan(u1 / h) = atan2((u2 - u1) h, h^2 + u1 u2): no
  // cancellation when both ends are far out on one side.
  const double angle = std::atan2(length * h, h * h + u1 * u2);
  const double lorentz = h > 0.0 ? hz * hz / h * angle : 0.0;
  const double log_term = hz * e[1] * std::log((h * h + u2 * u2) / (h * h + u1 * u1));
  const double rest = e[1] * e[1] * (length - h * angle);
  return std::clamp((lorentz + log_term + rest) / length, 0.0, 1.0);
}

ObserverLine LineToObserver(const ElementFrame& f, const double y[3], const double observer[3], double c0,
                            double convection_ratio, const StepEnds* ends) {
  ObserverLine l;
  const double R[3] = {observer[0] - y[0], observer[1] - y[1], observer[2] - y[2]};
  const double re = std::sqrt(Dot(R, R));
  if (!(re > 0.0) || !f.valid) return l;  // an observer on the source, or a source at rest
  // cos Theta_e and sin^2 Phi_e of the line to the observer (B1, B2).
  const double rx = Dot(R, f.x), ry = Dot(R, f.s), rz = Dot(R, f.z);
  const double cos_theta = std::clamp(rx / re, -1.0, 1.0);
  const double sin2_phi = ry * ry + rz * rz > 0.0 ? rz * rz / (ry * ry + rz * rz) : 0.0;
  l.distance = re;
  const double sin2_phi_h =
      ends != nullptr && cos_theta < 0.0 ? StepMeanSin2Phi(*ends) : sin2_phi;
  l.dh = DirectivityHighCos(cos_theta, sin2_phi_h, f.mach, convection_ratio * f.mach);
  l.dl = DirectivityLowCos(cos_theta, sin2_phi, f.mach);
  l.mach_r = Dot(f.v, R) / (c0 * re);
  l.valid = true;
  return l;
}

}  // namespace heron::broadband
