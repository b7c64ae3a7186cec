// Distributed `heron run`: see include/heron/mpi_run.hpp for the design.

#include "heron/mpi_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "heron/config_reader.hpp"
#include "heron/error.hpp"
#include "heron/footprint.hpp"
#include "heron/rotor_case.hpp"
#include "heron/writers.hpp"

namespace heron::mpi {
namespace {

MPI_Comm g_writer_comm = MPI_COMM_NULL;

// The serial `heron run`'s largest block (src/main.cpp): memory per rank
// stays bounded.
constexpr std::size_t kBlockObservers = 1 << 15;
constexpr std::size_t kBlocksPerRank = 4;

double Now() { return MPI_Wtime(); }

// A failure inside a collective HDF5 call sequence cannot be agreed on (the
// other ranks may be blocked in the same call): end the job. MPI_Abort makes
// mpirun send SIGTERM to every rank, whose handler removes the temporary
// output file (src/output_file.cpp).
[[noreturn]] void AbortJob(int rank, const std::string& what) {
  std::fprintf(stderr, "heron: error (rank %d, during a collective write; aborting the job): %s\n", rank,
               what.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

template <typename F>
void Collective(int rank, F&& f) {
  const Failure failure = CaptureFailure(std::forward<F>(f));
  if (failure.code != 0) AbortJob(rank, failure.message);
}

// The writer communicator for the life of a scope.
class WriterScope {
 public:
  explicit WriterScope(MPI_Comm comm) { SetWriterCommunicator(comm); }
  ~WriterScope() { SetWriterCommunicator(MPI_COMM_NULL); }
};

}  // namespace

Session::Session(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void SetWriterCommunicator(MPI_Comm comm) { g_writer_comm = comm; }
MPI_Comm WriterCommunicator() { return g_writer_comm; }

Failure Agree(MPI_Comm comm, const Failure& mine) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int candidate = mine.code != 0 ? rank : size, first = size;
  MPI_Allreduce(&candidate, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return {};
  Failure agreed = rank == first ? mine : Failure{};
  MPI_Bcast(&agreed.code, 1, MPI_INT, first, comm);
  int length = static_cast<int>(agreed.message.size());
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  agreed.message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(agreed.message.data(), length, MPI_CHAR, first, comm);
  return agreed;
}

int RunDistributed(const RunRequest& request) {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const double start = Now();
  // Prints an agreed failure once and returns its status.
  auto fail = [&](const Failure& f) {
    if (rank == 0) std::cerr << "heron: error: " << f.message << "\n";
    return f.code;
  };

  RunRequest req = request;
  const bool default_output = req.hdf5_path.empty() && req.csv_path.empty() && !req.report;
  if (default_output) req.hdf5_path = std::filesystem::path(req.case_path).stem().string() + ".h5";

  // Every rank reads, validates and runs Phase I (deterministic: no
  // communication needed); all fail alike on a bad case, rank 0 reports.
  std::unique_ptr<RotorCase> rotor_case;
  std::shared_ptr<const PhaseOne> phase_one;
  std::unique_ptr<ThreadScope> threads;
  std::vector<ObserverSet> sets;
  double phase_one_s = 0.0;
  Failure failure = CaptureFailure([&] {
    if (!req.csv_path.empty() || req.report) {
      throw InputError("--csv and --report are not available with " + std::to_string(ranks) +
                       " MPI ranks (only the HDF5 output is written collectively); run them with "
                       "one process, or convert the HDF5 file");
    }
    rotor_case = std::make_unique<RotorCase>(ReadCase(req.case_path));
    threads = std::make_unique<ThreadScope>(req.options.threads);
    const double t0 = Now();
    phase_one = ComputePhaseOne(*rotor_case, req.options);
    phase_one_s = Now() - t0;
    if (!rotor_case->observers.empty()) sets.push_back(PointsSet(*rotor_case));
    for (const ObserverSet& set : rotor_case->observer_sets) sets.push_back(set);
  });
  if (const Failure f = Agree(comm, failure); f.code != 0) return fail(f);
  const RotorCase& rc = *rotor_case;
  const RunOptions& options = req.options;
  std::size_t total = 0;
  for (const auto& set : sets) total += set.size();

  const WriterScope scope(comm);
  std::unique_ptr<Hdf5FootprintWriter> hdf5;
  failure = CaptureFailure([&] {
    hdf5 = std::make_unique<Hdf5FootprintWriter>(req.hdf5_path, rc, options.mode, options.as_printed,
                                                 req.history);
  });
  // Creating the file is collective: a rank that fails there has failed in
  // a collective call, which the others have completed or abandoned alike.
  if (const Failure f = Agree(comm, failure); f.code != 0) return fail(f);

  ConvergenceSummary convergence;
  std::size_t groups = 0, mine = 0;
  double phase_two_s = 0.0, io_s = 0.0, wait_s = 0.0;
  std::vector<Vec3> positions;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const ObserverSet& set = sets[s];
    const bool plain = s == 0 && !rc.observers.empty();
    double t0 = Now();
    Collective(rank, [&] { hdf5->BeginSet(set); });
    io_s += Now() - t0;
    const std::size_t n = set.size();
    // Blocks as the serial run's (whole grid rows, at most 32,768 observers)
    // but at least kBlocksPerRank per rank, so that ranks finish together.
    // Every observer's values are independent of its block, so the file is
    // the same for any block size.
    const std::size_t row = set.kind == ObserverSetKind::kGrid ? set.x.size() : 1;
    const std::size_t rows = n / row;
    const std::size_t wanted = (rows + kBlocksPerRank * ranks - 1) / (kBlocksPerRank * ranks);
    const std::size_t step = std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(1, kBlockObservers / row)) * row;
    const std::size_t blocks = (n + step - 1) / step;
    const std::size_t rounds = std::max<std::size_t>(1, (blocks + ranks - 1) / ranks);
    for (std::size_t round = 0; round < rounds; ++round) {
      const std::size_t b = round * ranks + rank;
      const std::size_t first = b < blocks ? b * step : 0;
      const std::size_t count = b < blocks ? std::min(step, n - first) : 0;
      positions.resize(count);
      for (std::size_t j = 0; j < count; ++j) positions[j] = set.Position(first + j);
      Footprint block;
      t0 = Now();
      failure = CaptureFailure([&] {
        block = EvaluateObservers(rc, *phase_one, positions, [&](std::size_t j) -> std::pair<std::string, std::string> {
          const std::size_t i = first + j;
          if (plain) {
            const std::string& origin = rc.observers[i].origin;
            return {"observer " + std::to_string(i + 1), origin.empty() ? rc.source_name : origin};
          }
          const Vec3 p = set.Position(i);
          char text[160];
          std::snprintf(text, sizeof text, "observer set %s point %zu at (%.6g, %.6g, %.6g) m", set.name.c_str(),
                        i + 1, p[0], p[1], p[2]);
          return {text, set.origin};
        });
      });
      phase_two_s += Now() - t0;
      // Everyone agrees before the collective write: a rank that failed
      // makes every rank stop here; the writer's destructor (collective
      // close, on every rank alike) removes the temporary file.
      t0 = Now();
      if (const Failure f = Agree(comm, failure); f.code != 0) {
        hdf5.reset();
        return fail(f);
      }
      wait_s += Now() - t0;
      if (count > 0) MergeConvergence(convergence, block.convergence, options.mode);
      groups = block.groups.size();
      mine += count;
      t0 = Now();
      Collective(rank, [&] { hdf5->WriteBlock(first, block); });
      io_s += Now() - t0;
    }
  }

  // The run's convergence line from every rank's blocks.
  int smin = convergence.samples_max > 0 ? convergence.samples_min : std::numeric_limits<int>::max();
  int smax = convergence.samples_max;
  double change = convergence.max_change_db;
  MPI_Allreduce(MPI_IN_PLACE, &smin, 1, MPI_INT, MPI_MIN, comm);
  MPI_Allreduce(MPI_IN_PLACE, &smax, 1, MPI_INT, MPI_MAX, comm);
  MPI_Allreduce(MPI_IN_PLACE, &change, 1, MPI_DOUBLE, MPI_MAX, comm);
  if (smax > 0) {
    convergence.samples_min = smin;
    convergence.samples_max = smax;
    convergence.max_change_db = change;
    convergence.criterion = DescribeConvergence(options.mode, convergence);
  }
  double t0 = Now();
  // Finish: collective attributes and close on every rank, then rank 0
  // renames the temporary file onto the target (the only non-collective
  // step, whose failure the ranks agree on below).
  failure = CaptureFailure([&] { hdf5->Finish(convergence); });
  io_s += Now() - t0;
  if (const Failure f = Agree(comm, failure); f.code != 0) {
    hdf5.reset();
    return fail(f);
  }
  hdf5.reset();

  // Timings: the slowest rank's Phase II and I/O, and how unequal the
  // ranks' shares were.
  double local[3] = {phase_two_s, io_s, wait_s}, most[3] = {0, 0, 0}, sum[3] = {0, 0, 0};
  MPI_Reduce(local, most, 3, MPI_DOUBLE, MPI_MAX, 0, comm);
  MPI_Reduce(local, sum, 3, MPI_DOUBLE, MPI_SUM, 0, comm);
  unsigned long long mine_ull = mine, fewest = 0, most_obs = 0;
  MPI_Reduce(&mine_ull, &fewest, 1, MPI_UNSIGNED_LONG_LONG, MPI_MIN, 0, comm);
  MPI_Reduce(&mine_ull, &most_obs, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, 0, comm);
  if (rank == 0) {
    if (default_output) std::cerr << "heron: wrote " << req.hdf5_path << " (no -o, --csv or --report given)\n";
    if (options.as_printed) {
      std::cerr << "heron: AS PRINTED: the two defects of the 1969 program are reproduced; "
                   "these are not the corrected HERON 1 results\n";
    }
    const double total_s = Now() - start;
    const int harmonics = options.mode == Mode::kExact ? options.harmonics : 0;
    std::fprintf(stderr,
                 "heron: %zu observers in %zu set(s), %zu rotors, %zu groups, mode %s%s, %s harmonics, "
                 "%d MPI ranks x %d threads, phase I %.3f s (every rank), phase II %.3f s (slowest rank; "
                 "mean %.3f), I/O %.3f s (slowest), waiting %.3f s (slowest), observers per rank %llu..%llu, "
                 "total %.3f s, %.0f observers/s\n",
                 total, sets.size(), rc.rotors.size(), groups, ToString(options.mode),
                 options.as_printed ? " (AS PRINTED)" : "",
                 harmonics > 0 ? std::to_string(harmonics).c_str() : "KMAX", ranks, threads->threads(),
                 phase_one_s, most[0], sum[0] / ranks, most[1], most[2], fewest, most_obs, total_s,
                 total_s > 0 ? total / total_s : 0.0);
    if (!convergence.criterion.empty()) std::cerr << "heron: convergence: " << convergence.criterion << "\n";
  }
  return 0;
}

}  // namespace heron::mpi
