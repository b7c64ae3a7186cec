// Phase II driver: the sound of every rotor at every observer, in parallel.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "heron/rotor_case.hpp"

namespace heron {

enum class Mode { kExact, kHeron1 };
const char* ToString(Mode mode);
bool FromString(const std::string& text, Mode& mode);

struct RunOptions {
  Mode mode = Mode::kExact;
  bool as_printed = false;   // heron1 only: emulate the two 1969 defects
  int harmonics = 10;        // exact mode: blade-passage harmonics reported
  int threads = 0;           // 0: all cores
  int samples = 0;           // exact mode: source-time samples per revolution, 0 = automatic
};

// Harmonics of one rotor (or one coherent group of rotors) at all observers.
// Arrays are observer-major: index [j * num_harmonics + (k - 1)].
struct RotorSpectra {
  std::string label;               // "1", "2", or "1+3" for a group
  std::vector<int> members;        // 0-based rotor indices
  double blade_passage_hz = 0.0;   // B Omega / 2 pi
  int num_harmonics = 0;
  std::vector<double> frequency_hz;  // Doppler-shifted, heard by a fixed observer
  std::vector<double> p_cos_pa;      // C_k, Pa (signed)
  std::vector<double> p_sin_pa;      // S_k, Pa (signed)
  std::vector<double> retarded_hub;  // [j * 3 + i], m; of the first member
  std::vector<double> hub_mach;      // M0 toward the observer, per observer

  double Amplitude(int j, int k) const;  // hypot(C, S), Pa (peak)
  double SplDb(int j, int k) const;      // dB re 20 uPa, rms
};

struct ConvergenceSummary {
  std::string criterion;  // one line, printed per run
  int samples_min = 0;    // exact: source samples per revolution used (min, max)
  int samples_max = 0;
  double max_change_db = 0.0;  // largest level change between the two finest estimates
};

struct Footprint {
  Mode mode = Mode::kExact;
  bool as_printed = false;
  std::vector<RotorSpectra> rotors;  // one per rotor, input order
  std::vector<RotorSpectra> groups;  // coherent combinations of >= 2 rotors
  ConvergenceSummary convergence;
  int threads = 1;
  double wall_seconds = 0.0;
};

// Phase I of a case: every rotor's source tables or 1969 coefficients,
// computed once and shared read-only by every Phase II worker and block.
struct PhaseOne;
std::shared_ptr<const PhaseOne> ComputePhaseOne(const RotorCase& rotor_case, const RunOptions& options);

// Limits oneTBB to `threads` workers (0: all cores) while it lives.
// Streamed runs (heron run, sweep, MPI) evaluate and write a set block by
// block: whole grid rows, at most kBlockObservers observers, so memory stays
// bounded. The values do not depend on the blocking.
constexpr std::size_t kBlockObservers = 1 << 15;
std::size_t BlockStep(const ObserverSet& set);

// Observer i of a set as error messages name it: {who, where}. `plain`: the
// set is the case's own observer list (named "observer N", at its card or
// key), else "observer set NAME point N at (x, y, z) m".
std::pair<std::string, std::string> NameObserver(const RotorCase& rc, const ObserverSet& set,
                                                 bool plain, std::size_t i);

// For executables, once at start-up: freed memory stays in the process
// (glibc: no mmap below 32 MiB, no trimming) so that the next block of a
// streamed run, or the next benchmark iteration, reuses pages already
// mapped. A first touch costs about 15 us per 4 KiB page on the virtual
// machines measured (3.4 MB: 13 ms), is serial where the memory is zeroed,
// and would otherwise recur for every block.
void RetainFreedMemory();

class ThreadScope {
 public:
  explicit ThreadScope(int threads);
  int threads() const { return threads_; }

 private:
  std::shared_ptr<void> limit_;
  int threads_ = 1;
};

// For messages about observer j of a block: its name ("observer 12",
// "ground point 1234 at (...)") and where it was defined.
using ObserverNamer = std::function<std::pair<std::string, std::string>(std::size_t)>;

// Phase II over one block of observers (positions in m, fixed axes): the
// Footprint's per-observer arrays index the block. Throws InputError when an
// observer is outside the model, naming it with `name_of`.
Footprint EvaluateObservers(const RotorCase& rotor_case, const PhaseOne& phase_one,
                            std::span<const Vec3> positions, const ObserverNamer& name_of);

// The convergence line of a run, and the merge of blocks' summaries.
std::string DescribeConvergence(Mode mode, const ConvergenceSummary& summary);
void MergeConvergence(ConvergenceSummary& total, const ConvergenceSummary& block, Mode mode);

// Runs Phase I once and Phase II over all observers of rotor_case.observers. Throws InputError when
// the case is outside the model (observer too near a source, source Mach
// number toward an observer >= 0.95, emission time not found).
Footprint EvaluateFootprint(const RotorCase& rotor_case, const RunOptions& options);

// SPL of a peak harmonic amplitude: 20 log10(P / sqrt(2) / 20 uPa).
double SplFromAmplitude(double amplitude_pa);

}  // namespace heron
