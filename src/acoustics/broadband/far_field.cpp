// The far-field table of a rotor's broadband (heron/acoustics/broadband_far_field.hpp).
#include "heron/acoustics/broadband_far_field.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "base/parallel_for.hpp"
#include "heron/acoustics/acoustics.hpp"
#include "heron/base/units.hpp"

namespace heron {

namespace {

// ln of a mean square that may be zero (a band every mechanism leaves
// silent): held at 1e-30 Pa^2 m^2 (-206 dB re 20 uPa at 1 m), so that the
// interpolation stays finite and such a band stays far below any sound.
constexpr double kLogFloor = -69.07755278982137;  // ln(1e-30)
double LogOf(double v) { return v > 1e-30 ? std::log(v) : kLogFloor; }

// The unit vector of polar angle theta (from -z) and azimuth phi (from +x toward +y).
Vec3 Direction(double theta, double phi) {
  return Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta)};
}

// The emission from the hub toward `observer`: the distance r_e (m) and the
// direction's angles; the hub's emission point in `hub`.
struct Emission {
  double distance = 0.0, theta = 0.0, phi = 0.0;
  double hub[3] = {0, 0, 0};
};
Emission EmissionToward(const Rotor& rotor, const Vec3& observer, double c0) {
  const HubRetardation h = RetardHub(rotor, observer, c0);
  Emission e;
  for (int k = 0; k < 3; ++k) e.hub[k] = h.retarded_hub[k];
  const double d[3] = {observer[0] - e.hub[0], observer[1] - e.hub[1], observer[2] - e.hub[2]};
  e.distance = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(e.distance > 0.0)) return e;
  e.theta = std::acos(std::clamp(-d[2] / e.distance, -1.0, 1.0));
  e.phi = std::atan2(d[1], d[0]);
  if (e.phi < 0.0) e.phi += 2.0 * kPi;
  return e;
}

// The cell of (theta, phi) in a grid: polar nodes ascending from 0, `na`
// azimuths `step` apart from 0; the bilinear weights of its four corners.
struct Cell {
  std::size_t c00 = 0, c01 = 0, c10 = 0, c11 = 0;  // node indices i * na + k
  double w00 = 0, w01 = 0, w10 = 0, w11 = 0;
};
Cell Locate(const std::vector<double>& polar, int na, double step, double theta, double phi) {
  const int np = static_cast<int>(polar.size());
  const int i = std::clamp(static_cast<int>(std::upper_bound(polar.begin(), polar.end(), theta) - polar.begin()) - 1, 0,
                           np - 2);
  const double a = std::clamp((theta - polar[i]) / (polar[i + 1] - polar[i]), 0.0, 1.0);
  const double pp = phi / step;
  const int k = std::min(static_cast<int>(pp), na - 1);
  const double b = std::clamp(pp - k, 0.0, 1.0);
  const int k1 = (k + 1) % na;
  Cell c;
  c.c00 = static_cast<std::size_t>(i) * na + k, c.c01 = static_cast<std::size_t>(i) * na + k1;
  c.c10 = static_cast<std::size_t>(i + 1) * na + k, c.c11 = static_cast<std::size_t>(i + 1) * na + k1;
  c.w00 = (1 - a) * (1 - b), c.w01 = (1 - a) * b, c.w10 = a * (1 - b), c.w11 = a * b;
  return c;
}

// Adds factor(b) * exp(ln(r^2 p^2)(theta, phi, 1 / r) - 2 ln r) per channel
// and band into out: the reference distance's table and the inner
// distance's correction, each interpolated bilinearly in (theta, phi), the
// correction linear in 1 / r (zero at the reference distance); the factor
// is the band's absorption over r (and |Q|^2 on the image path). A channel
// at the floor on all four corners (silent there) and a mechanism that is
// off add nothing, as in the direct sum.
template <class Factor>
void AddInterpolated(const BroadbandFarField& f, const Emission& e, Factor factor, std::span<double> out) {
  const std::size_t nb = static_cast<std::size_t>(f.Bands()), nv = f.Values();
  const double u1 = 1.0 / f.reference_distance, u2 = 1.0 / f.inner_distance;
  const double s = (1.0 / e.distance - u1) / (u2 - u1);
  const Cell c = Locate(f.polar, f.azimuth_nodes, f.azimuth_step, e.theta, e.phi);
  const Cell q = Locate(f.inner_polar, f.inner_azimuth_nodes, f.inner_azimuth_step, e.theta, e.phi);
  const std::vector<std::uint8_t>&fa = f.far_filled, &in = f.inner_filled;
  if (!(fa[c.c00] && fa[c.c01] && fa[c.c10] && fa[c.c11] && in[q.c00] && in[q.c01] && in[q.c10] && in[q.c11]))
    throw std::logic_error("BroadbandFarFieldBands: a node read is not filled (FillBroadbandFarField)");
  const double spread = -2.0 * std::log(e.distance);  // 1 / r_e^2
  for (std::size_t m = 0; m < static_cast<std::size_t>(f.channels); ++m) {
    if (f.silent[m]) continue;
    const std::size_t at = m * nb;
    const double* v00 = f.log_r2_ms.data() + c.c00 * nv + at;
    const double* v01 = f.log_r2_ms.data() + c.c01 * nv + at;
    const double* v10 = f.log_r2_ms.data() + c.c10 * nv + at;
    const double* v11 = f.log_r2_ms.data() + c.c11 * nv + at;
    const double* d00 = f.inner_correction.data() + q.c00 * nv + at;
    const double* d01 = f.inner_correction.data() + q.c01 * nv + at;
    const double* d10 = f.inner_correction.data() + q.c10 * nv + at;
    const double* d11 = f.inner_correction.data() + q.c11 * nv + at;
    for (std::size_t b = 0; b < nb; ++b) {
      if (std::max(std::max(v00[b], v01[b]), std::max(v10[b], v11[b])) <= kLogFloor) continue;
      const double far = c.w00 * v00[b] + c.w01 * v01[b] + c.w10 * v10[b] + c.w11 * v11[b];
      const double correction = q.w00 * d00[b] + q.w01 * d01[b] + q.w10 * d10[b] + q.w11 * d11[b];
      out[at + b] += factor(static_cast<int>(b)) * std::exp(far + s * correction + spread);
    }
  }
}

// ln(r^2 p^2) per channel and band at the observer that hears, at t = 0,
// what the hub emitted r away along n (the hub at emission at x_h + V tau,
// tau = -r / c0): each mechanism's (channels = kSelfNoiseMechanisms) or
// their sum.
void LogR2Bands(const RotorBroadband& t, const Vec3& n, double r, const BroadbandSubset& subset, int channels,
                RotorBroadbandScratch& w, std::vector<double>& ms, double* out) {
  const Rotor& rotor = *t.rotor;
  const int nb = t.bands;
  const double tau = -r / t.c0;
  Vec3 x;
  for (int c = 0; c < 3; ++c) x[c] = rotor.hub_position[c] + rotor.hub_velocity[c] * tau + r * n[c];
  RotorBroadbandAtObserver(t, x, w, ms, subset);
  if (channels == kSelfNoiseMechanisms) {
    for (std::size_t v = 0; v < ms.size(); ++v) out[v] = LogOf(ms[v] * r * r);
    return;
  }
  for (int q = 0; q < nb; ++q) {
    double sum = 0.0;
    for (int j = 0; j < kSelfNoiseMechanisms; ++j) sum += ms[static_cast<std::size_t>(j) * nb + q];
    out[q] = LogOf(sum * r * r);
  }
}

// The table's directions (PrepareBroadbandFarField's and
// BroadbandFarFieldCost's): the polar nodes polar_step apart, plane_step
// within plane_band of the horizontal and plane_fine_step within
// plane_fine_band, each span divided evenly; the
// azimuths; the inner distance's rows and azimuth stride (every
// inner_stride-th node, the first and last polar nodes kept, where it has
// enough).
struct Layout {
  std::vector<double> polar;
  int azimuth_nodes = 0;
  double azimuth_step = 0.0;
  std::vector<int> inner_rows;
  int azimuth_stride = 1;
};

// The poles are one direction for every azimuth: row i of `rows` polar
// nodes is one where it is the first, or the last at pi.
bool IsPoleRow(int i, int rows, double polar_max) {
  return i == 0 || (i == rows - 1 && std::abs(polar_max - kPi) < 1e-12);
}
Layout MakeLayout(const BroadbandFarFieldOptions& o) {
  if (!(o.polar_step > 0.0) || !(o.plane_step > 0.0) || !(o.plane_band >= 0.0) || !(o.azimuth_step > 0.0) ||
      !(o.polar_max > 0.0) || o.polar_max > kPi + 1e-12 || !(o.inner_radii > 0.0) ||
      !(o.reference_radii > o.inner_radii) || !(o.near_radii >= 0.0) || o.inner_stride < 1 ||
      !(o.plane_direct >= 0.0) || !(o.plane_fine_band >= 0.0) || (o.plane_fine_band > 0.0 && !(o.plane_fine_step > 0.0)))
    throw std::invalid_argument("PrepareBroadbandFarField: needs positive steps and distances, polar_max <= pi");
  Layout l;
  const double half = 0.5 * kPi;
  const double lo = std::max(0.0, half - o.plane_band), hi = std::min(o.polar_max, half + o.plane_band);
  auto span = [&](double from, double to, double step) {
    if (!(to > from)) return;
    const int n = std::max(1, static_cast<int>(std::ceil((to - from) / step - 1e-9)));
    for (int q = l.polar.empty() ? 0 : 1; q <= n; ++q) l.polar.push_back(from + (to - from) * q / n);
  };
  // Each span from the last node to its end (clipped to polar_max) at its
  // step, where that end lies beyond the previous span's.
  double end = 0.0;
  auto next = [&](double to, double step) {
    to = std::min(to, o.polar_max);
    if (!(to > end)) return;
    span(l.polar.empty() ? end : l.polar.back(), to, step);
    end = to;
  };
  next(lo, o.polar_step);
  if (o.plane_fine_band > 0.0 && o.plane_fine_band < o.plane_band) {
    next(half - o.plane_fine_band, o.plane_step);
    next(half + o.plane_fine_band, o.plane_fine_step);
  }
  next(hi, o.plane_step);
  next(o.polar_max, o.polar_step);
  l.azimuth_nodes = std::max(4, static_cast<int>(std::ceil(2.0 * kPi / o.azimuth_step - 1e-9)));
  l.azimuth_step = 2.0 * kPi / l.azimuth_nodes;
  const int np = static_cast<int>(l.polar.size());
  for (int i = 0; i < np; i += o.inner_stride) l.inner_rows.push_back(i);
  if (l.inner_rows.back() != np - 1) l.inner_rows.push_back(np - 1);
  l.azimuth_stride =
      l.azimuth_nodes % o.inner_stride == 0 && l.azimuth_nodes / o.inner_stride >= 4 ? o.inner_stride : 1;
  return l;
}

// Where a table reads: the emission distance at least `near`, the polar
// angle within polar_max and at least plane_direct from the horizontal
// (within plane_fine_band of it, the distance at least fine_near), on
// the direct path and (over a ground) the image's.
struct Limits {
  double near = 0.0, polar_max = 0.0, plane_direct = 0.0, fine_band = 0.0, fine_near = 0.0;
};
bool Reads(const RotorBroadband& t, const Limits& l, const BroadbandPropagation& paths, const Vec3& observer,
           double image_plane_z, Emission& direct, Emission& reflected) {
  const double polar_limit = l.polar_max + 1e-9;
  auto holds = [&](const Emission& e) {
    return e.distance >= l.near && e.distance > 0.0 && e.theta <= polar_limit &&
           std::abs(e.theta - 0.5 * kPi) >= l.plane_direct &&
           (e.distance >= l.fine_near || std::abs(e.theta - 0.5 * kPi) >= l.fine_band);
  };
  direct = EmissionToward(*t.rotor, observer, t.c0);
  if (!holds(direct)) return false;
  if (!paths.ground) return true;
  reflected = EmissionToward(*t.rotor, ImageObserver(observer, image_plane_z), t.c0);
  return holds(reflected);
}

}  // namespace

bool BroadbandFarFieldReads(const RotorBroadband& t, const BroadbandFarFieldOptions& o,
                            const BroadbandPropagation& paths, const Vec3& observer, double image_plane_z) {
  Emission direct, reflected;
  return Reads(t,
               Limits{o.near_radii * t.rotor->radius, o.polar_max, o.plane_direct, o.plane_fine_band,
                      o.plane_fine_near_radii * t.rotor->radius},
               paths, observer, image_plane_z,
               direct, reflected);
}

namespace {

bool IsPole(const BroadbandFarField& f, int i) { return IsPoleRow(i, f.polar_nodes, f.polar_max); }

// Fills one grid's nodes `nodes` (row * azimuths + k) in parallel, each by
// `fill(node, scratch, ms, out)` into its own nv slots of `values`, then
// marks them filled; a pole's node 0 stands for its row (`pole_row(row)`),
// copied to every azimuth.
template <typename PoleRow, typename Fill>
void FillGrid(const BroadbandFarField& f, const std::vector<std::size_t>& nodes, std::size_t azimuths,
              std::size_t grain, std::vector<double>& values, std::vector<std::uint8_t>& filled, PoleRow&& pole_row,
              Fill&& fill) {
  const std::size_t nv = f.Values();
  const std::size_t per = static_cast<std::size_t>(kSelfNoiseMechanisms) * static_cast<std::size_t>(f.table->bands);
  ParallelFor(nodes.size(), grain, [&](const IndexRange& range) {
    RotorBroadbandScratch w;
    std::vector<double> ms(per);
    for (std::size_t d = range.begin(); d != range.end(); ++d) fill(nodes[d], w, ms, values.data() + nodes[d] * nv);
  });
  for (std::size_t node : nodes) {
    filled[node] = 1;
    const std::size_t row = node / azimuths;
    if (!pole_row(row)) continue;
    for (std::size_t k = 1; k < azimuths; ++k) {
      std::copy_n(values.data() + row * azimuths * nv, nv, values.data() + (row * azimuths + k) * nv);
      filled[row * azimuths + k] = 1;
    }
  }
}

// Fills the reference distance's nodes `far` (i * azimuth_nodes + k) and
// then the inner distance's `inner` (row * inner_azimuth_nodes + k), in
// parallel, each into its own slots; a pole's node 0 stands for its row
// (copied to every azimuth). An inner node's reference node must be filled
// (its correction is the difference).
void FillNodes(BroadbandFarField& f, const std::vector<std::size_t>& far, const std::vector<std::size_t>& inner) {
  const RotorBroadband& t = *f.table;
  const std::size_t nv = f.Values();
  const std::size_t na = static_cast<std::size_t>(f.azimuth_nodes), ni = static_cast<std::size_t>(f.inner_azimuth_nodes);
  FillGrid(
      f, far, na, 4, f.log_r2_ms, f.far_filled, [&](std::size_t i) { return IsPole(f, static_cast<int>(i)); },
      [&](std::size_t node, RotorBroadbandScratch& w, std::vector<double>& ms, double* out) {
        const Vec3 n = Direction(f.polar[node / na], static_cast<double>(node % na) * f.azimuth_step);
        LogR2Bands(t, n, f.reference_distance, f.far_subset, f.channels, w, ms, out);
      });
  FillGrid(
      f, inner, ni, 2, f.inner_correction, f.inner_filled, [&](std::size_t row) { return IsPole(f, f.inner_rows[row]); },
      [&](std::size_t node, RotorBroadbandScratch& w, std::vector<double>& ms, double* out) {
        const std::size_t i = static_cast<std::size_t>(f.inner_rows[node / ni]);
        const std::size_t k = (node % ni) * static_cast<std::size_t>(f.inner_azimuth_stride);
        LogR2Bands(t, Direction(f.polar[i], static_cast<double>(k) * f.azimuth_step), f.inner_distance,
                   f.inner_subset, f.channels, w, ms, out);
        // The correction from the reference distance's value at the same node.
        const double* ref = f.log_r2_ms.data() + (i * na + k) * nv;
        for (std::size_t b = 0; b < nv; ++b) out[b] -= ref[b];
      });
}

// The node that stands for reference node `node` (a pole's row: its node 0).
std::size_t FarNodeFilled(const BroadbandFarField& f, std::size_t node) {
  const std::size_t na = static_cast<std::size_t>(f.azimuth_nodes);
  return IsPole(f, static_cast<int>(node / na)) ? node / na * na : node;
}
std::size_t InnerNodeFilled(const BroadbandFarField& f, std::size_t node) {
  const std::size_t ni = static_cast<std::size_t>(f.inner_azimuth_nodes);
  return IsPole(f, f.inner_rows[node / ni]) ? node / ni * ni : node;
}

}  // namespace

BroadbandFarField PrepareBroadbandFarField(const RotorBroadband& t, const BroadbandFarFieldOptions& o) {
  const Rotor& rotor = *t.rotor;
  Layout l = MakeLayout(o);
  BroadbandFarField f;
  f.table = &t;
  f.reference_distance = o.reference_radii * rotor.radius;
  f.inner_distance = o.inner_radii * rotor.radius;
  f.near_distance = o.near_radii * rotor.radius;
  f.plane_direct = o.plane_direct;
  f.plane_fine_band = o.plane_fine_band;
  f.plane_fine_near_distance = o.plane_fine_near_radii * rotor.radius;
  f.channels = o.per_mechanism ? kSelfNoiseMechanisms : 1;
  if (o.per_mechanism)
    for (int m = 0; m < kSelfNoiseMechanisms; ++m) f.silent[static_cast<std::size_t>(m)] = !t.mechanisms[m];
  f.polar = std::move(l.polar);
  f.polar_nodes = static_cast<int>(f.polar.size());
  f.polar_max = o.polar_max;
  f.azimuth_nodes = l.azimuth_nodes;
  f.azimuth_step = l.azimuth_step;
  f.inner_rows = std::move(l.inner_rows);
  for (int i : f.inner_rows) f.inner_polar.push_back(f.polar[static_cast<std::size_t>(i)]);
  f.inner_azimuth_stride = l.azimuth_stride;
  f.inner_azimuth_nodes = f.azimuth_nodes / f.inner_azimuth_stride;
  f.inner_azimuth_step = f.azimuth_step * f.inner_azimuth_stride;
  f.far_subset = o.far_subset;
  f.inner_subset = o.inner_subset;
  const std::size_t nv = f.Values();  // per node
  const std::size_t far_nodes = static_cast<std::size_t>(f.polar_nodes) * static_cast<std::size_t>(f.azimuth_nodes);
  const std::size_t inner_nodes = f.inner_rows.size() * static_cast<std::size_t>(f.inner_azimuth_nodes);
  f.log_r2_ms.resize(far_nodes * nv);
  f.inner_correction.resize(inner_nodes * nv);
  f.far_filled.assign(far_nodes, 0);
  f.inner_filled.assign(inner_nodes, 0);
  if (o.on_demand) return f;
  // Every node (a pole's row by its node 0).
  std::vector<std::size_t> far, inner;
  for (std::size_t node = 0; node < far_nodes; ++node)
    if (FarNodeFilled(f, node) == node) far.push_back(node);
  for (std::size_t node = 0; node < inner_nodes; ++node)
    if (InnerNodeFilled(f, node) == node) inner.push_back(node);
  FillNodes(f, far, inner);
  return f;
}

double FillBroadbandFarField(BroadbandFarField& f, const BroadbandPropagation& paths, std::span<const Vec3> observers,
                             std::span<const double> image_plane_z) {
  if (observers.empty()) return 0.0;
  if (image_plane_z.empty() || (image_plane_z.size() != 1 && image_plane_z.size() != observers.size()))
    throw std::invalid_argument("FillBroadbandFarField: one image plane, or one per observer");
  const RotorBroadband& t = *f.table;
  const std::size_t na = static_cast<std::size_t>(f.azimuth_nodes), ni = static_cast<std::size_t>(f.inner_azimuth_nodes);
  const std::size_t stride = static_cast<std::size_t>(f.inner_azimuth_stride);
  // The nodes read, marked by every observer's geometry in parallel (a
  // node's mark is set, never cleared: the same whatever the order).
  std::unique_ptr<std::atomic<std::uint8_t>[]> far_read(new std::atomic<std::uint8_t>[f.far_filled.size()]());
  std::unique_ptr<std::atomic<std::uint8_t>[]> inner_read(new std::atomic<std::uint8_t>[f.inner_filled.size()]());
  const Limits limits{f.near_distance, f.polar_max, f.plane_direct, f.plane_fine_band, f.plane_fine_near_distance};
  ParallelFor(observers.size(), 64, [&](const IndexRange& range) {
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      Emission direct, reflected;
      const double plane = image_plane_z[image_plane_z.size() == 1 ? 0 : j];
      if (!Reads(t, limits, paths, observers[j], plane, direct, reflected)) continue;
      for (const Emission* e : {&direct, &reflected}) {
        if (e == &reflected && !paths.ground) break;
        const Cell c = Locate(f.polar, f.azimuth_nodes, f.azimuth_step, e->theta, e->phi);
        for (std::size_t node : {c.c00, c.c01, c.c10, c.c11})
          far_read[FarNodeFilled(f, node)].store(1, std::memory_order_relaxed);
        const Cell q = Locate(f.inner_polar, f.inner_azimuth_nodes, f.inner_azimuth_step, e->theta, e->phi);
        for (std::size_t node : {q.c00, q.c01, q.c10, q.c11}) {
          const std::size_t filled = InnerNodeFilled(f, node);
          inner_read[filled].store(1, std::memory_order_relaxed);
          // Its correction is taken from the reference node at its direction.
          const std::size_t ref = static_cast<std::size_t>(f.inner_rows[filled / ni]) * na + (filled % ni) * stride;
          far_read[FarNodeFilled(f, ref)].store(1, std::memory_order_relaxed);
        }
      }
    }
  });
  std::vector<std::size_t> far, inner;
  for (std::size_t node = 0; node < f.far_filled.size(); ++node)
    if (far_read[node].load(std::memory_order_relaxed) && !f.far_filled[node]) far.push_back(node);
  for (std::size_t node = 0; node < f.inner_filled.size(); ++node)
    if (inner_read[node].load(std::memory_order_relaxed) && !f.inner_filled[node]) inner.push_back(node);
  FillNodes(f, far, inner);
  const double blades = static_cast<double>(std::max(1, t.blades));
  return static_cast<double>(far.size()) / (f.far_subset.one_blade ? blades : 1.0) +
         static_cast<double>(inner.size()) / (f.inner_subset.one_blade ? blades : 1.0);
}

double BroadbandFarFieldCost(const RotorBroadband& t, const BroadbandFarFieldOptions& o) {
  const Layout l = MakeLayout(o);
  const int np = static_cast<int>(l.polar.size());
  auto directions = [&](int rows, int azimuths, bool first_pole, bool last_pole) {
    // The poles once each, every other row at every azimuth.
    return static_cast<double>(rows - (first_pole ? 1 : 0) - (last_pole ? 1 : 0)) * azimuths + (first_pole ? 1 : 0) +
           (last_pole ? 1 : 0);
  };
  const double blades = static_cast<double>(std::max(1, t.blades));
  const bool south_pole = IsPoleRow(np - 1, np, o.polar_max);
  const double far = directions(np, l.azimuth_nodes, true, south_pole) / (o.far_subset.one_blade ? blades : 1.0);
  const double inner = directions(static_cast<int>(l.inner_rows.size()), l.azimuth_nodes / l.azimuth_stride, true,
                                  south_pole) /
                       (o.inner_subset.one_blade ? blades : 1.0);
  return far + inner;
}

bool BroadbandFarFieldBands(const BroadbandFarField& f, const BroadbandPropagation& paths, const Vec3& observer,
                            double image_plane_z, RotorBroadbandScratch& w, std::span<double> out) {
  const RotorBroadband& t = *f.table;
  const int nb = t.bands;
  if (out.size() != f.Values())
    throw std::invalid_argument("BroadbandFarFieldBands: out must hold one mean square per band (and mechanism)");
  Emission direct, reflected;
  const bool far = Reads(t,
                         Limits{f.near_distance, f.polar_max, f.plane_direct, f.plane_fine_band,
                                f.plane_fine_near_distance},
                         paths, observer, image_plane_z,
                         direct, reflected);
  if (!far) {
    // Near the rotor (or where the table has no directions): the direct sum.
    if (f.channels == kSelfNoiseMechanisms) {
      ReceivedRotorBroadband(t, paths, observer, image_plane_z, w, out);
      return false;
    }
    w.mechanisms.resize(static_cast<std::size_t>(kSelfNoiseMechanisms) * nb);
    ReceivedRotorBroadband(t, paths, observer, image_plane_z, w, w.mechanisms);
    for (int q = 0; q < nb; ++q) {
      double sum = 0.0;
      for (int j = 0; j < kSelfNoiseMechanisms; ++j) sum += w.mechanisms[static_cast<std::size_t>(j) * nb + q];
      out[q] = sum;
    }
    return false;
  }
  std::fill(out.begin(), out.end(), 0.0);
  AddInterpolated(f, direct, [&](int q) { return paths.Absorption(q, direct.distance); }, out);
  if (paths.ground) {
    const double cos_theta = ImageIncidenceCosine(reflected.hub, observer, image_plane_z, reflected.distance);
    AddInterpolated(
        f, reflected,
        [&](int q) { return paths.Reflection(q, reflected.distance, cos_theta) * paths.Absorption(q, reflected.distance); },
        out);
  }
  return true;
}

}  // namespace heron
