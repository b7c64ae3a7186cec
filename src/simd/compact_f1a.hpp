// Private to src/: the terms of the compact Formulation 1A (Lowson) pressure
// of a point force l on the air, at source velocity v = c M, acceleration a
// = c dM/dtau and force rate ld = dl/dtau, seen along r (source -> observer)
// at distance r (docs/EQUATIONS.md, "Acoustic pressure"; HERON 1 report,
// eqs. 1 + 2):
//   4 pi p = ldot_r / (c r D^2) + (l_r (1 - M^2) / D - l_M) / (r^2 D^2)
//            + l_r Mdot_r / (c r D^3),       D = 1 - M_r.
// Templates on the number type T: double in CompactLoadingPressure
// (src/acoustics.cpp), one vector register of doubles (a lane per sample or
// chain) in the loops of src/simd/kernels.cpp. S is the type of constants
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
// (src/simd/kernels.hpp, tests/unit/simd_objects_check.sh). always_inline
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

}  // namespace
}  // namespace heron::f1a
