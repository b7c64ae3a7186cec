// Distributed `heron run`: see include/heron/mpi_run.hpp for the design.

#include "heron/mpi_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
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

#include "heron/acoustics.hpp"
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
constexpr std::size_t kBlocksPerRank = 4;   // static schedule: blocks per rank and epoch
constexpr std::size_t kTasksPerRank = 16;   // dynamic schedule: tasks per rank and epoch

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


// The work queue: one 64-bit counter in rank 0's memory, read and advanced
// atomically by any rank (MPI-3 passive-target RMA). Construction and
// destruction are collective.
class WorkQueue {
 public:
  explicit WorkQueue(MPI_Comm comm) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    const MPI_Aint bytes = rank == 0 ? static_cast<MPI_Aint>(sizeof(long long)) : 0;
    MPI_Win_allocate(bytes, sizeof(long long), MPI_INFO_NULL, comm, &counter_, &window_);
    MPI_Win_lock_all(0, window_);
    if (rank == 0) {
      *counter_ = 0;
      MPI_Win_sync(window_);
    }
    MPI_Barrier(comm);  // nobody takes a task before the counter is 0
  }
  ~WorkQueue() {
    MPI_Win_unlock_all(window_);
    MPI_Win_free(&window_);
  }
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  // The next task number (0, 1, 2, ... across the whole run).
  long long Take() {
    const long long one = 1;
    long long taken = 0;
    MPI_Fetch_and_op(&one, &taken, MPI_LONG_LONG, 0, 0, MPI_SUM, window_);
    MPI_Win_flush(0, window_);
    return taken;
  }

 private:
  MPI_Win window_ = MPI_WIN_NULL;
  long long* counter_ = nullptr;
};

// A task's results, kept until the end of its epoch.
struct Piece {
  std::size_t first = 0;  // in the set
  Footprint block;
};

// The failure of the earliest task (the one a serial run meets first),
// agreed by every rank.
Failure AgreeEarliest(MPI_Comm comm, const Failure& mine, long long order) {
  long long key = mine.code != 0 ? order : std::numeric_limits<long long>::max(), earliest = key;
  MPI_Allreduce(&key, &earliest, 1, MPI_LONG_LONG, MPI_MIN, comm);
  return Agree(comm, mine.code != 0 && key == earliest ? mine : Failure{});
}

// The per-observer arrays of every source of a block, in a fixed order,
// with their values per observer.
template <typename F>
void ForEachArray(Footprint& f, F&& visit) {
  for (auto* list : {&f.rotors, &f.groups}) {
    for (RotorSpectra& r : *list) {
      const std::size_t K = static_cast<std::size_t>(r.num_harmonics);
      visit(r.frequency_hz, K);
      visit(r.p_cos_pa, K);
      visit(r.p_sin_pa, K);
      visit(r.retarded_hub, std::size_t{3});
      visit(r.hub_mach, std::size_t{1});
    }
  }
}

std::size_t Observers(const Footprint& f) { return f.rotors.empty() ? 0 : f.rotors[0].hub_mach.size(); }

// The observers [first, first + count) of a set from packed pieces (per
// piece: its first observer, its count, then its arrays as ForEachArray
// lists them), in `shape`'s layout; `who` names the caller in the internal
// errors that a malformed buffer would raise.
Footprint UnpackPieces(const std::vector<double>& packed, const Footprint& shape, std::size_t first,
                       std::size_t count, const char* who) {
  Footprint out = shape;
  ForEachArray(out, [&](std::vector<double>& v, std::size_t width) { v.assign(count * width, 0.0); });
  std::size_t covered = 0;
  for (std::size_t at = 0; at < packed.size();) {
    const auto p_first = static_cast<std::size_t>(packed[at]);
    const auto p_count = static_cast<std::size_t>(packed[at + 1]);
    at += 2;
    if (p_first < first || p_first + p_count > first + count) {
      throw std::logic_error(std::string(who) + ": expected pieces of observers " + std::to_string(first + 1) +
                             ".." + std::to_string(first + count) + ", found one at " + std::to_string(p_first + 1));
    }
    ForEachArray(out, [&](std::vector<double>& v, std::size_t width) {
      std::copy(packed.begin() + static_cast<std::ptrdiff_t>(at),
                packed.begin() + static_cast<std::ptrdiff_t>(at + p_count * width),
                v.begin() + static_cast<std::ptrdiff_t>((p_first - first) * width));
      at += p_count * width;
    });
    covered += p_count;
  }
  if (covered != count) {
    throw std::logic_error(std::string(who) + ": expected " + std::to_string(count) + " observers, found " +
                           std::to_string(covered));
  }
  return out;
}

// Every rank's pieces of an epoch, moved so that rank d holds the observers
// [bounds[d], bounds[d + 1]) as one block shaped like `shape` (collective:
// MPI_Alltoallv). Each rank then writes one contiguous slab per epoch, so a
// compressed chunk is written once per epoch whichever rank computed its
// rows (small tasks written one by one cost a read-modify-write of the same
// chunks per task).
Footprint Redistribute(MPI_Comm comm, int rank, int ranks, const Footprint& shape, std::vector<Piece>& pieces,
                       const std::vector<std::size_t>& bounds) {
  // Per destination: parts [first, count, arrays...] of the pieces.
  std::vector<std::vector<double>> out(static_cast<std::size_t>(ranks));
  for (Piece& p : pieces) {
    const std::size_t n = Observers(p.block);
    for (int d = 0; d < ranks; ++d) {
      const std::size_t lo = std::max(p.first, bounds[d]), hi = std::min(p.first + n, bounds[d + 1]);
      if (lo >= hi) continue;
      std::vector<double>& buffer = out[static_cast<std::size_t>(d)];
      buffer.push_back(static_cast<double>(lo));
      buffer.push_back(static_cast<double>(hi - lo));
      ForEachArray(p.block, [&](std::vector<double>& v, std::size_t width) {
        buffer.insert(buffer.end(), v.begin() + static_cast<std::ptrdiff_t>((lo - p.first) * width),
                      v.begin() + static_cast<std::ptrdiff_t>((hi - p.first) * width));
      });
    }
  }
  pieces.clear();
  std::size_t largest = 0;
  for (const auto& buffer : out) largest = std::max(largest, buffer.size());
  unsigned long long values = 0;
  for (const auto& buffer : out) values += buffer.size();
  unsigned long long worst[2] = {largest, values};
  MPI_Allreduce(MPI_IN_PLACE, worst, 2, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
  const auto limit = static_cast<unsigned long long>(std::numeric_limits<int>::max());
  if (worst[0] > limit || worst[1] > limit) {
    // Every rank throws alike, before the collective exchange.
    throw std::runtime_error("exchanging a block's results between MPI ranks: expected at most 2^31 - 1 values "
                             "per rank, found " + std::to_string(std::max(worst[0], worst[1])));
  }
  std::vector<int> send_counts(static_cast<std::size_t>(ranks)), send_offsets(send_counts.size());
  std::vector<int> recv_counts(send_counts.size()), recv_offsets(send_counts.size());
  std::vector<double> send;
  send.reserve(values);
  for (int d = 0; d < ranks; ++d) {
    send_offsets[d] = static_cast<int>(send.size());
    send_counts[d] = static_cast<int>(out[d].size());
    send.insert(send.end(), out[d].begin(), out[d].end());
    out[d] = {};
  }
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  unsigned long long received = 0;
  for (int d = 0; d < ranks; ++d) received += static_cast<unsigned long long>(recv_counts[d]);
  unsigned long long too_many = received > limit ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &too_many, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
  if (too_many != 0) {
    throw std::runtime_error("exchanging a block's results between MPI ranks: expected at most 2^31 - 1 values "
                             "per rank, found more");
  }
  std::vector<double> recv(received);
  for (int d = 0, at = 0; d < ranks; ++d) {
    recv_offsets[d] = at;
    at += recv_counts[d];
  }
  MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_DOUBLE, recv.data(), recv_counts.data(),
                recv_offsets.data(), MPI_DOUBLE, comm);
  send = {};
  const std::size_t first = bounds[rank], count = bounds[rank + 1] - bounds[rank];
  return UnpackPieces(recv, shape, first, count, "Redistribute");
}

// Rank 0: the serial block [first, first + count) of a set from every rank's
// pieces of it (collective on comm). Other ranks return `shape` (no
// observers).
Footprint GatherEpoch(MPI_Comm comm, int rank, int ranks, const Footprint& shape, std::size_t first,
                      std::size_t count, std::vector<Piece>& pieces) {
  // Packed: per piece its first observer and count, then its arrays.
  std::vector<double> packed;
  for (Piece& p : pieces) {
    const std::size_t n = p.block.rotors.empty() ? 0 : p.block.rotors[0].hub_mach.size();
    packed.push_back(static_cast<double>(p.first));
    packed.push_back(static_cast<double>(n));
    ForEachArray(p.block, [&](std::vector<double>& v, std::size_t) { packed.insert(packed.end(), v.begin(), v.end()); });
  }
  const std::size_t limit = static_cast<std::size_t>(std::numeric_limits<int>::max());
  unsigned long long largest = packed.size();
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
  if (largest > limit) {  // every rank alike, before the collective gather
    throw std::runtime_error("gathering a block for --csv/--report: expected at most 2^31 - 1 values per rank, found " +
                             std::to_string(largest));
  }
  int size = static_cast<int>(packed.size());
  std::vector<int> sizes(rank == 0 ? ranks : 0), offsets(rank == 0 ? ranks : 0);
  MPI_Gather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, comm);
  std::vector<double> all;
  std::size_t total = 0;
  if (rank == 0) {
    for (int r = 0; r < ranks; ++r) {
      offsets[r] = static_cast<int>(std::min(total, limit));
      total += static_cast<std::size_t>(sizes[r]);
    }
  }
  // Every rank learns whether rank 0 can receive it all (before the
  // collective Gatherv, so that no rank is left waiting).
  unsigned long long fits = total <= limit ? 1 : 0;
  MPI_Bcast(&fits, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  if (fits == 0) {
    throw std::runtime_error("gathering a block for --csv/--report: expected at most 2^31 - 1 values per block, found " +
                             std::to_string(total));
  }
  if (rank == 0) all.resize(total);
  MPI_Gatherv(packed.data(), size, MPI_DOUBLE, all.data(), sizes.data(), offsets.data(), MPI_DOUBLE, 0, comm);
  packed = {};
  pieces.clear();
  if (rank != 0) return shape;
  return UnpackPieces(all, shape, first, count, "GatherEpoch");
}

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

const char* ToString(Schedule schedule) { return schedule == Schedule::kStatic ? "static" : "dynamic"; }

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
  const bool dynamic = req.schedule == Schedule::kDynamic;

  // Every rank reads, validates and runs Phase I (deterministic: no
  // communication needed); all fail alike on a bad case, rank 0 reports.
  std::unique_ptr<RotorCase> rotor_case;
  std::shared_ptr<const PhaseOne> phase_one;
  std::unique_ptr<ThreadScope> threads;
  std::vector<ObserverSet> sets;
  double phase_one_s = 0.0;
  Failure failure = CaptureFailure([&] {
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

  // The outputs, in the serial run's order: HDF5 (collective), then the CSV
  // (rank 0 only).
  const WriterScope scope(comm);
  std::unique_ptr<Hdf5FootprintWriter> hdf5;
  std::unique_ptr<CsvFootprintWriter> csv;
  failure = CaptureFailure([&] {
    if (!req.hdf5_path.empty()) {
      hdf5 = std::make_unique<Hdf5FootprintWriter>(req.hdf5_path, rc, options.mode, options.as_printed,
                                                   req.history, req.compression);
    }
  });
  // Creating the file is collective: a rank that fails there has failed in
  // a collective call, which the others have completed or abandoned alike.
  if (const Failure f = Agree(comm, failure); f.code != 0) return fail(f);
  failure = CaptureFailure([&] {
    if (rank == 0 && !req.csv_path.empty()) csv = std::make_unique<CsvFootprintWriter>(req.csv_path);
  });
  // Stops every rank; the HDF5 writer's destructor (collective close, on
  // every rank alike) removes its temporary file, the CSV writer's its own.
  auto stop = [&](const Failure& f) {
    hdf5.reset();
    csv.reset();
    return fail(f);
  };
  if (const Failure f = Agree(comm, failure); f.code != 0) return stop(f);

  std::unique_ptr<WorkQueue> queue;
  if (dynamic) queue = std::make_unique<WorkQueue>(comm);
  long long next = queue ? queue->Take() : 0;  // the task this rank holds
  long long base = 0;                          // the first task of the epoch

  ConvergenceSummary convergence;
  Footprint points;  // rank 0, --report: the plain list's (last) block, as the serial run keeps it
  std::size_t groups = 0, mine = 0, set_first = 0;
  double phase_two_s = 0.0, io_s = 0.0, wait_s = 0.0, queue_s = 0.0;
  std::vector<Vec3> positions;
  std::vector<Piece> pieces;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const ObserverSet& set = sets[s];
    const bool plain = s == 0 && !rc.observers.empty();
    auto name_of = [&](std::size_t i) { return NameObserver(rc, set, plain, i); };
    double t0 = Now();
    if (hdf5) Collective(rank, [&] { hdf5->BeginSet(set); });
    io_s += Now() - t0;
    // The set's sources with no observers: what a rank with no task left
    // writes, and the shape of a gathered block.
    Footprint empty;
    failure = CaptureFailure([&] { empty = EvaluateObservers(rc, *phase_one, {}, name_of); });
    if (const Failure f = Agree(comm, failure); f.code != 0) return stop(f);
    groups = empty.groups.size();
    const std::size_t n = set.size();
    const std::size_t row = set.kind == ObserverSetKind::kGrid ? set.x.size() : 1;
    const std::size_t epoch_step = BlockStep(set);
    for (std::size_t epoch_first = 0; epoch_first < n; epoch_first += epoch_step) {
      const std::size_t epoch_count = std::min(epoch_step, n - epoch_first);
      // Tasks of whole rows; every observer's values are independent of its
      // task, so the file is the same for any task size.
      const std::size_t rows = epoch_count / row;
      const std::size_t per_rank = dynamic ? kTasksPerRank : kBlocksPerRank;
      const std::size_t task_rows = std::max<std::size_t>(1, (rows + per_rank * ranks - 1) / (per_rank * ranks));
      const std::size_t task_size = task_rows * row;
      const auto tasks = static_cast<long long>((epoch_count + task_size - 1) / task_size);
      pieces.clear();
      long long failed_task = -1;
      auto run_task = [&](long long t) {
        const std::size_t first = epoch_first + static_cast<std::size_t>(t) * task_size;
        const std::size_t count = std::min(task_size, epoch_first + epoch_count - first);
        positions.resize(count);
        for (std::size_t j = 0; j < count; ++j) positions[j] = set.Position(first + j);
        const double t1 = Now();
        failed_task = t;
        failure = CaptureFailure([&] {
          Piece piece{first, EvaluateObservers(rc, *phase_one, positions,
                                               [&](std::size_t j) { return name_of(first + j); })};
          pieces.push_back(std::move(piece));
        });
        phase_two_s += Now() - t1;
        mine += count;
        return failure.code == 0;
      };
      if (dynamic) {
        // Take tasks until the counter has passed the epoch: the task then
        // held belongs to a later epoch (or to none).
        while (next < base + tasks) {
          if (!run_task(next - base)) break;
          const double t1 = Now();
          next = queue->Take();
          queue_s += Now() - t1;
        }
      } else {
        for (long long t = rank; t < tasks; t += ranks) {
          if (!run_task(t)) break;
        }
      }
      base += tasks;
      // Everyone agrees before the collective writes: a rank that failed
      // makes every rank stop here.
      t0 = Now();
      if (const Failure f = AgreeEarliest(comm, failure, failed_task); f.code != 0) return stop(f);
      wait_s += Now() - t0;
      for (const Piece& p : pieces) MergeConvergence(convergence, p.block.convergence, options.mode);
      t0 = Now();
      const bool gather_epoch = !req.csv_path.empty() || (req.report && plain);
      if (hdf5 || gather_epoch) {
        // Rank r writes the epoch's rows [rows r / P, rows (r + 1) / P).
        std::vector<std::size_t> bounds(static_cast<std::size_t>(ranks) + 1);
        for (int r = 0; r <= ranks; ++r) bounds[r] = epoch_first + rows * static_cast<std::size_t>(r) / ranks * row;
        bounds[ranks] = epoch_first + epoch_count;
        std::vector<Piece> slab(1);
        failure = CaptureFailure([&] {
          slab[0].first = bounds[rank];
          slab[0].block = Redistribute(comm, rank, ranks, empty, pieces, bounds);
        });
        if (const Failure f = Agree(comm, failure); f.code != 0) return stop(f);
        if (hdf5) Collective(rank, [&] { hdf5->WriteBlock(slab[0].first, slab[0].block); });
        // --csv, --report: rank 0 assembles the serial block and writes it.
        if (gather_epoch) {
          failure = CaptureFailure([&] {
            Footprint block = GatherEpoch(comm, rank, ranks, empty, epoch_first, epoch_count, slab);
            if (rank != 0) return;
            positions.resize(epoch_count);
            for (std::size_t j = 0; j < epoch_count; ++j) positions[j] = set.Position(epoch_first + j);
            if (csv) csv->WriteBlock(positions, set_first + epoch_first, block);
            if (plain && req.report) points = std::move(block);
          });
          if (const Failure f = Agree(comm, failure); f.code != 0) return stop(f);
        }
      }
      io_s += Now() - t0;
    }
    set_first += n;
  }
  pieces.clear();
  queue.reset();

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
  // step, whose failure the ranks agree on below); then rank 0's CSV.
  failure = CaptureFailure([&] {
    if (hdf5) hdf5->Finish(convergence);
  });
  if (const Failure f = Agree(comm, failure); f.code != 0) return stop(f);
  hdf5.reset();
  failure = CaptureFailure([&] {
    if (csv) csv->Finish();
  });
  if (const Failure f = Agree(comm, failure); f.code != 0) return stop(f);
  csv.reset();
  io_s += Now() - t0;
  if (rank == 0 && req.report) {
    if (rc.observers.empty()) {
      std::cout << "heron: the report lists the plain observer list; this case has only observer sets\n";
    } else {
      points.convergence = convergence;
      WriteReport(rc, points, std::cout);
    }
    std::cout.flush();
  }

  // Timings: the slowest rank's Phase II and I/O, and how unequal the
  // ranks' shares were.
  double local[4] = {phase_two_s, io_s, wait_s, queue_s}, most[4] = {0, 0, 0, 0}, sum[4] = {0, 0, 0, 0};
  MPI_Reduce(local, most, 4, MPI_DOUBLE, MPI_MAX, 0, comm);
  MPI_Reduce(local, sum, 4, MPI_DOUBLE, MPI_SUM, 0, comm);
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
                 "%d MPI ranks x %d threads (%s kernels), schedule %s, phase I %.3f s (every rank), phase II %.3f s "
                 "(slowest rank; mean %.3f), I/O %.3f s (slowest), waiting %.3f s (slowest; mean %.3f), "
                 "work queue %.3f s (slowest), observers per rank %llu..%llu, total %.3f s, %.0f observers/s\n",
                 total, sets.size(), rc.rotors.size(), groups, ToString(options.mode),
                 options.as_printed ? " (AS PRINTED)" : "",
                 harmonics > 0 ? std::to_string(harmonics).c_str() : "KMAX", ranks, threads->threads(),
                 ActiveSimdLevel().c_str(), ToString(req.schedule), phase_one_s, most[0], sum[0] / ranks, most[1], most[2], sum[2] / ranks,
                 most[3], fewest, most_obs, total_s, total_s > 0 ? total / total_s : 0.0);
    if (!convergence.criterion.empty()) std::cerr << "heron: convergence: " << convergence.criterion << "\n";
  }
  return 0;
}

}  // namespace heron::mpi
