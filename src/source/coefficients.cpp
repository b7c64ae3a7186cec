#include "heron/source/coefficients.hpp"

#include <algorithm>
#include <cmath>

#include "heron/source/source_table.hpp"
#include "heron/base/units.hpp"

namespace heron {

namespace {

// List items 6-7: a_0 = (1/M) sum w_m, a_k = (2/M) sum w_m cos((m-1) 2 pi k / M),
// b_k likewise with sin, k = 1..K, kept as the program does even for k >= M/2.
AzimuthSeries Analyse(const std::vector<double>& w, int K) {
  const int M = static_cast<int>(w.size());
  AzimuthSeries s;
  s.cos.assign(K + 1, 0.0);
  s.sin.assign(K + 1, 0.0);
  for (int k = 0; k <= K; ++k) {
    double c = 0.0, d = 0.0;
    FourierSums(w, k, c, d);
    s.cos[k] = (k == 0 ? 1.0 : 2.0) * c / M;
    s.sin[k] = (k == 0 ? 0.0 : 2.0 * d / M);
  }
  return s;
}

}  // namespace

Heron1Coefficients ComputeHeron1Coefficients(const Rotor& rotor, Geometry geometry) {
  const Heron1Discretisation& d = rotor.heron1;
  Heron1Coefficients out;
  out.KX = std::max({d.KSX, d.K1, d.K2}) + 1;
  out.KF = d.KSF + 1;
  const int M = d.M;
  const std::vector<StationModel> models = BuildStationModels(rotor);
  for (const StationModel& model : models) {
    std::vector<double> samples[6];
    for (auto& s : samples) s.resize(M);
    for (int m = 0; m < M; ++m) {
      // Azimuth station m sits at psi = (m-1) 2 pi / M (1-based m); blade
      // quantities are functions of the blade's own azimuth.
      const double psi = 2.0 * kPi * m / M;
      BladeElementJets e;
      e.psi = Constant(psi);
      e.beta = Constant(rotor.beta(psi));
      e.zeta = Constant(rotor.zeta(psi));
      e.eta_N = Constant(model.eta_N(psi));
      e.eta_T = Constant(model.eta_T(psi));
      e.beta_prime = Constant(e.beta.v + std::atan(model.slope_N(psi)));
      e.zeta_prime = Constant(e.zeta.v + std::atan(model.slope_T(psi)));
      e.F_N = Constant(model.F_N(psi));
      e.F_T = Constant(model.F_T(psi));
      const ShaftState s = ShaftAxes(rotor, model.r, e, geometry);
      for (int i = 0; i < 3; ++i) {
        samples[i][m] = s.x[i].v;
        samples[3 + i][m] = s.F[i].v;
      }
    }
    Heron1Station st;
    st.r = model.r;
    for (int i = 0; i < 3; ++i) {
      st.x[i] = Analyse(samples[i], out.KX);
      st.F[i] = Analyse(samples[3 + i], out.KF);
    }
    out.stations.push_back(std::move(st));
  }
  if (IsPeriodic(rotor)) {
    double R[3][3];
    ConstantShaftRotation(rotor, R);
    Heron1FixedAxes& f = out.fixed;
    f.num_stations = static_cast<int>(out.stations.size());
    f.K = std::max(out.KX, out.KF);
    const std::size_t size = static_cast<std::size_t>(f.num_stations) * (f.K + 1) * 6;
    f.position.assign(size, 0.0);
    f.force.assign(size, 0.0);
    for (int n = 0; n < f.num_stations; ++n) {
      const Heron1Station& st = out.stations[n];
      for (int k = 0; k <= f.K; ++k) {
        double* P = f.position.data() + (static_cast<std::size_t>(n) * (f.K + 1) + k) * 6;
        double* F = f.force.data() + (static_cast<std::size_t>(n) * (f.K + 1) + k) * 6;
        for (int j = 0; j < 3; ++j) {
          for (int i = 0; i < 3; ++i) {
            if (k <= out.KX) {
              P[j] += R[j][i] * st.x[i].cos[k];
              P[3 + j] += R[j][i] * st.x[i].sin[k];
            }
            if (k <= out.KF) {
              F[j] -= R[j][i] * st.F[i].cos[k];
              F[3 + j] -= R[j][i] * st.F[i].sin[k];
            }
          }
        }
      }
    }
    f.position_rate.assign(size, 0.0);
    f.force_rate.assign(size, 0.0);
    for (std::size_t row = 0; row < size / 6; ++row) {
      const double k = static_cast<double>(row % (f.K + 1));
      for (int j = 0; j < 3; ++j) {
        f.position_rate[row * 6 + j] = k * f.position[row * 6 + 3 + j];
        f.position_rate[row * 6 + 3 + j] = -k * f.position[row * 6 + j];
        f.force_rate[row * 6 + j] = k * f.force[row * 6 + 3 + j];
        f.force_rate[row * 6 + 3 + j] = -k * f.force[row * 6 + j];
      }
    }
  }
  return out;
}

void ConstantShaftRotation(const Rotor& rotor, double R[3][3]) {
  const double theta = rotor.theta0;
  const double phip = std::atan(std::cos(theta) * std::tan(rotor.phi0));  // phi' (Euler roll)
  const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phip), sp = std::sin(phip);
  const double chi = Heading(rotor), cc = std::cos(chi), sc = std::sin(chi);
  // x = Ry(theta) Rx(phi') x' (eq. 4); X = x cos chi + y sin chi,
  // Y = x sin chi - y cos chi, Z = -z (eq. 5).
  const double A[3][3] = {{ct, sp * st, cp * st}, {0.0, cp, -sp}, {-st, sp * ct, cp * ct}};
  for (int j = 0; j < 3; ++j) {
    R[0][j] = cc * A[0][j] + sc * A[1][j];
    R[1][j] = sc * A[0][j] - cc * A[1][j];
    R[2][j] = -A[2][j];
  }
}

SourceState EvaluateHeron1Source(const Rotor& rotor, const Heron1Coefficients& coefficients,
                                 int n, double psi_b, double tau, int kx, int kf) {
  const Heron1Station& st = coefficients.stations[n];
  const double psi = psi_b + rotor.omega * tau;
  ShaftState s;
  for (int i = 0; i < 3; ++i) {
    s.x[i] = SeriesJet(st.x[i], psi, rotor.omega, kx);
    s.F[i] = SeriesJet(st.F[i], psi, rotor.omega, kf);
  }
  return ShaftToFixed(rotor, tau, s);
}

void Heron1Position(const Rotor& rotor, const Heron1Coefficients& coefficients, int n,
                    double psi_b, double tau, int kk, double y[3]) {
  const SourceState s = EvaluateHeron1Source(rotor, coefficients, n, psi_b, tau, kk, 0);
  for (int i = 0; i < 3; ++i) y[i] = s.y[i];
}

int Heron1HarmonicCount(int M, int B) {
  // Table II: the integral part of M/2B, or M/2B - 1 when M/2B is whole.
  return (M % (2 * B) == 0) ? M / (2 * B) - 1 : M / (2 * B);
}

}  // namespace heron
