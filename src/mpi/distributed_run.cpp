// Distributed `heron run`: see src/mpi/distributed_run.hpp for the design.

#include "mpi/distributed_run.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "heron/loads/case_loads.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/flyover/certification.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/operations/operations.hpp"
#include "heron/run/scheduler.hpp"
#include "mpi/agree.hpp"
#include "mpi/exchange.hpp"
#include "mpi/parallel_file.hpp"

namespace heron::mpi {
namespace {

constexpr std::size_t kBlocksPerRank = 4;   // static schedule: blocks per rank and epoch
constexpr std::size_t kTasksPerRank = 16;   // dynamic schedule: tasks per rank and epoch

double Now() { return MPI_Wtime(); }

// A failure inside a collective HDF5 call sequence cannot be agreed on (the
// other ranks may be blocked in the same call): end the job. MPI_Abort makes
// mpirun send SIGTERM to every rank, whose handler removes the temporary
// output file (src/base/output_file.cpp).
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

// Runs `f` on this rank, agrees with every rank on the outcome and throws
// the agreed failure on every rank alike.
template <typename F>
void Agreed(MPI_Comm comm, F&& f) {
  Rethrow(Agree(comm, CaptureFailure(std::forward<F>(f))));
}

struct Timings {
  double phase_two_s = 0.0, io_s = 0.0, wait_s = 0.0, queue_s = 0.0;
  unsigned long long observers = 0;  // evaluated on this rank
};

// Rank 0: the slowest rank's and the summed Phase II, I/O, waiting and work
// queue times (in that order), and the fewest and most observers a rank
// evaluated: how unequal the ranks' shares were (collective).
struct RankShares {
  double most[4] = {0, 0, 0, 0}, sum[4] = {0, 0, 0, 0};
  unsigned long long fewest = 0, most_observers = 0;
};
RankShares ReduceShares(MPI_Comm comm, const Timings& timings) {
  RankShares r;
  double local[4] = {timings.phase_two_s, timings.io_s, timings.wait_s, timings.queue_s};
  MPI_Reduce(local, r.most, 4, MPI_DOUBLE, MPI_MAX, 0, comm);
  MPI_Reduce(local, r.sum, 4, MPI_DOUBLE, MPI_SUM, 0, comm);
  MPI_Reduce(&timings.observers, &r.fewest, 1, MPI_UNSIGNED_LONG_LONG, MPI_MIN, 0, comm);
  MPI_Reduce(&timings.observers, &r.most_observers, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, 0, comm);
  return r;
}

// Runs `f` on the sink that rank 0 alone holds (`inner`, null elsewhere),
// agrees with every rank on the outcome and counts the time as I/O.
template <typename Inner, typename F>
void OnRoot(MPI_Comm comm, const std::unique_ptr<Inner>& inner, Timings& timings, F&& f) {
  const double t0 = Now();
  Agreed(comm, [&] {
    if (inner) f(*inner);
  });
  timings.io_s += Now() - t0;
}

// What each rank gets back of an epoch: its own rows, to write collectively
// (the snapshot's HDF5 file), or the whole epoch (a flyover's hub-relative
// points, which every rank's exposure stage reads).
enum class Delivery { kSlabs, kWhole };

// The epochs of RunCase's blocks cut into tasks of whole rows, handed to the
// ranks by the work queue or round-robin; each rank returns the epoch's rows
// [R r / P, R (r + 1) / P) after the exchange (kWhole: every row). One
// scheduler serves any number of RunCase calls in turn (a flyover's legs).
class DistributedScheduler final : public BlockScheduler {
 public:
  DistributedScheduler(MPI_Comm comm, Schedule schedule, int threads, Timings& timings,
                       Delivery delivery = Delivery::kSlabs)
      : comm_(comm), dynamic_(schedule == Schedule::kDynamic), whole_(delivery == Delivery::kWhole),
        threads_(threads), timings_(timings) {
    MPI_Comm_rank(comm, &rank_);
    MPI_Comm_size(comm, &ranks_);
    StartQueue();
  }

  void BeginSet(const Case& rc, const PhaseOne& phase_one, const ObserverSet& set, bool plain) override {
    StartQueue();
    // The set's sources with no observers: what a rank with no rows writes,
    // and the shape of an exchanged block.
    Agreed(comm_, [&] {
      empty_ = EvaluateObservers(rc, phase_one, {}, [&](std::size_t i) { return NameObserver(rc, set, plain, i); },
                               threads_);
    });
    row_ = Shape(set).columns;
  }

  EvaluatedBlock Evaluate(const Case& rc, const PhaseOne& phase_one, const ObserverSet& set, bool plain,
                          std::size_t epoch_first, std::size_t epoch_count) override {
    epoch_first_ = epoch_first;
    epoch_count_ = epoch_count;
    const double phase_two_before = timings_.phase_two_s;
    // Tasks of whole rows; every observer's values are independent of its
    // task, so the file is the same for any task size.
    const std::size_t rows = epoch_count / row_;
    const std::size_t per_rank = dynamic_ ? kTasksPerRank : kBlocksPerRank;
    const std::size_t ranks = static_cast<std::size_t>(ranks_);
    const std::size_t task_rows = std::max<std::size_t>(1, (rows + per_rank * ranks - 1) / (per_rank * ranks));
    const std::size_t task_size = task_rows * row_;
    const auto tasks = static_cast<long long>((epoch_count + task_size - 1) / task_size);
    std::vector<Piece> pieces;
    std::vector<Vec3> positions;
    Failure failure;
    long long failed_task = -1;
    auto run_task = [&](long long t) {
      const std::size_t first = epoch_first + static_cast<std::size_t>(t) * task_size;
      const std::size_t count = std::min(task_size, epoch_first + epoch_count - first);
      positions.resize(count);
      for (std::size_t j = 0; j < count; ++j) positions[j] = set.Position(first + j);
      const double t1 = Now();
      failed_task = t;
      failure = CaptureFailure([&] {
        pieces.push_back({first, EvaluateObservers(rc, phase_one, positions, [&](std::size_t j) {
                            return NameObserver(rc, set, plain, first + j);
                          }, threads_, ImagePlanes(set, first, count))});
      });
      timings_.phase_two_s += Now() - t1;
      timings_.observers += count;
      return failure.code == 0;
    };
    if (dynamic_) {
      // Take tasks until the counter has passed the epoch: the task then
      // held belongs to a later epoch (or to none).
      while (next_ < base_ + tasks) {
        if (!run_task(next_ - base_)) break;
        const double t1 = Now();
        next_ = queue_->Take();
        timings_.queue_s += Now() - t1;
      }
    } else {
      for (long long t = rank_; t < tasks; t += ranks_) {
        if (!run_task(t)) break;
      }
    }
    base_ += tasks;
    // Everyone agrees before the exchange: a rank that failed makes every
    // rank stop here, with the failure a serial run would meet first.
    double t0 = Now();
    Rethrow(AgreeEarliest(comm_, failure, failed_task));
    timings_.wait_s += Now() - t0;

    EvaluatedBlock block;
    ConvergenceSummary convergence;
    for (const Piece& p : pieces) MergeConvergence(convergence, p.block.convergence, empty_.mode);
    t0 = Now();
    if (whole_) {
      Agreed(comm_, [&] {
        block.spectra = GatherEpoch(comm_, rank_, ranks_, empty_, epoch_first, epoch_count, pieces, true);
      });
      block.spectra.convergence = convergence;
      block.spectra.wall_seconds = timings_.phase_two_s - phase_two_before;  // this rank's evaluation
      timings_.io_s += Now() - t0;
      block.first = epoch_first;
      block.positions.resize(epoch_count);
      for (std::size_t j = 0; j < epoch_count; ++j) block.positions[j] = set.Position(epoch_first + j);
      return block;
    }
    // Rank r writes the epoch's rows [rows r / P, rows (r + 1) / P).
    std::vector<std::size_t> bounds(ranks + 1);
    for (std::size_t r = 0; r <= ranks; ++r) bounds[r] = epoch_first + rows * r / ranks * row_;
    bounds[ranks] = epoch_first + epoch_count;
    Agreed(comm_, [&] { block.spectra = Redistribute(comm_, rank_, ranks_, empty_, pieces, bounds); });
    block.spectra.convergence = convergence;
    timings_.io_s += Now() - t0;
    block.first = bounds[rank_];
    block.positions.resize(bounds[rank_ + 1] - bounds[rank_]);
    for (std::size_t j = 0; j < block.positions.size(); ++j) block.positions[j] = set.Position(block.first + j);
    return block;
  }

  void Finish(ConvergenceSummary& convergence, Mode mode) override {
    queue_.reset();
    int smin = convergence.samples_max > 0 ? convergence.samples_min : std::numeric_limits<int>::max();
    int smax = convergence.samples_max;
    double change = convergence.max_change_db;
    MPI_Allreduce(MPI_IN_PLACE, &smin, 1, MPI_INT, MPI_MIN, comm_);
    MPI_Allreduce(MPI_IN_PLACE, &smax, 1, MPI_INT, MPI_MAX, comm_);
    MPI_Allreduce(MPI_IN_PLACE, &change, 1, MPI_DOUBLE, MPI_MAX, comm_);
    unsigned long long failed = convergence.failed_observers;
    MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
    const std::vector<ConvergenceSummary::Failure> worst = AgreeWorst(convergence.worst);
    if (smax > 0) {
      convergence.samples_min = smin;
      convergence.samples_max = smax;
      convergence.max_change_db = change;
      convergence.failed_observers = static_cast<std::size_t>(failed);
      convergence.worst = worst;
      convergence.criterion = DescribeConvergence(mode, convergence);
    }
  }

  // Every rank's worst observers, gathered to all and kept as a serial run
  // keeps them (KeepWorst): fixed records of a change and a name.
  std::vector<ConvergenceSummary::Failure> AgreeWorst(const std::vector<ConvergenceSummary::Failure>& mine) const {
    struct Record {
      double change_db;
      char observer[200];
    };
    std::vector<Record> local(kNamedFailures, Record{-1.0, {}});
    for (std::size_t i = 0; i < mine.size() && i < kNamedFailures; ++i) {
      local[i].change_db = mine[i].change_db;
      mine[i].observer.copy(local[i].observer, sizeof local[i].observer - 1);
    }
    std::vector<Record> all(local.size() * static_cast<std::size_t>(ranks_));
    const int bytes = static_cast<int>(local.size() * sizeof(Record));
    MPI_Allgather(local.data(), bytes, MPI_BYTE, all.data(), bytes, MPI_BYTE, comm_);
    std::vector<ConvergenceSummary::Failure> merged;
    for (const Record& r : all)
      if (r.change_db >= 0.0) merged.push_back({r.change_db, std::string(r.observer)});
    std::vector<ConvergenceSummary::Failure> worst;
    KeepWorst(worst, merged);
    return worst;
  }

  const Footprint& empty() const { return empty_; }
  // The work queue lives from a run's first set to its Finish (collective).
  void StartQueue() {
    if (!dynamic_ || queue_) return;
    queue_ = std::make_unique<WorkQueue>(comm_);
    base_ = 0;
    next_ = queue_->Take();
  }
  std::size_t epoch_first() const { return epoch_first_; }
  std::size_t epoch_count() const { return epoch_count_; }

 private:
  MPI_Comm comm_;
  bool dynamic_;
  bool whole_;
  int threads_;  // oneTBB workers of each task's arena (0: all cores)
  Timings& timings_;
  int rank_ = 0, ranks_ = 1;
  std::unique_ptr<WorkQueue> queue_;
  long long next_ = 0;  // the task this rank holds
  long long base_ = 0;  // the first task of the epoch
  Footprint empty_;
  std::size_t row_ = 1;
  std::size_t epoch_first_ = 0, epoch_count_ = 0;
};

// The HDF5 sink driven by every rank alike: a failure inside the collective
// calls ends the job; Finish (whose rename on rank 0 is not collective) is
// agreed.
class CollectiveSink final : public Sink {
 public:
  CollectiveSink(MPI_Comm comm, std::unique_ptr<Sink> inner, Timings& timings)
      : comm_(comm), inner_(std::move(inner)), timings_(timings) {
    MPI_Comm_rank(comm, &rank_);
  }
  void BeginSet(const ObserverSet& set, bool plain) override {
    const double t0 = Now();
    Collective(rank_, [&] { inner_->BeginSet(set, plain); });
    timings_.io_s += Now() - t0;
  }
  void WriteBlock(const BlockView& block) override {
    const double t0 = Now();
    Collective(rank_, [&] { inner_->WriteBlock(block); });
    timings_.io_s += Now() - t0;
  }
  // Closed on every rank alike, agreed, so that no output is committed when
  // any rank's part of any output failed; true on every rank (the order of
  // the agreed Finish calls must be the same everywhere).
  bool Close(const ConvergenceSummary& convergence) override {
    const double t0 = Now();
    Agreed(comm_, [&] { inner_->Close(convergence); });
    timings_.io_s += Now() - t0;
    return true;
  }
  void Finish(const ConvergenceSummary& convergence) override {
    const double t0 = Now();
    Agreed(comm_, [&] { inner_->Finish(convergence); });
    inner_.reset();
    timings_.io_s += Now() - t0;
  }

 private:
  MPI_Comm comm_;
  int rank_ = 0;
  std::unique_ptr<Sink> inner_;
  Timings& timings_;
};

// A sink that rank 0 alone writes (CSV, report): each epoch's slabs are
// gathered to rank 0, which writes the serial run's block; failures are
// agreed. `inner` is null on every other rank.
class GatheringSink final : public Sink {
 public:
  GatheringSink(MPI_Comm comm, std::unique_ptr<Sink> inner, bool plain_only, const DistributedScheduler& scheduler,
                Timings& timings)
      : comm_(comm), inner_(std::move(inner)), plain_only_(plain_only), scheduler_(scheduler), timings_(timings) {
    MPI_Comm_rank(comm, &rank_);
    MPI_Comm_size(comm, &ranks_);
  }
  bool Wants(const ObserverSet&, bool plain) const override { return !plain_only_ || plain; }
  void BeginSet(const ObserverSet& set, bool plain) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.BeginSet(set, plain); });
  }
  void WriteBlock(const BlockView& slab) override {
    const double t0 = Now();
    const std::size_t first = scheduler_.epoch_first(), count = scheduler_.epoch_count();
    Agreed(comm_, [&] {
      std::vector<Piece> pieces{{slab.first, slab.spectra}};
      const Footprint block = GatherEpoch(comm_, rank_, ranks_, scheduler_.empty(), first, count, pieces);
      if (!inner_) return;
      std::vector<Vec3> positions(count);
      for (std::size_t j = 0; j < count; ++j) positions[j] = slab.set.Position(first + j);
      const BlockLevels levels = ComputeLevels(block);
      inner_->WriteBlock({slab.set, slab.plain, first, slab.run_first - slab.first + first, positions, block, levels});
    });
    timings_.io_s += Now() - t0;
  }
  // As CollectiveSink::Close: rank 0 closes, every rank agrees, and every
  // rank returns true.
  bool Close(const ConvergenceSummary& convergence) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.Close(convergence); });
    return true;
  }
  void Finish(const ConvergenceSummary& convergence) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.Finish(convergence); });
    inner_.reset();
  }

 private:
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  std::unique_ptr<Sink> inner_;
  bool plain_only_;
  const DistributedScheduler& scheduler_;
  Timings& timings_;
};

// A flyover's ExposureSink that rank 0 alone writes (every rank holds the
// whole set's exposures); failures are agreed. `inner` is null on every
// other rank.
class RootExposureSink final : public ExposureSink {
 public:
  RootExposureSink(MPI_Comm comm, std::unique_ptr<ExposureSink> inner, Timings& timings)
      : comm_(comm), inner_(std::move(inner)), timings_(timings) {}
  void BeginSet(const ObserverSet& set, bool plain) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.BeginSet(set, plain); });
  }
  void WriteBlock(const ExposureBlock& block) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.WriteBlock(block); });
  }
  void UseHarmonics(int harmonics, const std::string& criterion) override {
    if (inner_) inner_->UseHarmonics(harmonics, criterion);
  }
  // As CollectiveSink::Close: rank 0 closes, every rank agrees, and every
  // rank returns true.
  bool Close(const ConvergenceSummary& convergence) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.Close(convergence); });
    return true;
  }
  void Finish(const ConvergenceSummary& convergence) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.Finish(convergence); });
    inner_.reset();
  }

 private:
  MPI_Comm comm_;
  std::unique_ptr<ExposureSink> inner_;
  Timings& timings_;
};

// Rank 0's closing line of a flyover or operations run: its warnings
// printed, its summary with the ranks' shares of the hub-relative points.
template <typename RunSummary>
std::string RootSummaryLine(RunSummary& summary, double start, int ranks, Schedule schedule, const RankShares& r) {
  for (const std::string& w : summary.warnings) std::fprintf(stderr, "heron: warning: %s\n", w.c_str());
  summary.total_s = Now() - start;
  char line[512];
  std::snprintf(line, sizeof line,
                "; %d MPI ranks, schedule %s, hub-relative points per rank %llu..%llu, phase II %.3f s (slowest "
                "rank; mean %.3f), I/O %.3f s (slowest)",
                ranks, ToString(schedule), r.fewest, r.most_observers, r.most[0], r.sum[0] / ranks, r.most[1]);
  return summary.BriefReport() + line;
}

// What a flyover and an operations run set up alike on every rank: their
// HDF5 and CSV outputs, which rank 0 alone makes (`make_hdf5()`,
// `make_csv()`, for the paths the request gives; agreed, so a failure on
// rank 0 stops every rank alike), each behind a RootSink every rank holds;
// and the scheduler that shares out the hub-relative points and hands every
// rank the whole block back. The sinks go before the scheduler.
template <typename SinkBase>
struct RootOutputs {
  std::unique_ptr<DistributedScheduler> scheduler;
  std::vector<std::unique_ptr<SinkBase>> sinks;
  std::vector<SinkBase*> pointers;
  RunControl control;

  template <typename RootSink, typename MakeHdf5, typename MakeCsv>
  void Make(MPI_Comm comm, const RunRequest& req, Timings& timings, MakeHdf5 make_hdf5, MakeCsv make_csv) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    Agreed(comm, [&] {
      std::unique_ptr<SinkBase> hdf5, csv;
      if (rank == 0 && !req.hdf5_path.empty()) hdf5 = make_hdf5();
      if (rank == 0 && !req.csv_path.empty()) csv = make_csv();
      if (!req.hdf5_path.empty()) sinks.push_back(std::make_unique<RootSink>(comm, std::move(hdf5), timings));
      if (!req.csv_path.empty()) sinks.push_back(std::make_unique<RootSink>(comm, std::move(csv), timings));
    });
    scheduler = std::make_unique<DistributedScheduler>(comm, req.schedule, req.options.threads, timings, Delivery::kWhole);
    for (const auto& sink : sinks) pointers.push_back(sink.get());
    control.scheduler = scheduler.get();
  }
};

// A flyover case through RunFlyover, as in one process: every leg's
// hub-relative points are shared out among the ranks by the scheduler, which
// hands every rank the whole block back, so every rank runs the same
// exposure stage on the same values; rank 0 writes the files.
RunResult RunFlyoverOnRanks(MPI_Comm comm, const RunRequest& req, const Case& rc, double start) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  RunResult result;
  result.root = rank == 0;
  result.flyover = true;
  Timings timings;
  FlyoverSummary summary;
  CertificationSummarySink certification(req.options.aircraft);
  {
    RootOutputs<ExposureSink> outputs;
    result.failure = CaptureFailure([&] {
      outputs.Make<RootExposureSink>(
          comm, req, timings,
          [&] { return std::make_unique<FlyoverHdf5Sink>(req.hdf5_path, rc, req.options, req.history, req.compression); },
          [&] { return std::make_unique<FlyoverCsvSink>(req.csv_path, rc); });
      // Certification microphones: rank 0, which holds every value as every
      // rank does, keeps their EPNL for the summary the command line prints.
      const bool certifying = rank == 0 && HasCertificationMicrophones(rc);
      std::vector<ExposureSink*> sinks = outputs.pointers;
      if (certifying) sinks.push_back(&certification);
      // Every rank holds every value, so every rank settles K alike.
      FlyoverOptions flyover;
      flyover.settle_sel_a = req.settle_flyover_harmonics;
      RunFlyover(rc, req.options, sinks, &summary, outputs.control, flyover);
      if (certifying) result.certification_report = certification.Report();
    });
    // As in RunDistributed: every rank failed alike; the destructors remove
    // the temporary files.
  }
  if (result.failure.code != 0) return result;
  result.summary = summary.evaluation;
  const RankShares r = ReduceShares(comm, timings);
  if (rank == 0) result.summary_line = RootSummaryLine(summary, start, ranks, req.schedule, r);
  return result;
}

// As RootExposureSink, for an operations run's sinks.
class RootOperationsSink final : public OperationsSink {
 public:
  RootOperationsSink(MPI_Comm comm, std::unique_ptr<OperationsSink> inner, Timings& timings)
      : comm_(comm), inner_(std::move(inner)), timings_(timings) {}
  void BeginSet(const ObserverSet& set) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.BeginSet(set); });
  }
  void WriteBlock(const OperationsBlock& block) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.WriteBlock(block); });
  }
  void Finish(const OperationsSummary& summary) override {
    OnRoot(comm_, inner_, timings_, [&](auto& inner) { inner.Finish(summary); });
    inner_.reset();
  }

 private:
  MPI_Comm comm_;
  std::unique_ptr<OperationsSink> inner_;
  Timings& timings_;
};

// An operations file through RunOperations on every rank: each flight's
// hub-relative points shared out by the scheduler as a flyover's are, every
// rank summing the same day; rank 0 writes the files.
RunResult RunOperationsOnRanks(MPI_Comm comm, const RunRequest& req, double start) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  RunResult result;
  result.root = rank == 0;
  result.flyover = true;
  std::unique_ptr<OperationsStudy> study;
  result.failure = Agree(comm, CaptureFailure([&] {
    req.options.Validate();
    if (req.report) throw InputError(req.case_path + ": --report: expected -o or --csv with an operations file");
    study = std::make_unique<OperationsStudy>(ReadOperations(req.case_path));
    if (rank == 0)
      for (const std::string& w : study->warnings) std::cerr << "heron: warning: " << w << "\n";
  }));
  if (result.failure.code != 0) return result;
  Timings timings;
  OperationsSummary summary;
  {
    RootOutputs<OperationsSink> outputs;
    result.failure = CaptureFailure([&] {
      const std::vector<OperationsColumn> columns = OperationsColumns(*study, req.per_operation);
      outputs.Make<RootOperationsSink>(
          comm, req, timings,
          [&] {
            return std::make_unique<OperationsHdf5Sink>(req.hdf5_path, *study, req.options, columns, req.history,
                                                        req.compression);
          },
          [&] { return std::make_unique<OperationsCsvSink>(req.csv_path, columns); });
      OperationsOptions operations;
      operations.per_operation = req.per_operation;
      operations.flyover.settle_sel_a = req.settle_flyover_harmonics;  // every rank holds every value: K alike
      RunOperations(*study, req.options, outputs.pointers, &summary, outputs.control, operations);
    });
  }
  if (result.failure.code != 0) return result;
  result.summary.convergence = summary.convergence;
  const RankShares r = ReduceShares(comm, timings);
  if (rank == 0) result.summary_line = RootSummaryLine(summary, start, ranks, req.schedule, r);
  return result;
}

}  // namespace

const char* ToString(Schedule schedule) { return schedule == Schedule::kStatic ? "static" : "dynamic"; }

RunResult RunDistributed(const RunRequest& req) {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const double start = Now();
  RunResult result;
  result.root = rank == 0;

  // Every rank reads and validates the case and runs Phase I (deterministic:
  // no communication needed); all fail alike on a bad case.
  if (IsOperationsFile(req.case_path)) return RunOperationsOnRanks(comm, req, start);
  std::unique_ptr<Case> rotor_case;
  result.failure = Agree(comm, CaptureFailure([&] {
    req.options.Validate();
    rotor_case = std::make_unique<Case>(LoadCase(req.case_path));
    if (rotor_case->flight) CheckFlyoverOutputs(*rotor_case, req.report);
    if (rank == 0)
      for (const std::string& w : rotor_case->warnings) std::cerr << "heron: warning: " << w << "\n";
  }));
  if (result.failure.code != 0) return result;
  const Case& rc = *rotor_case;
  if (rc.flight) return RunFlyoverOnRanks(comm, req, rc, start);

  Timings timings;
  const MpiParallelFile parallel(comm);
  std::unique_ptr<DistributedScheduler> scheduler;
  std::vector<std::unique_ptr<Sink>> sinks;
  Summary summary;
  result.failure = CaptureFailure([&] {
    // Creating the file is collective: a rank that fails there has failed
    // in a collective call, which the others have completed or abandoned
    // alike.
    Agreed(comm, [&] {
      if (!req.hdf5_path.empty()) {
        sinks.push_back(std::make_unique<CollectiveSink>(
            comm,
            std::make_unique<Hdf5Sink>(req.hdf5_path, rc, req.options, req.history,
                                       Hdf5Options{req.compression, &parallel}),
            timings));
      }
    });
    scheduler = std::make_unique<DistributedScheduler>(comm, req.schedule, req.options.threads, timings);
    if (!req.csv_path.empty()) {
      std::unique_ptr<Sink> csv;
      Agreed(comm, [&] {
        if (rank == 0) csv = std::make_unique<CsvSink>(req.csv_path);
      });
      sinks.push_back(std::make_unique<GatheringSink>(comm, std::move(csv), false, *scheduler, timings));
    }
    if (req.report) {
      std::unique_ptr<Sink> report;
      if (rank == 0) report = std::make_unique<ReportSink>(rc, std::cout);
      sinks.push_back(std::make_unique<GatheringSink>(comm, std::move(report), true, *scheduler, timings));
    }
    std::vector<Sink*> pointers;
    for (const auto& s : sinks) pointers.push_back(s.get());
    RunControl control;
    control.scheduler = scheduler.get();
    RunCase(rc, req.options, pointers, &summary, control);
    if (rank == 0) std::cout.flush();
  });
  // On a failure every rank has thrown the same agreed failure at the same
  // step; the sinks' destructors (the HDF5 file's collective close, on every
  // rank alike) remove the temporary files.
  sinks.clear();
  scheduler.reset();
  if (result.failure.code != 0) return result;
  result.summary = summary;

  const RankShares shares = ReduceShares(comm, timings);
  if (rank == 0) {
    const double(&most)[4] = shares.most;
    const double(&sum)[4] = shares.sum;
    const unsigned long long fewest = shares.fewest, most_obs = shares.most_observers;
    const Summary& s = summary;
    const double total_s = Now() - start;
    char line[1024];
    std::snprintf(line, sizeof line,
                  "%s in %s, %s, %s, mode %s%s, %s, "
                  "%d MPI ranks x %s (%s kernels), schedule %s, phase I %.3f s (every rank), phase II %.3f s "
                  "(slowest rank; mean %.3f), I/O %.3f s (slowest), waiting %.3f s (slowest; mean %.3f), "
                  "work queue %.3f s (slowest), observers per rank %llu..%llu, total %.3f s, "
                  "%.0f observers/s overall",
                  Counted(s.observers, "observer").c_str(), Counted(s.sets, "set").c_str(),
                  Counted(s.rotors, "rotor").c_str(), Counted(s.groups, "group").c_str(), ToString(s.options.mode),
                  s.options.as_printed ? " (AS PRINTED)" : "", s.HarmonicsText().c_str(), ranks,
                  Counted(static_cast<std::size_t>(s.threads), "thread").c_str(), s.simd_level.c_str(),
                  ToString(req.schedule), s.phase_one_s, most[0], sum[0] / ranks, most[1], most[2], sum[2] / ranks,
                  most[3], fewest, most_obs, total_s, total_s > 0 ? s.observers / total_s : 0.0);
    result.summary_line = AppendRunNotes(line, s.propagation, s.terms);
  }
  return result;
}

}  // namespace heron::mpi
