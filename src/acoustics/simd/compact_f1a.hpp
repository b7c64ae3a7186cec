// Private to src/: the terms of the compact Formulation 1A pressure: the
// loading (Lowson) term of a point force l on the air and, at the end of
// this file, the thickness term of a compact volume. The loading term of l
// at source velocity v = c M, acceleration a = c dM/dtau and force rate
// ld = dl/dtau, seen along r (source -> observer) at distance r
// (docs/EQUATIONS.md, "Acoustic pressure"; HERON 1 report, eqs. 1 + 2):
//   4 pi p = ldot_r / (c r D^2) + (l_r (1 - M^2) / D - l_M) / (r^2 D^2)
//            + l_r Mdot_r / (c r D^3),       D = 1 - M_r.
// Templates on the number type T: double in CompactLoadingPressure
// (src/acoustics/acoustics.cpp), one vector register of doubles (a lane per sample or
// chain) in the loops of src/acoustics/simd/kernels.cpp. S is the type of constants
// shared by every lane (1 / c), double in both.
//
// Bitwise reproducibility: each function below is one fixed arrangement of
// IEEE operations, and with no FMA contraction (-ffp-contract=off in the
// per-level objects, no FMA in the x86-64 baseline of the scalar path) a
// double and a vector lane round them alike. The three callers obtain 1 / r,
// 1 / D and M^2 in different but algebraically equal ways, each of which
// rounds differently, so these are not shared; each caller composes the
// shared terms in its own order:
//   - CompactLoadingPressure: n = r_vec / r, D = 1 - n.v / c, 1 / D by its own
//     division, M^2 = ((v.v) / c) / c, p = sum / D / D / (4 pi);
//   - SourceTimeAccumulate: n from the closed-form propagation time, M^2 =
//     (v.v) (1 / c^2), and one division 1 / (D E) giving both 1 / D and
//     p dt/dtau = sum / (4 pi D E) (dt/dtau = D / E, E = 1 - M_o,r for the
//     observer moving with the hub);
//   - Heron1History: projections on the unnormalised r times 1 / r, and one
//     division 1 / (r (r D)) giving both 1 / r and 1 / D.
// UnitProjections serves the first two, ScaledProjections the third, and
// LoadingSum (the bracket of far and near terms, the same arrangement in all
// three) every one. Rearranging any of them changes the last bits of the
// results (tests/regression/, tests/physics/simd_levels_test.cpp).
//
// Linkage: everything is in an unnamed namespace, so each translation unit,
// each per-level object in particular, has its own internal copy: an
// AVX-512 instantiation is never shared with another object
// (src/acoustics/simd/kernels.hpp, tests/unit/simd_objects_check.sh). always_inline
// keeps the loops' code as if the terms were written out in them: no calls,
// no vector arguments passed through memory.
#pragma once

namespace heron::f1a {
namespace {

// The three components of a vector quantity, each a T.
template <typename T>
struct Triple {
  T x, y, z;
};

// a.b, summed x, y, z in that order.
template <typename A, typename B>
[[gnu::always_inline]] inline auto Dot(const Triple<A>& a, const Triple<B>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// n.v / c: M_r for the velocity v, Mdot_r for the acceleration (n a unit
// vector).
template <typename T, typename S>
[[gnu::always_inline]] inline T MachAlong(const Triple<T>& n, const Triple<T>& v, S inv_c) {
  return Dot(n, v) * inv_c;
}

// The source's projections in the formula, at the emission time.
template <typename T>
struct Projections {
  T l_r;     // l.n, N
  T ldot_r;  // dl/dtau.n, N/s
  T Mdot_r;  // dM/dtau.n, 1/s
  T M2;      // M^2 (the caller's arrangement)
  T l_M;     // l.M, N
};

// Along the unit vector n (the scalar path, the source-time loop).
template <typename T, typename S>
[[gnu::always_inline]] inline Projections<T> UnitProjections(const Triple<T>& n, const Triple<T>& v,
                                                             const Triple<T>& a, const Triple<T>& l,
                                                             const Triple<T>& ld, S inv_c, T M2) {
  return {Dot(n, l), Dot(n, ld), MachAlong(n, a, inv_c), M2, Dot(l, v) * inv_c};
}

// Along the unnormalised r_vec of length 1 / inv_r (the heron1 loop): each
// projection on r_vec, then times 1 / r.
template <typename T, typename S>
[[gnu::always_inline]] inline Projections<T> ScaledProjections(const Triple<T>& r_vec, T inv_r,
                                                               const Triple<T>& v, const Triple<T>& a,
                                                               const Triple<T>& l, const Triple<T>& ld,
                                                               S inv_c, T M2) {
  return {Dot(r_vec, l) * inv_r, Dot(r_vec, ld) * inv_r, Dot(r_vec, a) * inv_r * inv_c, M2,
          Dot(l, v) * inv_c};
}

// 4 pi p D^2 = far + near, with
//   far  = (ldot_r + l_r Mdot_r / D) / (c r)      (the 1 / r terms),
//   near = (l_r (1 - M^2) / D - l_M) / r^2        (the 1 / r^2 terms).
template <typename T, typename S>
[[gnu::always_inline]] inline T LoadingSum(const Projections<T>& q, T inv_r, T inv_D, S inv_c) {
  const T far = (q.ldot_r + q.l_r * q.Mdot_r * inv_D) * inv_c * inv_r;
  const T near = (q.l_r * (1.0 - q.M2) * inv_D - q.l_M) * inv_r * inv_r;
  return far + near;
}

// The thickness term of a compact element of volume V (Farassat 1A's
// monopole in the compact limit; Isom's volume form):
//   p_T = (rho0 V / 4 pi) d^2/dt^2 [1 / (r |1 - M_r|)]_ret,
// observer time derivatives at a fixed observer point taken as
// d/dt = (1 / D) d/dtau at the source, D = 1 - M_r > 0 (the kernels refuse
// M_r >= 0.95). With dr/dtau = -c M_r, dn/dtau = -(v - n v_r) / r:
//   (1 / D) d/dtau [1 / (r D)] = (r Mdot_r + c (M_r - M^2)) / (r^2 D^3) = N / (r^2 D^3),
// and once more,
//   4 pi p_T / (rho0 V) = [N' + N X / (r D)] / (r^2 D^4),
//   N' = r Mddot_r + c Mdot_r - 3 c M.Mdot - c^2 (M^2 - M_r^2) / r,
//   X  = 3 r Mdot_r + 2 c M_r D - 3 c (M^2 - M_r^2),
// with Mdot_r = n.a / c, Mddot_r = n.j / c (j the jerk), M.Mdot = v.a / c^2.
// Far from the source it is (rho0 V / 4 pi r) (Mddot_r / D^4 + 3 Mdot_r^2 / D^5):
// the field of the force rho0 V a that the element's acceleration exerts.

// The source's projections in the thickness term, at the emission time.
template <typename T>
struct ThicknessProjections {
  T M_r;      // n.v / c
  T Mdot_r;   // n.a / c, 1/s
  T Mddot_r;  // n.j / c, 1/s^2
  T M2;       // M^2 (the caller's arrangement, as for the loading)
  T M_Mdot;   // M.dM/dtau = v.a / c^2, 1/s
};

// Along the unit vector n (every caller: the scalar path and the
// source-time loop).
template <typename T, typename S>
[[gnu::always_inline]] inline ThicknessProjections<T> UnitThicknessProjections(
    const Triple<T>& n, const Triple<T>& v, const Triple<T>& a, const Triple<T>& j, S inv_c, T M2) {
  return {MachAlong(n, v, inv_c), MachAlong(n, a, inv_c), MachAlong(n, j, inv_c), M2,
          Dot(v, a) * inv_c * inv_c};
}

// 4 pi p_T D^4 / (rho0 V) = (N' + N X / (r D)) / r^2, in powers of 1 / r:
//   (1 / r) [Mddot_r + (c / r) (Mdot_r - 3 M.Mdot - (c / r) (M^2 - M_r^2))
//            + (N / r) (X / r) / D],
//   N / r = Mdot_r + (c / r) (M_r - M^2),
//   X / r = 3 Mdot_r + (c / r) (2 M_r D - 3 (M^2 - M_r^2)).
template <typename T, typename S>
[[gnu::always_inline]] inline T ThicknessSum(const ThicknessProjections<T>& q, T inv_r, T D, T inv_D,
                                              S c) {
  const T c_r = c * inv_r;
  const T oblique = q.M2 - q.M_r * q.M_r;  // M^2 - M_r^2 >= 0
  const T n_r = q.Mdot_r + c_r * (q.M_r - q.M2);
  const T x_r = 3.0 * q.Mdot_r + c_r * (2.0 * q.M_r * D - 3.0 * oblique);
  const T n_prime = q.Mddot_r + c_r * (q.Mdot_r - 3.0 * q.M_Mdot - c_r * oblique);
  return (n_prime + n_r * x_r * inv_D) * inv_r;
}

}  // namespace
}  // namespace heron::f1a
