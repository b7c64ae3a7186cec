// Three-vectors in fixed axes (m, m/s) and the two products every stage
// takes of them. The kernels pass raw arrays, the rest Vec3.
#pragma once

#include <array>
#include <cmath>

namespace heron {

using Vec3 = std::array<double, 3>;

inline double Dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double Dot(const Vec3& a, const Vec3& b) { return Dot(a.data(), b.data()); }

inline double Distance(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
inline double Distance(const Vec3& a, const Vec3& b) { return Distance(a.data(), b.data()); }

}  // namespace heron
