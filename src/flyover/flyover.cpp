// The flyover run (heron/flyover/flyover.hpp). Per observer set and leg, a plan
// says which hub-relative points the set's observers need at which
// reception times; the points go through RunCase as the observers of the
// leg's case; the exposure stage then reads each observer's history from
// them.
//
// A leg along a grid axis (level, a grid with uniform spacing d along it):
// the reception time step is dt = d / (q V), so between steps the hub moves
// a whole 1/q of the spacing, and an observer at grid column i hears at step
// n the hub-relative point of lattice column q i -+ n on the row of its own
// lateral offset. One hub-relative map (rows: the grid's, columns: the
// lattice over the leg and the propagation tail) serves every observer and
// time, with no interpolation: each observer's history holds exactly the
// values a per-observer evaluation would give. Elsewhere (turned legs, lists,
// spheres, climbing legs) every observer's hub-relative points are
// evaluated on their own: no interpolation either, at a cost of the number
// of steps times the observers. Over a ground, a climbing or descending
// leg's points carry the ground plane each sees (ObserverSet::image_plane_z):
// the fixed observer's image is fixed, so relative to the hub it moves as
// the observer does. A hover holds the hub at rest: one hub-relative point
// per observer serves every step of the hover.
//
// A set streams: every leg's step and map (Frame) are fixed over the whole
// set, then its observers go in chunks of whole grid rows (ChunkStep), each
// with its part of the map (ChunkPlan: the map's rows the chunk's observers
// read, the same points with the same coordinates), its evaluation and its
// exposures, handed to the sinks as one block; memory stays bounded by the
// chunk and the outputs are those of one chunk, bit for bit.

#include "heron/flyover/flyover.hpp"

#include "heron/source/phase_one.hpp"
#include "acoustics/groups.hpp"
#include "flyover/broadband.hpp"
#include "flyover/harmonic_count.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "heron/base/clock.hpp"
#include "heron/base/error.hpp"
#include "heron/levels/bands.hpp"
#include "heron/levels/epnl.hpp"
#include "heron/levels/levels.hpp"
#include "heron/levels/mean_square.hpp"
#include "heron/levels/ripple.hpp"
#include "heron/source/kinematics.hpp"
#include "heron/base/units.hpp"
#include "base/parallel_for.hpp"

namespace heron {
namespace {

// One source's share of a hub-relative point (the breakdown of a case of two
// or more rotors): its own A-weighted and unweighted mean squares (Pa^2) and
// the peaks of its ripple's F and S responses (Pa^2), as the totals' are
// taken but of that source alone.
struct SourceMeanSquares {
  double a = 0.0, z = 0.0, ripple_f = 0.0, ripple_s = 0.0;
};

// Takes the levels stage's totals (independent sources by energy, each
// harmonic A-weighted at its own received frequency) as mean squares, and
// the peaks of the time-weighted responses to their ripple within a blade
// passage (heron/levels/ripple.hpp): each independent source's, summed. The
// sum is what sources at unrelated frequencies reach when their peaks meet;
// for one source it is its own. The sources' cross terms, like their energy
// sum, leave out beats between them.
class MeanSquareCollector final : public Sink {
 public:
  struct Out {
    std::vector<double>& a;
    std::vector<double>& z;
    std::vector<double>& ripple_f;
    std::vector<double>& ripple_s;
    // The certification bands' mean squares of all rotors (50 Hz .. 10 kHz,
    // [point * kCertificationBands + i], Pa^2), for EPNL, and the bound of
    // the total noy of any record the point's step is averaged into.
    std::vector<float>& bands;
    // The breakdown, [point * S + s] over `sources` (FlyoverSources; empty:
    // none, and by_source is not touched).
    const std::vector<std::string>& sources;
    std::vector<SourceMeanSquares>& by_source;
    std::vector<NoyParts>& noy_bound;
  };
  // `half_a`: also the A-weighted mean squares of each source's first K / 2
  // harmonics (the check of K, flyover/harmonic_count.hpp).
  explicit MeanSquareCollector(Out out, HarmonicCapture* capture = nullptr, std::vector<double>* half_a = nullptr)
      : out_(out), capture_(capture), half_a_(half_a) {}
  void WriteBlock(const BlockView& block) override {
    if (capture_ != nullptr) capture_->Take(block);
    const std::size_t J = block.positions.size(), R = block.spectra.rotors.size();
    const std::vector<SourceLevels>& levels = block.levels.sources;
    const std::size_t S = out_.sources.size();
    if (S > 0) CheckSources(block.spectra);
    ParallelFor(J, 256, [&](const IndexRange& r) {
      RippleScratch scratch;
      for (std::size_t j = r.begin(); j != r.end(); ++j) {
        out_.a[block.first + j] = MeanSquareFromLevel(block.levels.total_dba_db[j]);
        out_.z[block.first + j] = MeanSquareFromLevel(block.levels.total_oaspl_db[j]);
        RipplePeak sum;
        for (std::size_t s = 0; s < levels.size(); ++s) {
          // The totals take the independent sources; the breakdown every source.
          if (!levels[s].independent && S == 0) continue;
          const RotorSpectra& spectra = s < R ? block.spectra.rotors[s] : block.spectra.groups[s - R];
          const std::size_t K = static_cast<std::size_t>(spectra.num_harmonics), first = j * K;
          const RipplePeak p = RipplePeaks(std::span(spectra.p_cos_pa.data() + first, K),
                                           std::span(spectra.p_sin_pa.data() + first, K),
                                           std::span(spectra.frequency_hz.data() + first, K), scratch);
          if (levels[s].independent) {
            sum.fast += p.fast;
            sum.slow += p.slow;
          }
          if (S > 0) {
            out_.by_source[(block.first + j) * S + s] = {MeanSquareFromLevel(levels[s].dba_db[j]),
                                                         MeanSquareFromLevel(levels[s].oaspl_db[j]), p.fast, p.slow};
          }
        }
        out_.ripple_f[block.first + j] = sum.fast;
        out_.ripple_s[block.first + j] = sum.slow;
        const std::size_t nb = kNumBands, nc = kCertificationBands;
        for (std::size_t i = 0; i < nc; ++i) {
          const double level = block.levels.total_band_spl_db[j * nb + static_cast<std::size_t>(CertificationBandIndex(static_cast<int>(i)))];
          out_.bands[(block.first + j) * nc + i] = static_cast<float>(MeanSquareFromLevel(level));
        }
        out_.noy_bound[block.first + j] =
            StepNoyBound(std::span<const float, kCertificationBands>(out_.bands.data() + (block.first + j) * nc, nc));
        if (half_a_ != nullptr) (*half_a_)[block.first + j] = HalfMeanSquareA(block, j);
      }
    });
  }
  void Finish(const ConvergenceSummary&) override {}

 private:
  // The block's sources are the breakdown's, in its order.
  void CheckSources(const Footprint& spectra) const {
    std::vector<std::string> found;
    for (const RotorSpectra& r : spectra.rotors) found.push_back(SourceTag(r.members));
    for (const RotorSpectra& g : spectra.groups) found.push_back(SourceTag(g.members));
    if (found != out_.sources) throw std::logic_error("flyover: a leg's sources are not the case's");
  }
  // As the levels stage's total_dba_db (independent sources by energy, each
  // harmonic A-weighted at its received frequency), over k <= K / 2.
  static double HalfMeanSquareA(const BlockView& block, std::size_t j) {
    const std::vector<SourceLevels>& levels = block.levels.sources;
    const std::size_t R = block.spectra.rotors.size();
    double energy = 0.0;
    for (std::size_t s = 0; s < levels.size(); ++s) {
      if (!levels[s].independent) continue;
      const RotorSpectra& spectra = s < R ? block.spectra.rotors[s] : block.spectra.groups[s - R];
      const std::size_t K = static_cast<std::size_t>(levels[s].num_harmonics);
      for (std::size_t k = 0; k < K / 2; ++k) {
        const double spl = levels[s].spl_db[j * K + k];
        if (std::isfinite(spl)) energy += PowerRatio(spl + AWeightingDb(spectra.frequency_hz[j * K + k]));
      }
    }
    return MeanSquareFromLevel(LevelOfPowerRatio(energy));
  }
  Out out_;
  HarmonicCapture* capture_ = nullptr;
  std::vector<double>* half_a_ = nullptr;
};

// Whether `axis` values are uniform: x[i] = x[0] + i d to rounding.
bool Uniform(const std::vector<double>& axis, double& d) {
  if (axis.size() < 2) return false;
  d = (axis.back() - axis.front()) / static_cast<double>(axis.size() - 1);
  if (!(d > 0)) return false;
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const double expected = axis.front() + static_cast<double>(i) * d;
    if (std::abs(axis[i] - expected) > 1e-9 * std::max({1.0, std::abs(expected), d})) return false;
  }
  return true;
}

// What one leg needs of one set.
struct LegPlan {
  const FlightLeg* leg = nullptr;
  bool last = false;
  bool hover = false;        // the hub at rest: one point per observer for every step
  double dt = 0.0;           // s
  double half_period = 0.0;  // T / 2 of rotor 1, s (see ReceptionTime)
  std::size_t steps = 0;     // n = 0 .. steps - 1
  // The map: the axis the leg flies along (0: x, 1: y), its sign, q, the
  // lattice's first column m_min and width.
  bool mapped = false;
  int axis = 0, sign = 1;
  long q = 1, m_min = 0;
  std::size_t width = 0, nx = 0;
  double spacing = 0.0;  // d, m
  // The chunk's part of the map (ChunkPlan): its first grid row, and on a
  // leg along Y the first lattice row it holds and how many of its points
  // the previous chunk evaluated (kept from it, the first ones).
  std::size_t row0 = 0, kept = 0;
  long band_lo = 0;
  // Per observer: the accepted steps [first_n, first_n + count), and (per
  // observer evaluation) where its points start.
  std::vector<std::size_t> first_n, count, offset;
  std::vector<double> t_first, t_last;  // per observer: the window of arrivals from the leg, s
  ObserverSet points;              // the hub-relative points, leg-case axes
  std::vector<double> ms_a, ms_z;  // their mean squares, Pa^2
  std::vector<double> ripple_f, ripple_s;  // the peaks of their ripple's F and S responses, Pa^2
  std::vector<float> bands;  // their certification bands' mean squares, [i * kCertificationBands + b], Pa^2
  std::vector<SourceMeanSquares> by_source;  // two or more rotors: each source's, [i * S + s]
  std::vector<NoyParts> noy_bound;  // per point: StepNoyBound of its bands (the broadband's included)
  std::vector<double> ms_a_half;           // with `check`: of the first K / 2 harmonics (and the broadband), Pa^2
  std::vector<double> ms_a_tonal;          // with broadband: the harmonics' A-weighted mean squares alone, Pa^2
  std::optional<HarmonicCapture> capture;  // the harmonics of the points histories read

  // The evaluator's observer at P + xi moves with the hub at constant offset
  // xi - V T/2 over its analysis period [0, T): the fixed observer has that
  // offset at leg time n dt + T/2.
  double ReceptionTime(std::size_t n) const { return leg->t_start + static_cast<double>(n) * dt + half_period; }
  std::size_t Index(std::size_t j, std::size_t n) const {
    if (hover) return offset[j];
    if (!mapped) return offset[j] + (n - first_n[j]);
    const std::size_t row = j / nx, column = j % nx;
    const long along = axis == 0 ? static_cast<long>(column) : static_cast<long>(row0 + row);
    const std::size_t m = static_cast<std::size_t>(q * along - sign * static_cast<long>(n) - m_min - band_lo);
    return axis == 0 ? row * width + m : m * nx + column;
  }
  // The hub-relative points of an observer with `steps` accepted steps
  // (evaluated per observer).
  std::size_t Points(std::size_t steps) const { return hover ? std::min<std::size_t>(steps, 1) : steps; }
};

// The part of step n of `plan` (held over [t_n - dt/2, t_n + dt/2)) during
// which x_o receives sound emitted on the leg: the window [t_first, t_last]
// between the arrivals of what the hub emitted at the leg's start and end
// (reception time grows with emission time), so consecutive legs share their
// corner's arrival time and the path's ends are cut exactly. Returns the
// overlap's length (s) and its end.
struct Overlap {
  double length = 0.0;
  double end = 0.0;
};
Overlap StepOverlap(const LegPlan& plan, double t_first, double t_last, std::size_t n) {
  const double t = plan.ReceptionTime(n);
  const double begin = std::max(t - 0.5 * plan.dt, t_first);
  const double end = std::min(t + 0.5 * plan.dt, t_last);
  return {std::max(0.0, end - begin), end};
}
Overlap StepOverlap(const LegPlan& plan, std::size_t j, std::size_t n) {
  return StepOverlap(plan, plan.t_first[j], plan.t_last[j], n);
}

// The accepted steps of an observer at x: the one run [first, first +
// count) of steps overlapping its window [t_first, t_last].
struct Accepted {
  double t_first = 0.0, t_last = 0.0;
  std::size_t first = 0, count = 0;
};
Accepted AcceptedSteps(const LegPlan& plan, const Vec3& x, double c0) {
  const FlightLeg& leg = *plan.leg;
  Accepted a;
  a.t_first = leg.t_start + Distance(x, leg.start) / c0;
  a.t_last = leg.t_end + Distance(x, leg.end) / c0;
  std::size_t n = 0;
  while (n < plan.steps && StepOverlap(plan, a.t_first, a.t_last, n).length <= 0.0) ++n;
  a.first = n;
  while (n < plan.steps && StepOverlap(plan, a.t_first, a.t_last, n).length > 0.0) ++n;
  a.count = n - a.first;
  return a;
}

// What one leg needs of the whole set, before the set is cut into chunks:
// the reception step, the steps, and on a leg along a grid axis the map's
// lattice (every chunk reads the same map). Throws when the points of a leg
// evaluated per observer would exceed the limit of a set.
LegPlan Frame(const Case& rc, const ObserverSet& set, const FlightLeg& leg, bool last, const FlyoverOptions& options,
              bool allow_map) {
  LegPlan plan;
  plan.leg = &leg;
  plan.last = last;
  plan.hover = leg.hover;
  plan.half_period = 0.5 / rc.rotors[0].BladePassageFrequencyHz();
  const double speed = std::sqrt(leg.velocity[0] * leg.velocity[0] + leg.velocity[1] * leg.velocity[1] +
                                 leg.velocity[2] * leg.velocity[2]);
  // A leg along a grid axis with uniform spacing there: the map.
  double d = 0.0;
  const bool level = leg.Level();
  if (!allow_map || leg.hover) {
  } else if (set.kind == ObserverSetKind::kGrid && level && leg.velocity[1] == 0.0 && Uniform(set.x, d)) {
    plan.axis = 0;
    plan.mapped = true;
  } else if (set.kind == ObserverSetKind::kGrid && level && leg.velocity[0] == 0.0 && Uniform(set.y, d)) {
    plan.axis = 1;
    plan.mapped = true;
  }
  if (plan.mapped) {
    plan.q = std::max<long>(1, static_cast<long>(std::ceil(d / (speed * options.max_time_step_s) - 1e-9)));
    plan.dt = d / (static_cast<double>(plan.q) * speed);
    plan.sign = leg.velocity[plan.axis] > 0 ? 1 : -1;
    plan.spacing = d;
  } else {
    plan.dt = options.max_time_step_s;
  }
  // Reception ends by t_end + the longest propagation time from the leg.
  const std::size_t J = set.size();
  double reach = 0.0;
  for (std::size_t j = 0; j < J; ++j) {
    const Vec3 x = set.Position(j);
    reach = std::max({reach, Distance(x, leg.start), Distance(x, leg.end)});
  }
  const double c0 = rc.c0;
  const double last_reception = (leg.t_end - leg.t_start) + reach / (c0 - speed);
  plan.steps = static_cast<std::size_t>(std::ceil(last_reception / plan.dt)) + 2;
  if (plan.mapped) {
    // Lattice columns m = q i - sign n over every column i and step n.
    const std::vector<double>& along = plan.axis == 0 ? set.x : set.y;
    const long span_i = plan.q * static_cast<long>(along.size() - 1), span_n = static_cast<long>(plan.steps - 1);
    plan.m_min = plan.sign > 0 ? -span_n : 0;
    const long m_max = plan.sign > 0 ? span_i : span_i + span_n;
    plan.width = static_cast<std::size_t>(m_max - plan.m_min + 1);
    plan.nx = set.x.size();
    return plan;
  }
  std::atomic<std::size_t> total{0};
  ParallelFor(J, 256, [&](const IndexRange& r) {
    std::size_t sum = 0;
    for (std::size_t j = r.begin(); j != r.end(); ++j)
      sum += plan.Points(AcceptedSteps(plan, set.Position(j), c0).count);
    total += sum;
  });
  if (total > kMaxObserversPerSet) {
    throw InputError(rc.flight->origin + ": set " + set.name + ": expected at most " +
                     std::to_string(kMaxObserversPerSet) + " hub-relative points per leg, found " +
                     std::to_string(total.load()) +
                     " (a grid flown across its axes is evaluated per observer and time)");
  }
  return plan;
}

// The part of `frame` that observers [first, first + positions.size()) of
// `set` read (a map: whole grid rows). On a leg along X the chunk's rows of
// the map; along Y the band of lattice rows its observers read, of which
// those `previous` (the chunk before, null: none) holds are kept from it.
// Every point has the coordinates it has in the whole map.
LegPlan ChunkPlan(const Case& rc, const ObserverSet& set, const LegPlan& frame, const std::vector<Vec3>& positions,
                  std::size_t first, const LegPlan* previous) {
  LegPlan plan = frame;
  const FlightLeg& leg = *plan.leg;
  const std::size_t J = positions.size();
  plan.first_n.assign(J, 0);
  plan.count.assign(J, 0);
  plan.t_first.assign(J, 0.0);
  plan.t_last.assign(J, 0.0);
  ParallelFor(J, 256, [&](const IndexRange& r) {
    for (std::size_t j = r.begin(); j != r.end(); ++j) {
      const Accepted a = AcceptedSteps(plan, positions[j], rc.c0);
      plan.t_first[j] = a.t_first;
      plan.t_last[j] = a.t_last;
      plan.first_n[j] = a.first;
      plan.count[j] = a.count;
    }
  });

  plan.points.kind = plan.mapped ? ObserverSetKind::kGrid : ObserverSetKind::kList;
  plan.points.origin = set.origin;
  plan.points.name = "hub-relative points of set " + set.name;
  if (plan.mapped) {
    const std::vector<double>& along = plan.axis == 0 ? set.x : set.y;
    const double s = plan.spacing / static_cast<double>(plan.q);
    const std::size_t r0 = first / plan.nx, r1 = r0 + J / plan.nx;
    plan.row0 = r0;
    // The lattice indices held, [lo, hi] (0 .. width - 1).
    long lo = 0, hi = static_cast<long>(plan.width) - 1;
    if (plan.axis == 1) {
      const long span_n = static_cast<long>(plan.steps - 1);
      lo = plan.q * static_cast<long>(r0) - (plan.sign > 0 ? span_n : 0) - plan.m_min;
      hi = plan.q * static_cast<long>(r1 - 1) + (plan.sign > 0 ? 0 : span_n) - plan.m_min;
      plan.band_lo = lo;
      if (previous != nullptr) {
        const long previous_hi = previous->band_lo + static_cast<long>(previous->ms_a.size() / plan.nx) - 1;
        if (previous_hi >= lo) plan.kept = static_cast<std::size_t>(previous_hi - lo + 1) * plan.nx;
      }
    }
    const long evaluated_lo = lo + static_cast<long>(plan.kept / plan.nx);
    std::vector<double> lattice(static_cast<std::size_t>(hi - evaluated_lo + 1));
    for (std::size_t k = 0; k < lattice.size(); ++k) {
      const long m = evaluated_lo + static_cast<long>(k);
      lattice[k] = along.front() + static_cast<double>(m + plan.m_min) * s;
    }
    // P + xi = the lattice itself (P: the leg's start, the leg case's hub).
    if (plan.axis == 0) {
      plan.points.x = lattice;
      plan.points.y.assign(set.y.begin() + static_cast<std::ptrdiff_t>(r0), set.y.begin() + static_cast<std::ptrdiff_t>(r1));
    } else {
      plan.points.x = set.x;
      plan.points.y = lattice;
    }
    plan.points.z = set.z;
  } else {
    plan.offset.assign(J, 0);
    std::size_t total = 0;
    for (std::size_t j = 0; j < J; ++j) {
      plan.offset[j] = total;
      total += plan.Points(plan.count[j]);
    }
    plan.points.points.resize(total);
    // Over a ground, a climbing or descending leg: the fixed observer's
    // image x_o' (its mirror in the ground Z = g) is x_o' - x_h(t) from the
    // hub at step n's time t, which is the mirror of the point P + x_o -
    // x_h(t) (P: the leg's start, the leg case's hub) in the plane
    // Z = g - (Z_h(t) - Z_P): the ground as seen from the hub then. A level
    // leg's plane is the case's (none given: the evaluator's own).
    const bool moving_image = rc.ground.has_value() && !leg.Level();
    if (moving_image) plan.points.image_plane_z.resize(total);
    ParallelFor(J, 256, [&](const IndexRange& r) {
      for (std::size_t j = r.begin(); j != r.end(); ++j) {
        for (std::size_t c = 0; c < plan.Points(plan.count[j]); ++c) {
          const std::size_t n = plan.first_n[j] + c;
          const Vec3 hub = leg.Position(leg.t_start + static_cast<double>(n) * plan.dt);
          Vec3& p = plan.points.points[plan.offset[j] + c];
          for (int k = 0; k < 3; ++k) p[k] = leg.start[k] + (positions[j][k] - hub[k]);
          if (moving_image) plan.points.image_plane_z[plan.offset[j] + c] = rc.ground->height - (hub[2] - leg.start[2]);
        }
      }
    });
  }
  return plan;
}

// Puts the points of `previous` that `plan` keeps (its last ones) before
// the points `plan` evaluated.
void KeepPoints(LegPlan& plan, const LegPlan& previous) {
  if (plan.kept == 0) return;
  const std::size_t from = previous.ms_a.size() - plan.kept;
  for (auto [mine, theirs] : {std::pair{&plan.ms_a, &previous.ms_a}, std::pair{&plan.ms_z, &previous.ms_z},
                              std::pair{&plan.ripple_f, &previous.ripple_f},
                              std::pair{&plan.ripple_s, &previous.ripple_s},
                              std::pair{&plan.ms_a_half, &previous.ms_a_half},
                              std::pair{&plan.ms_a_tonal, &previous.ms_a_tonal}}) {
    if (theirs->empty()) continue;  // ms_a_half: only with the check of K; ms_a_tonal: with broadband
    mine->insert(mine->begin(), theirs->begin() + static_cast<std::ptrdiff_t>(from), theirs->end());
  }
  plan.noy_bound.insert(plan.noy_bound.begin(), previous.noy_bound.begin() + static_cast<std::ptrdiff_t>(from),
                        previous.noy_bound.end());
  // The certification bands: kCertificationBands a point; the breakdown's S.
  plan.bands.insert(plan.bands.begin(),
                    previous.bands.begin() + static_cast<std::ptrdiff_t>(from * kCertificationBands),
                    previous.bands.end());
  if (previous.by_source.empty()) return;
  const std::size_t S = previous.by_source.size() / previous.ms_a.size();
  plan.by_source.insert(plan.by_source.begin(), previous.by_source.begin() + static_cast<std::ptrdiff_t>(from * S),
                        previous.by_source.end());
}

// Observers per chunk of `set`: whole grid rows (a multiple of the HDF5
// files' chunk height where it fits), as many as keep the chunk's
// hub-relative points over every leg within `points` (on a leg along Y
// beside the band of the propagation tail every chunk holds) and its
// observers within points / 8. At least one row.
std::size_t ChunkStep(const ObserverSet& set, const std::vector<LegPlan>& frames, std::size_t points) {
  const SetShape shape = Shape(set);
  const std::size_t unit = shape.grid ? shape.columns : 1;
  std::size_t per_unit = 1;
  for (const LegPlan& f : frames) {
    if (!f.mapped) per_unit += unit * (f.hover ? 1 : f.steps);
    else per_unit += f.axis == 0 ? f.width : static_cast<std::size_t>(f.q) * f.nx;
  }
  std::size_t units = std::max<std::size_t>(1, std::min(points / per_unit, points / 8 / unit));
  const std::size_t align = shape.grid ? kGridChunkRows : 16384;
  if (units >= align) units -= units % align;
  return std::min(units * unit, std::max<std::size_t>(set.size(), 1));
}

// The requested observers of a set: (local index, run-wide number).
std::vector<std::pair<std::size_t, std::size_t>> HistoryObservers(const HistoryRequest& request, std::size_t run_first,
                                                                  std::size_t J) {
  std::vector<std::pair<std::size_t, std::size_t>> found;
  if (request.empty()) return found;
  for (std::size_t number : request.observers)
    if (number > run_first && number <= run_first + J) found.emplace_back(number - run_first - 1, number);
  return found;
}

// The hub-relative points of `plan` the requested observers read.
std::vector<std::size_t> HistoryPoints(const LegPlan& plan,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& observers) {
  std::vector<std::size_t> points;
  for (const auto& [j, number] : observers)
    for (std::size_t c = 0; c < plan.count[j]; ++c) points.push_back(plan.Index(j, plan.first_n[j] + c));
  return points;
}

// Each requested observer's history: the steps its exposure was computed
// from (the same overlaps and mean squares), with the harmonics kept.
void WriteHistories(const Case& rc, const std::vector<LegPlan>& plans,
                    const std::vector<std::pair<std::size_t, std::size_t>>& observers,
                    const std::vector<Vec3>& positions, const std::vector<Exposure>& exposures,
                    const HistoryRequest& request) {
  for (const auto& [j, number] : observers) {
    ObserverHistory h;
    h.observer = number;
    h.position = positions[j];
    h.exposure = exposures[j];
    for (const LegPlan& plan : plans) {
      if (!plan.capture || plan.count[j] == 0) continue;
      h.sources = plan.capture->sources();
      h.harmonics = plan.capture->harmonics();
      for (std::size_t c = 0; c < plan.count[j]; ++c) {
        const std::size_t n = plan.first_n[j] + c;
        const std::size_t i = plan.Index(j, n);
        const Overlap o = StepOverlap(plan, j, n);
        HistoryStep step;
        step.sample = {o.end, o.length, plan.ms_a[i], plan.ms_z[i], plan.ripple_f[i], plan.ripple_s[i]};
        step.t_s = plan.ReceptionTime(n);
        step.hub = EmittingHub(*plan.leg, positions[j], step.t_s, rc.c0);
        plan.capture->Fill(i, step);
        AddStepToBandRecords(o.end, o.length,
                             std::span<const float>(plan.bands.data() + i * kCertificationBands, kCertificationBands),
                             h.band_records);
        h.steps.push_back(std::move(step));
      }
    }
    for (HistorySink* sink : request.sinks) sink->Write(h);
  }
}

// Evaluates the points of `plan` (leg l of `set`) through RunCase as the
// observers of the leg's case, into the plan's mean squares and ripple, and
// each of `sources`' own (none: no breakdown).
void EvaluatePlan(const Case& rc, const RunOptions& options, const RunControl& control,
                  const std::vector<FlightLeg>& legs, std::size_t l, const ObserverSet& set,
                  const std::vector<std::pair<std::size_t, std::size_t>>& history_observers,
                  const std::vector<std::string>& sources, LegPlan& plan, FlyoverSummary& fs,
                  ConvergenceSummary& convergence, bool keep_half, LegBroadband* broadband) {
  const Flight& flight = *rc.flight;
  const std::size_t P = plan.points.size();
  plan.ms_a.assign(P, 0.0);
  plan.ms_z.assign(P, 0.0);
  plan.ripple_f.assign(P, 0.0);
  plan.ripple_s.assign(P, 0.0);
  plan.bands.assign(P * kCertificationBands, 0.0f);
  plan.by_source.assign(P * sources.size(), SourceMeanSquares{});
  plan.noy_bound.assign(P, NoyParts{});
  if (keep_half) plan.ms_a_half.assign(P, 0.0);
  fs.hub_relative_points += P;
  if (!history_observers.empty()) plan.capture.emplace(HistoryPoints(plan, history_observers));
  if (P > 0) {
    Case lc = LegCase(rc, legs[l]);
    lc.observer_sets.push_back(plan.points);
    MeanSquareCollector collector({plan.ms_a, plan.ms_z, plan.ripple_f, plan.ripple_s, plan.bands, sources,
                                   plan.by_source, plan.noy_bound},
                                  plan.capture ? &*plan.capture : nullptr, keep_half ? &plan.ms_a_half : nullptr);
    Sink* collect[] = {&collector};
    Summary s;
    RunControl leg_control;
    leg_control.scheduler = control.scheduler;
    // The harmonics through RunCase; the broadband below, from the leg's
    // far-field tables (flyover/broadband.hpp).
    RunOptions leg_options = options;
    leg_options.tonal_only = true;
    try {
      RunCase(lc, leg_options, collect, &s, leg_control);
    } catch (const InputError& e) {
      throw InputError(flight.waypoints_origin + ": flight.waypoints[" + std::to_string(l) + "] -> [" +
                       std::to_string(l + 1) + "]: the hub-relative points of set " + set.name +
                       " (positions with the hub at waypoint " + std::to_string(l) + "): " + e.what());
    }
    fs.evaluation.evaluation_s += s.evaluation_s;
    fs.harmonics = std::max(fs.harmonics, s.harmonics_max);
    fs.evaluation.threads = s.threads;
    fs.evaluation.simd_level = s.simd_level;
    fs.evaluation.propagation = s.propagation;
    fs.evaluation.options = s.options;
    MergeConvergence(convergence, s.convergence, options.mode);
    if (broadband != nullptr) {
      const auto broadband_start = std::chrono::steady_clock::now();
      plan.ms_a_tonal = plan.ms_a;
      const std::size_t R = rc.rotors.size(), S = sources.size();
      std::vector<double> rotor_a(S > 0 ? P * R : 0, 0.0), rotor_z(rotor_a.size(), 0.0);
      AddLegBroadband(*broadband, plan.points, {plan.ms_a, plan.ms_z, plan.ms_a_half, plan.bands, rotor_a, rotor_z});
      // The EPNL stage skips records by each step's noy bound: the bound of
      // the whole spectrum, the broadband's bands in it.
      for (std::size_t k = 0; k < P; ++k)
        plan.noy_bound[k] = StepNoyBound(std::span<const float, kCertificationBands>(
            plan.bands.data() + k * kCertificationBands, kCertificationBands));
      if (S > 0) {
        // The breakdown: each source's members' broadband (a rotor's own, a
        // coherent group's members'), the sources in the levels' order.
        std::vector<double> bpf;
        for (const Rotor& rotor : rc.rotors) bpf.push_back(rotor.BladePassageFrequencyHz());
        std::vector<std::vector<int>> members;
        for (std::size_t h = 0; h < R; ++h) members.push_back({static_cast<int>(h)});
        for (const std::vector<int>& g : CoherentGroups(bpf)) members.push_back(g);
        for (std::size_t k = 0; k < P; ++k)
          for (std::size_t q = 0; q < S && q < members.size(); ++q)
            for (int h : members[q]) {
              plan.by_source[k * S + q].a += rotor_a[k * R + static_cast<std::size_t>(h)];
              plan.by_source[k * S + q].z += rotor_z[k * R + static_cast<std::size_t>(h)];
            }
      }
      fs.evaluation.evaluation_s += SecondsSince(broadband_start);
    }
  }
}

// The exposure stage of a chunk (observers first.. of `set`): each
// observer's history from its own slots.
// `time_above` receives each observer's time above the thresholds
// (observer-major, thresholds_ms.size() per observer), `by_source` with S
// sources (the breakdown) each source's exposure from the same steps
// (observer-major, S per observer), `band_at_pnltm` the band levels of its
// PNLTM record (ExposureBlock::band_spl_at_pnltm_db).
std::vector<Exposure> ChunkExposures(const Case& rc, const ObserverSet& set, bool plain, Aircraft aircraft,
                                     std::size_t first, const std::vector<LegPlan>& plans,
                                     const std::vector<double>& thresholds_ms, std::vector<double>& time_above,
                                     std::size_t S, std::vector<SourceExposure>& by_source,
                                     std::vector<double>& band_at_pnltm, FlyoverSummary& fs) {
  const auto exposure_start = std::chrono::steady_clock::now();
  const std::size_t J = plans.empty() ? 0 : plans.front().count.size();
  const bool with_broadband =
      std::any_of(plans.begin(), plans.end(), [](const LegPlan& p) { return !p.ms_a_tonal.empty(); });
  std::vector<Exposure> exposures(J);
  const std::size_t T = thresholds_ms.size();
  time_above.assign(J * T, 0.0);
  by_source.assign(J * S, SourceExposure{});
  constexpr std::size_t nb = kCertificationBands;
  band_at_pnltm.assign(J * nb, std::numeric_limits<double>::quiet_NaN());
  ParallelFor(J, 64, [&](const IndexRange& r) {
    std::vector<ExposureSample> history, source_history;
    std::vector<double> decay;  // the steps' decay factors, shared by the sources
    std::vector<double> scratch;
    std::vector<BandStep> band_steps;
    EpnlScratch epnl_scratch;
    for (std::size_t j = r.begin(); j != r.end(); ++j) {
      history.clear();
      band_steps.clear();
      for (const LegPlan& plan : plans) {
        for (std::size_t c = 0; c < plan.count[j]; ++c) {
          const std::size_t n = plan.first_n[j] + c;
          const std::size_t i = plan.Index(j, n);
          // Step n holds its mean square over [t_n - dt/2, t_n + dt/2),
          // cut to the window of arrivals from the leg.
          const Overlap o = StepOverlap(plan, j, n);
          history.push_back({o.end, o.length, plan.ms_a[i], plan.ms_z[i], plan.ripple_f[i], plan.ripple_s[i]});
          band_steps.push_back({o.end, o.length, plan.bands.data() + i * kCertificationBands, plan.noy_bound[i]});
        }
      }
      exposures[j] = ComputeExposure(history, scratch);
      if (with_broadband) {
        // With broadband: SEL_A of the harmonics alone, from the same steps.
        double energy = 0.0;  // Pa^2 s
        for (const LegPlan& plan : plans)
          for (std::size_t c = 0; c < plan.count[j] && !plan.ms_a_tonal.empty(); ++c) {
            const std::size_t n = plan.first_n[j] + c;
            energy += plan.ms_a_tonal[plan.Index(j, n)] * StepOverlap(plan, j, n).length;
          }
        exposures[j].sel_a_tonal_db = LevelFromMeanSquare(energy);
      }
      for (std::size_t t = 0; t < T; ++t) time_above[j * T + t] = TimeAbove(history, scratch, thresholds_ms[t]);
      // EPNL from the same steps' bands in 0.5 s records (the tone
      // correction from 50 Hz for a helicopter, 80 Hz for an aeroplane),
      // and the spectrum at PNLTM: its record's levels, as the band history
      // writes them.
      const HistoryEpnl epnl = EpnlOfBandSteps(band_steps, aircraft, epnl_scratch,
                                               std::span<double>(band_at_pnltm.data() + j * nb, nb));
      exposures[j].epnl_db = epnl.epnl_db;
      exposures[j].pnltm_db = epnl.pnltm_db;
      exposures[j].t_pnltm_s = epnl.t_pnltm_s;
      exposures[j].epnl_clipped = epnl.clipped;
      // Each source alone: the same steps and overlaps (their decay factors
      // once for all sources), its own mean squares.
      if (S > 0) DecayFactors(history, decay);
      for (std::size_t s = 0; s < S; ++s) {
        source_history.assign(history.begin(), history.end());
        std::size_t step = 0;
        for (const LegPlan& plan : plans) {
          for (std::size_t c = 0; c < plan.count[j]; ++c, ++step) {
            const SourceMeanSquares& m = plan.by_source[plan.Index(j, plan.first_n[j] + c) * S + s];
            ExposureSample& h = source_history[step];
            h.ms_a = m.a;
            h.ms_z = m.z;
            h.ripple_f = m.ripple_f;
            h.ripple_s = m.ripple_s;
          }
        }
        const Exposure e = ComputeExposure(source_history, decay, scratch);
        by_source[j * S + s] = {e.sel_a_db, e.sel_z_db, e.lasmax_db, e.lafmax_db};
      }
    }
  });
  for (std::size_t j = 0; j < J; ++j) {
    if (!std::isfinite(exposures[j].sel_a_db) || !std::isfinite(exposures[j].sel_z_db)) {
      const auto [who, where] = NameObserver(rc, set, plain, first + j);
      throw InputError(where + ": " + who + ": expected sound from the flight (the path passes it), found " +
                       "no exposure (unloaded rotors, or no emission from the path reaches it)");
    }
  }
  fs.exposure_s += SecondsSince(exposure_start);
  return exposures;
}

}  // namespace

std::vector<std::string> FlyoverSources(const Case& rc) {
  if (rc.rotors.size() < 2) return {};
  return SourceTags(rc);
}

const std::vector<Rotor>& LegRotors(const Case& rc, const FlightLeg& leg) {
  if (rc.flight && leg.stage < rc.flight->stages.size() && rc.flight->stages[leg.stage].state)
    return rc.flight->stages[leg.stage].state->rotors;
  return rc.rotors;
}

Case LegCase(const Case& rc, const FlightLeg& leg) {
  const std::vector<Rotor>& state = LegRotors(rc, leg);
  Case lc = rc;
  lc.rotors = state;
  lc.flight.reset();
  lc.observers.clear();
  lc.observer_sets.clear();
  const Rotor& first = state[0];
  const double chi0 = Heading(first);
  Rotor moved = first;
  moved.hub_velocity = leg.velocity;
  const double chi = Heading(moved);
  for (std::size_t h = 0; h < lc.rotors.size(); ++h) {
    Rotor& r = lc.rotors[h];
    // The offset from rotor 1 in rotor 1's flight-path axes (eq. 5 inverted:
    // x = dX cos chi + dY sin chi, y = dX sin chi - dY cos chi), then turned
    // to the leg's heading by eq. 5.
    const double dX = r.hub_position[0] - first.hub_position[0], dY = r.hub_position[1] - first.hub_position[1];
    const double dZ = r.hub_position[2] - first.hub_position[2];
    const double x = dX * std::cos(chi0) + dY * std::sin(chi0), y = dX * std::sin(chi0) - dY * std::cos(chi0);
    r.hub_position = {leg.start[0] + x * std::cos(chi) + y * std::sin(chi),
                      leg.start[1] + x * std::sin(chi) - y * std::cos(chi), leg.start[2] + dZ};
    r.hub_velocity = leg.velocity;
    r.psi0 += r.omega * leg.t_start;  // the blades turn on through the waypoints
  }
  return lc;
}

std::vector<double> WaypointTimes(const Flight& flight) {
  std::vector<double> times{0.0};
  for (const FlightLeg& leg : flight.Legs()) times.push_back(leg.t_end);
  return times;
}

std::string FlyoverSummary::BriefReport() const {
  char line[640];
  std::snprintf(line, sizeof line,
                "flyover: %zu observers in %zu set(s), %zu leg(s) (%zu leg-set pair(s) by one hub-relative map, %zu "
                "per observer), reception step %.4g..%.4g s, %zu hub-relative points (%.2f per observer), %d threads "
                "(%s kernels), evaluation %.3f s, exposure %.3f s, total %.3f s",
                observers, sets, legs, mapped_legs, direct_legs, min_time_step_s, max_time_step_s, hub_relative_points,
                observers > 0 ? static_cast<double>(hub_relative_points) / observers : 0.0, evaluation.threads,
                evaluation.simd_level.c_str(), evaluation.evaluation_s, exposure_s, total_s);
  const std::string report = std::string(line) + "; K = " + std::to_string(harmonics) + " harmonics, " +
                             harmonics_criterion;
  return evaluation.propagation.empty() ? report : report + "; " + evaluation.propagation;
}

void RunFlyover(const Case& rc, const RunOptions& options, std::span<ExposureSink* const> sinks,
                FlyoverSummary* summary, const RunControl& control, const FlyoverOptions& flyover) {
  ResolveTerms(rc, options);  // the options' errors (--terms broadband without a blade rotor) before any work
  if (flyover.settle_sel_a && options.mode == Mode::kExact) {
    RunFlyoverSettlingSelA(rc, options, sinks, summary, control, flyover);
    return;
  }
  RunFlyoverEvaluation(rc, options, sinks, summary, control, flyover, nullptr);
}

void CloseAndCommit(std::span<ExposureSink* const> sinks, std::span<HistorySink* const> histories,
                    const ConvergenceSummary& convergence) {
  std::vector<ExposureSink*> closed, whole;
  for (ExposureSink* sink : sinks) (sink->Close(convergence) ? closed : whole).push_back(sink);
  std::vector<HistorySink*> closed_histories, whole_histories;
  for (HistorySink* sink : histories) (sink->Close() ? closed_histories : whole_histories).push_back(sink);
  for (ExposureSink* sink : whole) sink->Finish(convergence);
  for (HistorySink* sink : whole_histories) sink->Finish();
  for (ExposureSink* sink : closed) sink->Finish(convergence);
  for (HistorySink* sink : closed_histories) sink->Finish();
}

void RunFlyoverEvaluation(const Case& rc, const RunOptions& options, std::span<ExposureSink* const> sinks,
                          FlyoverSummary* summary, const RunControl& control, const FlyoverOptions& flyover,
                          SelAHalves* check) {
  const auto start = std::chrono::steady_clock::now();
  if (!rc.flight) throw std::logic_error("RunFlyover: the case has no [flight]");
  RequireLoads(rc, "RunFlyover");
  const Flight& flight = *rc.flight;
  const std::vector<FlightLeg> legs = flight.Legs();
  const ThreadScope threads(options.threads);
  FlyoverSummary fs;
  fs.legs = legs.size();
  fs.min_time_step_s = std::numeric_limits<double>::infinity();
  const std::vector<ObserverSet> sets = RunSets(rc);
  fs.sets = sets.size();
  if (!flyover.history.empty()) {
    std::size_t total = 0;
    for (const ObserverSet& set : sets) total += set.size();
    CheckHistoryObservers(flyover.history.observers, total, "--observer");
  }
  ConvergenceSummary convergence;
  std::size_t run_first = 0, done = 0, total_observers = 0;
  for (const ObserverSet& set : sets) total_observers += set.size();
  // The default chunk holds a quarter of kFlyoverChunkPoints: each point
  // also keeps its 24 certification bands (96 bytes), so memory stays that
  // of the mean squares and peaks alone before the bands.
  const std::size_t chunk_points = flyover.chunk_points > 0 ? flyover.chunk_points : kFlyoverChunkPoints / 4;
  std::vector<double> thresholds_ms, time_above;  // Pa^2; s, per observer and threshold
  // The breakdown (none: one rotor, or not asked for).
  const std::vector<std::string> sources = flyover.breakdown ? FlyoverSources(rc) : std::vector<std::string>{};
  std::vector<SourceExposure> source_exposures;
  std::vector<double> band_at_pnltm;              // dB, per observer and certification band
  for (double t : flyover.time_above_db) thresholds_ms.push_back(MeanSquareFromLevel(t));
  // Broadband self-noise: each leg's tables once, read by every set and chunk.
  std::vector<std::unique_ptr<LegBroadband>> broadband;
  {
    const auto broadband_start = std::chrono::steady_clock::now();
    const double half_period = 0.5 / rc.rotors[0].BladePassageFrequencyHz();  // as Frame's
    for (const FlightLeg& leg : legs)
      broadband.push_back(
          PrepareLegBroadband(rc, options, LegCase(rc, leg), leg, half_period, sets, flyover.broadband_direct));
    fs.evaluation.evaluation_s += SecondsSince(broadband_start);
  }
  for (std::size_t index = 0; index < sets.size(); ++index) {
    const ObserverSet& set = sets[index];
    const bool plain = IsPlainSet(rc, index);
    const std::size_t J = set.size();
    fs.observers += J;

    // Every leg's step and map over the whole set, then the set in chunks
    // of whole rows: each chunk's hub-relative points, their evaluation,
    // the exposures of its observers, handed to the sinks as one block.
    std::vector<LegPlan> frames;
    for (std::size_t l = 0; l < legs.size(); ++l) {
      LegPlan frame = Frame(rc, set, legs[l], l + 1 == legs.size(), flyover, true);
      if (flyover.per_observer && frame.mapped) {
        // The map's steps, evaluated per observer: the map's check.
        FlyoverOptions same_steps = flyover;
        same_steps.max_time_step_s = frame.dt;
        frame = Frame(rc, set, legs[l], l + 1 == legs.size(), same_steps, false);
      }
      (frame.mapped ? fs.mapped_legs : fs.direct_legs) += 1;
      fs.min_time_step_s = std::min(fs.min_time_step_s, frame.dt);
      fs.max_time_step_s = std::max(fs.max_time_step_s, frame.dt);
      frames.push_back(std::move(frame));
    }
    // A chunk keeps the map rows along Y its predecessor shares with it,
    // except where histories are asked for in the set (their harmonics are
    // captured as the points are evaluated): there each chunk evaluates its
    // whole band.
    const bool keep_rows = HistoryObservers(flyover.history, run_first, J).empty();
    const std::size_t step = ChunkStep(set, frames, chunk_points);
    std::vector<LegPlan> plans;
    for (std::size_t first = 0; first < J; first += step) {
      const std::size_t chunk = std::min(step, J - first);
      std::vector<Vec3> positions(chunk);
      for (std::size_t j = 0; j < chunk; ++j) positions[j] = set.Position(first + j);
      std::vector<LegPlan> previous = std::move(plans);
      plans.clear();
      const auto history_observers = HistoryObservers(flyover.history, run_first + first, chunk);
      for (std::size_t l = 0; l < legs.size(); ++l) {
        const LegPlan* before = keep_rows && !previous.empty() ? &previous[l] : nullptr;
        LegPlan plan = ChunkPlan(rc, set, frames[l], positions, first, before);
        EvaluatePlan(rc, options, control, legs, l, set, history_observers, sources, plan, fs, convergence,
                     check != nullptr, broadband[l].get());
        if (before != nullptr) KeepPoints(plan, *before);
        plans.push_back(std::move(plan));
      }
      previous.clear();
      const std::vector<Exposure> exposures =
          ChunkExposures(rc, set, plain, options.aircraft, first, plans, thresholds_ms, time_above, sources.size(),
                         source_exposures, band_at_pnltm, fs);
      if (check != nullptr) {
        // SEL_A of the first K / 2 harmonics: the same steps and overlaps.
        for (std::size_t j = 0; j < chunk; ++j) {
          double energy = 0.0;  // Pa^2 s
          for (const LegPlan& plan : plans)
            for (std::size_t c = 0; c < plan.count[j]; ++c) {
              const std::size_t n = plan.first_n[j] + c;
              energy += plan.ms_a_half[plan.Index(j, n)] * StepOverlap(plan, j, n).length;
            }
          check->half_db.push_back(LevelFromMeanSquare(energy));
          check->full_db.push_back(exposures[j].sel_a_db);
        }
      }
      WriteHistories(rc, plans, history_observers, positions, exposures, flyover.history);
      for (ExposureSink* sink : sinks) {
        if (first == 0) sink->BeginSet(set, plain);
        sink->WriteBlock(ExposureBlock{set, plain, first, run_first, positions, exposures, time_above, sources,
                                       source_exposures, band_at_pnltm});
      }
      done += chunk;
      if (control.progress) control.progress(done, total_observers);
    }
    run_first += J;
  }
  fs.evaluation.convergence = convergence;
  fs.evaluation.observers = fs.hub_relative_points;
  fs.evaluation.sets = fs.sets;
  fs.evaluation.rotors = rc.rotors.size();
  CloseAndCommit(sinks, flyover.history.sinks, convergence);
  fs.total_s = SecondsSince(start);
  if (summary != nullptr) *summary = fs;
}

}  // namespace heron
