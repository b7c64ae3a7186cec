#include "heron/footprint.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "heron/acoustics.hpp"
#include "heron/coefficients.hpp"
#include "heron/error.hpp"
#include "heron/kinematics.hpp"
#include "heron/source_table.hpp"
#include "heron/tsan_sync.hpp"
#include "heron/units.hpp"

namespace heron {

const char* ToString(Mode mode) { return mode == Mode::kExact ? "exact" : "heron1"; }

bool FromString(const std::string& text, Mode& mode) {
  if (text == "exact") { mode = Mode::kExact; return true; }
  if (text == "heron1") { mode = Mode::kHeron1; return true; }
  return false;
}

double SplFromAmplitude(double amplitude_pa) {
  return 20.0 * std::log10(amplitude_pa / std::sqrt(2.0) / kReferencePressurePa);
}

double RotorSpectra::Amplitude(int j, int k) const {
  const std::size_t i = static_cast<std::size_t>(j) * num_harmonics + (k - 1);
  return std::hypot(p_cos_pa[i], p_sin_pa[i]);
}

double RotorSpectra::SplDb(int j, int k) const { return SplFromAmplitude(Amplitude(j, k)); }

namespace {

// Convergence of exact mode: a reported level may move by at most this much
// when the number of samples is halved, for every harmonic within
// kLevelWindowDb of the strongest one at that observer (far weaker harmonics
// carry no weight in any level people use, and their relative error is
// limited by rounding, not by the quadrature).
constexpr double kConvergenceDb = 0.001;
constexpr double kLevelWindowDb = 60.0;
constexpr int kRefinements = 4;  // the table holds 2^4 times the first estimate's samples
constexpr int kMaxRetardedNodes = 4096;
constexpr int kScanSamples = 512;  // per revolution, for the limit scan of heron1 mode

// The largest level change between two estimates of the same harmonics.
double LevelChange(const double* C, const double* S, const double* C2, const double* S2, int K) {
  double lmax = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < K; ++k) lmax = std::max(lmax, SplFromAmplitude(std::hypot(C[k], S[k])));
  double change = 0.0;
  for (int k = 0; k < K; ++k) {
    const double l1 = SplFromAmplitude(std::hypot(C[k], S[k]));
    if (l1 < lmax - kLevelWindowDb) continue;
    const double l2 = SplFromAmplitude(std::hypot(C2[k], S2[k]));
    change = std::max(change, std::abs(l1 - l2));
  }
  return change;
}

int NextPowerOfTwo(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

// Everything Phase I prepares for one rotor; immutable during Phase II.
struct RotorPhaseOne {
  bool periodic = true;
  int num_harmonics = 0;
  std::vector<StationModel> stations;  // exact model
  std::vector<SourceTable> levels;     // exact, periodic rotors: samples doubling level by level
  Heron1Coefficients coefficients;     // heron1 mode
  // heron1 mode samples the sources too sparsely (M / B times per period) to
  // see every close approach or Mach number peak; a table of the exact model
  // is scanned instead where a bound says the limits may be reached.
  SourceTable scan_table;
  double max_speed = 0.0;   // m/s, over the scan table
  double max_extent = 0.0;  // largest source distance from the hub, m
};

// Whether any source may come within 0.5 R of the observer or reach
// M_r = 0.95 toward it: bounds by the largest source speed and extent.
bool NeedsLimitScan(const Rotor& rotor, const RotorPhaseOne& p1, const Vec3& x0, double c0) {
  if (p1.max_speed >= 0.95 * c0) return true;
  const double* V = rotor.hub_velocity.data();
  const double speed = std::sqrt(V[0] * V[0] + V[1] * V[1] + V[2] * V[2]);
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) d2 += (x0[i] - rotor.hub_position[i]) * (x0[i] - rotor.hub_position[i]);
  const double d = std::sqrt(d2);
  const double T = 2.0 * kPi / (rotor.omega * rotor.num_blades);
  // The observer-hub offset changes by at most V (T + u) over the window.
  const double u_max = (d + p1.max_extent + speed * T) / (c0 - speed);
  return d - p1.max_extent - speed * (T + u_max) < 0.5 * rotor.radius;
}

// Observers per Phase II task; HERON_GRAIN overrides it (for measuring).
std::size_t GrainSize() {
  static const std::size_t grain = [] {
    const char* text = std::getenv("HERON_GRAIN");
    const long value = text ? std::atol(text) : 0;
    return value > 0 ? static_cast<std::size_t>(value) : std::size_t{8};
  }();
  return grain;
}

struct ObserverOutcome {
  KernelDiagnostics diagnostics;
  double change_db = 0.0;
  int samples = 0;
};

std::string FormatDouble(double v, const char* format = "%.4g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

// Turns the first kernel diagnostic (lowest observer, then rotor) into an
// input error: the case asks for something outside the model.
void CheckDiagnostics(const RotorCase& rc, const std::vector<ObserverOutcome>& outcomes,
                      std::size_t J, const ObserverNamer& name_of) {
  const int H = static_cast<int>(rc.rotors.size());
  for (std::size_t j = 0; j < J; ++j) {
    for (int h = 0; h < H; ++h) {
      const KernelDiagnostics& d = outcomes[j * H + h].diagnostics;
      const Rotor& rotor = rc.rotors[h];
      // Names are built only for an observer that fails (building them for
      // every one cost 7,000 instructions each, serially: measured).
      if (!d.emission_failed && !(d.min_distance < 0.5 * rotor.radius) && !(d.min_doppler <= 0.05) &&
          !d.non_finite) {
        continue;
      }
      const auto [name, where] = name_of(j);
      const std::string who = name + ", rotor " + std::to_string(h + 1);
      if (d.emission_failed) {
        ThrowInputError(where, who + ", station " + std::to_string(d.emission_failed_station + 1),
                        "an emission time (retarded-time iteration converging)", "no convergence");
      }
      if (d.min_distance < 0.5 * rotor.radius) {
        ThrowInputError(where, who + ", station " + std::to_string(d.min_distance_station + 1),
                        "an observer at least 0.5 R = " + FormatDouble(0.5 * rotor.radius) +
                            " m from every blade station (compact sources)",
                        "a distance of " + FormatDouble(d.min_distance) + " m");
      }
      if (d.min_doppler <= 0.05) {
        ThrowInputError(where, who + ", station " + std::to_string(d.min_doppler_station + 1),
                        "a source Mach number toward the observer below 0.95 (the compact "
                        "formulation fails as it approaches 1)",
                        "M_r = " + FormatDouble(1.0 - d.min_doppler));
      }
      if (d.non_finite) {
        ThrowInputError(where, who, "finite pressure harmonics", "a non-finite value");
      }
    }
  }
}

RotorSpectra MakeSpectra(const Rotor& rotor, int h, int K, std::size_t J) {
  RotorSpectra s;
  s.label = std::to_string(h + 1);
  s.members = {h};
  s.blade_passage_hz = rotor.BladePassageFrequencyHz();
  s.num_harmonics = K;
  s.frequency_hz.assign(J * K, 0.0);
  s.p_cos_pa.assign(J * K, 0.0);
  s.p_sin_pa.assign(J * K, 0.0);
  s.retarded_hub.assign(J * 3, 0.0);
  s.hub_mach.assign(J, 0.0);
  return s;
}

// Rotors with one blade-passage frequency (relative 1e-9) add coherently: their
// observer-time windows coincide, so C and S add.
std::vector<RotorSpectra> CombineGroups(const RotorCase& rc, const std::vector<RotorSpectra>& rotors,
                                        std::size_t J) {
  std::vector<RotorSpectra> groups;
  const int H = static_cast<int>(rotors.size());
  std::vector<bool> taken(H, false);
  for (int h = 0; h < H; ++h) {
    if (taken[h]) continue;
    std::vector<int> members = {h};
    for (int g = h + 1; g < H; ++g) {
      const double a = rotors[h].blade_passage_hz, b = rotors[g].blade_passage_hz;
      if (!taken[g] && std::abs(a - b) <= 1e-9 * std::max(a, b)) members.push_back(g);
    }
    if (members.size() < 2) continue;
    int K = rotors[h].num_harmonics;
    for (int g : members) { taken[g] = true; K = std::min(K, rotors[g].num_harmonics); }
    RotorSpectra sum = MakeSpectra(rc.rotors[h], h, K, J);
    sum.members = members;
    sum.label.clear();
    for (int g : members) {
      if (!sum.label.empty()) sum.label += '+';
      sum.label += std::to_string(g + 1);
    }
    const RotorSpectra& first = rotors[h];
    for (std::size_t j = 0; j < J; ++j) {
      for (int k = 0; k < K; ++k) {
        double c = 0.0, s = 0.0;
        for (int g : members) {
          c += rotors[g].p_cos_pa[j * rotors[g].num_harmonics + k];
          s += rotors[g].p_sin_pa[j * rotors[g].num_harmonics + k];
        }
        sum.p_cos_pa[j * K + k] = c;
        sum.p_sin_pa[j * K + k] = s;
        sum.frequency_hz[j * K + k] = first.frequency_hz[j * first.num_harmonics + k];
      }
      for (int i = 0; i < 3; ++i) sum.retarded_hub[j * 3 + i] = first.retarded_hub[j * 3 + i];
      sum.hub_mach[j] = first.hub_mach[j];
    }
    groups.push_back(std::move(sum));
  }
  return groups;
}

}  // namespace

struct PhaseOne {
  RunOptions options;
  Geometry geometry = Geometry::kCorrect;
  std::vector<RotorPhaseOne> rotors;
};

std::shared_ptr<const PhaseOne> ComputePhaseOne(const RotorCase& rc, const RunOptions& options) {
  if (options.harmonics < 1) throw std::invalid_argument("harmonics must be >= 1");
  if (options.as_printed && options.mode != Mode::kHeron1) {
    throw std::invalid_argument("--as-printed applies to --mode heron1 only");
  }
  if (options.samples != 0 && (options.samples < 16 || options.samples % 8 != 0)) {
    throw std::invalid_argument("--samples must be a multiple of 8, at least 16");
  }
  if (options.mode == Mode::kHeron1) ValidateForHeron1(rc);
  auto phase_one = std::make_shared<PhaseOne>();
  phase_one->options = options;
  phase_one->geometry = options.as_printed ? Geometry::kAsPrinted1969 : Geometry::kCorrect;
  const Geometry geometry = phase_one->geometry;
  const int H = static_cast<int>(rc.rotors.size());
  phase_one->rotors.resize(H);
  for (int h = 0; h < H; ++h) {
    const Rotor& rotor = rc.rotors[h];
    RotorPhaseOne& p1 = phase_one->rotors[h];
    p1.periodic = IsPeriodic(rotor);
    if (options.mode == Mode::kHeron1) {
      p1.coefficients = ComputeHeron1Coefficients(rotor, geometry);
      p1.num_harmonics = Heron1HarmonicCount(rotor.heron1.M, rotor.num_blades);
      p1.scan_table = BuildSourceTable(rotor, kScanSamples, Geometry::kCorrect);
      const SourceTable& t = p1.scan_table;
      for (std::size_t i = 0; i < t.vx.size(); ++i) {
        p1.max_speed = std::max(p1.max_speed, std::sqrt(t.vx[i] * t.vx[i] + t.vy[i] * t.vy[i] + t.vz[i] * t.vz[i]));
        p1.max_extent = std::max(p1.max_extent, std::sqrt(t.yx[i] * t.yx[i] + t.yy[i] * t.yy[i] + t.yz[i] * t.yz[i]));
      }
      continue;
    }
    p1.num_harmonics = options.harmonics;
    p1.stations = BuildStationModels(rotor);
    if (!p1.periodic) continue;
    if (options.samples > 0) {
      p1.levels.push_back(BuildSourceTable(rotor, options.samples, geometry));
    } else {
      // First estimate: four samples per period of the highest harmonic in the
      // integrand (K B from the phase, plus the input harmonics), doubled until
      // converged. The coarser levels are subsets of the finest.
      const int bandwidth = options.harmonics * rotor.num_blades + HighestInputHarmonic(rotor) + 8;
      const int first = std::max(64, NextPowerOfTwo(4 * bandwidth));
      SourceTable finest = BuildSourceTable(rotor, first << kRefinements, geometry);
      for (int level = 0; level < kRefinements; ++level) {
        p1.levels.push_back(Subsample(finest, 1 << (kRefinements - level)));
      }
      p1.levels.push_back(std::move(finest));
    }
  }
  return phase_one;
}

std::size_t BlockStep(const ObserverSet& set) {
  if (set.kind != ObserverSetKind::kGrid) return kBlockObservers;
  return std::max<std::size_t>(1, kBlockObservers / set.x.size()) * set.x.size();
}

std::pair<std::string, std::string> NameObserver(const RotorCase& rc, const ObserverSet& set,
                                                 bool plain, std::size_t i) {
  if (plain) {
    const std::string& origin = rc.observers[i].origin;
    return {"observer " + std::to_string(i + 1), origin.empty() ? rc.source_name : origin};
  }
  const Vec3 p = set.Position(i);
  char text[160];
  std::snprintf(text, sizeof text, "observer set %s point %zu at (%.6g, %.6g, %.6g) m",
                set.name.c_str(), i + 1, p[0], p[1], p[2]);
  return {text, set.origin};
}

void RetainFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest allowed value
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

ThreadScope::ThreadScope(int threads) {
  if (threads > 0) {
    limit_ = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                   threads);
  }
  threads_ = threads > 0 ? threads : tbb::info::default_concurrency();
}

Footprint EvaluateObservers(const RotorCase& rc, const PhaseOne& phase_one,
                            std::span<const Vec3> positions, const ObserverNamer& name_of) {
  const RunOptions& options = phase_one.options;
  const Geometry geometry = phase_one.geometry;
  const auto start = std::chrono::steady_clock::now();
  const int H = static_cast<int>(rc.rotors.size());
  const std::size_t J = positions.size();

  Footprint fp;
  fp.mode = options.mode;
  fp.as_printed = options.as_printed;
  for (int h = 0; h < H; ++h)
    fp.rotors.push_back(MakeSpectra(rc.rotors[h], h, phase_one.rotors[h].num_harmonics, J));
  std::vector<ObserverOutcome> outcomes(J * H);

  // Phase II: each observer is computed by one task from read-only Phase I
  // data into its own slots, so results do not depend on the thread count.
  // Scratch is per worker (allocated once per thread, not per range), and a
  // kernel's diagnostics go to a local copy, stored once per observer.
  int kmax = 1, hist = 1;
  for (int h = 0; h < H; ++h) {
    kmax = std::max(kmax, phase_one.rotors[h].num_harmonics);
    hist = std::max(hist, rc.rotors[h].heron1.M);
  }
  struct Scratch {
    std::vector<double> C, S, C2, S2, history, scratch, nodes, weights;
  };
  tbb::enumerable_thread_specific<Scratch> scratches([&] {
    Scratch w;
    w.C.resize(kmax); w.S.resize(kmax); w.C2.resize(kmax); w.S2.resize(kmax);
    w.history.resize(hist);
    w.scratch.resize(SourceTimeScratchSize(kmax));
    return w;
  });
  auto evaluate = [&](const tbb::blocked_range<std::size_t>& range) {
    Scratch& w = scratches.local();
    std::vector<double>& C = w.C;
    std::vector<double>& S = w.S;
    std::vector<double>& C2 = w.C2;
    std::vector<double>& S2 = w.S2;
    std::vector<double>& history = w.history;
    std::vector<double>& scratch = w.scratch;
    std::vector<double>& nodes = w.nodes;
    std::vector<double>& weights = w.weights;
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      const Vec3& x0 = positions[j];
      for (int h = 0; h < H; ++h) {
        const Rotor& rotor = rc.rotors[h];
        const RotorPhaseOne& p1 = phase_one.rotors[h];
        ObserverOutcome out;
        const int K = p1.num_harmonics;
        if (options.mode == Mode::kHeron1) {
          Heron1Spectrum(rotor, p1.coefficients, rc.c0, x0, history, C.data(), S.data(), out.diagnostics);
          if (NeedsLimitScan(rotor, p1, x0, rc.c0)) {
            SourceTimeSpectrum(rotor, p1.scan_table, rc.c0, x0, 0, nullptr, nullptr, nullptr, nullptr,
                               scratch, out.diagnostics);
          }
          out.samples = rotor.heron1.M / rotor.num_blades;
        } else if (p1.periodic) {
          for (const SourceTable& table : p1.levels) {
            out.diagnostics = KernelDiagnostics{};
            SourceTimeSpectrum(rotor, table, rc.c0, x0, K, C.data(), S.data(), C2.data(), S2.data(),
                               scratch, out.diagnostics);
            out.change_db = LevelChange(C.data(), S.data(), C2.data(), S2.data(), K);
            out.samples = table.num_samples;
            if (out.change_db <= kConvergenceDb) break;
          }
        } else {
          // Pitch or roll rates: the history is not periodic; Gauss-Legendre in
          // observer time, doubled until converged.
          const double T = 2.0 * kPi / (rotor.omega * rotor.num_blades);
          const int first = options.samples > 0 ? options.samples : 64;
          const int last = options.samples > 0 ? options.samples : kMaxRetardedNodes;
          for (int count = first;; count *= 2) {
            std::copy(C.begin(), C.begin() + K, C2.begin());
            std::copy(S.begin(), S.begin() + K, S2.begin());
            out.diagnostics = KernelDiagnostics{};
            GaussLegendreNodes(T, count, nodes, weights);
            RetardedTimeSpectrum(rotor, p1.stations, geometry, rc.c0, x0, nodes, weights, K,
                                 C.data(), S.data(), out.diagnostics);
            out.samples = count;
            if (count == first) {
              out.change_db = std::numeric_limits<double>::infinity();
              if (count >= last) break;
              continue;
            }
            out.change_db = LevelChange(C.data(), S.data(), C2.data(), S2.data(), K);
            if (out.change_db <= kConvergenceDb || count >= last) break;
          }
        }
        const HubRetardation hub = RetardHub(rotor, x0, rc.c0);
        const double m0 = options.as_printed ? hub.mach_1969 : hub.mach;
        RotorSpectra& spec = fp.rotors[h];
        for (int k = 0; k < K; ++k) {
          spec.p_cos_pa[j * K + k] = C[k];
          spec.p_sin_pa[j * K + k] = S[k];
          spec.frequency_hz[j * K + k] = (k + 1) * spec.blade_passage_hz / (1.0 - m0);
        }
        for (int i = 0; i < 3; ++i) spec.retarded_hub[j * 3 + i] = hub.retarded_hub[i];
        spec.hub_mach[j] = m0;
        outcomes[j * H + h] = out;
      }
    }
  };
  // An arena of the requested size, so that N threads really run even beyond
  // the core count (ThreadScope lifts TBB's worker limit to match).
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  // Grain: observers per task (BENCHMARKS.md, "grain"); a task of heron1 mode
  // is then about 0.5 ms, of exact mode more, and the tail stays short.
  const std::size_t grain = GrainSize();
  const char token = 0;
  TsanRelease(&token);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, J, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        TsanAcquire(&token);
                        evaluate(r);
                        TsanRelease(&token);
                      });
  });
  TsanAcquire(&token);
  CheckDiagnostics(rc, outcomes, J, name_of);

  fp.groups = CombineGroups(rc, fp.rotors, J);

  ConvergenceSummary& cs = fp.convergence;
  cs.samples_min = std::numeric_limits<int>::max();
  for (const ObserverOutcome& o : outcomes) {
    cs.samples_min = std::min(cs.samples_min, o.samples);
    cs.samples_max = std::max(cs.samples_max, o.samples);
    if (std::isfinite(o.change_db)) cs.max_change_db = std::max(cs.max_change_db, o.change_db);
  }
  if (outcomes.empty()) cs.samples_min = 0;
  if (options.mode == Mode::kHeron1) cs.max_change_db = 0.0;
  cs.criterion = DescribeConvergence(options.mode, cs);
  fp.threads = arena.max_concurrency();
  fp.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return fp;
}

void MergeConvergence(ConvergenceSummary& total, const ConvergenceSummary& block, Mode mode) {
  if (block.samples_max == 0) return;
  if (total.samples_max == 0) {
    total = block;
  } else {
    total.samples_min = std::min(total.samples_min, block.samples_min);
    total.samples_max = std::max(total.samples_max, block.samples_max);
    total.max_change_db = std::max(total.max_change_db, block.max_change_db);
  }
  total.criterion = DescribeConvergence(mode, total);
}

std::string DescribeConvergence(Mode mode, const ConvergenceSummary& cs) {
  const std::string range = std::to_string(cs.samples_min) + ".." + std::to_string(cs.samples_max);
  if (mode == Mode::kHeron1) {
    return "heron1: 1969 discretisation, M/B samples per period (" + range +
           "), retarded time to 1e-5 s";
  }
  std::string text = "exact: " + range +
                     " samples per revolution (or observer-time nodes for rotors with pitch/roll "
                     "rates); largest level change on halving them " +
                     FormatDouble(cs.max_change_db, "%.2e") + " dB (criterion " +
                     FormatDouble(kConvergenceDb, "%g") + " dB for harmonics within " +
                     FormatDouble(kLevelWindowDb, "%g") + " dB of the strongest)";
  if (cs.max_change_db > kConvergenceDb) text += " NOT CONVERGED";
  return text;
}

Footprint EvaluateFootprint(const RotorCase& rc, const RunOptions& options) {
  const ThreadScope threads(options.threads);
  const auto phase_one = ComputePhaseOne(rc, options);
  std::vector<Vec3> positions;
  for (const Observer& o : rc.observers) positions.push_back(o.position);
  return EvaluateObservers(rc, *phase_one, positions, [&](std::size_t j) {
    return std::make_pair("observer " + std::to_string(j + 1),
                          rc.observers[j].origin.empty() ? rc.source_name : rc.observers[j].origin);
  });
}

}  // namespace heron
