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
  const double y0 = ends.ry_first, z0 = ends.rz_first;
  const double dy = ends.ry_last - y0, dz = ends.rz_last - z0;
  const double length2 = dy * dy + dz * dz, reach2 = y0 * y0 + z0 * z0 + ends.ry_last * ends.ry_last +
                                                     ends.rz_last * ends.rz_last;
  if (!(reach2 > 0.0)) return 0.0;
  if (!(length2 > 1e-18 * reach2)) {  // a step of no extent: the value at its centre
    const double y = y0 + 0.5 * dy, z = z0 + 0.5 * dz;
    return y * y + z * z > 0.0 ? z * z / (y * y + z * z) : 0.0;
  }
  const double length = std::sqrt(length2);
  const double ey = dy / length, ez = dz / length;
  const double u1 = y0 * ey + z0 * ez, u2 = u1 + length;
  const double fy = y0 - u1 * ey, fz = z0 - u1 * ez;  // the foot nearest the origin
  const double h2 = fy * fy + fz * fz, h = std::sqrt(h2);
  // atan(u2 / h) - atan(u1 / h) = atan2((u2 - u1) h, h^2 + u1 u2): no
  // cancellation when both ends are far out on one side.
  const double angle = std::atan2(length * h, h2 + u1 * u2);
  const double lorentz = h > 0.0 ? fz * fz / h * angle : 0.0;
  const double cross = fz * ez;
  const double log_term = cross != 0.0 ? cross * std::log((h2 + u2 * u2) / (h2 + u1 * u1)) : 0.0;
  const double rest = ez * ez * (length - h * angle);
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
