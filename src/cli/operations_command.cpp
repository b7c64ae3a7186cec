#include "cli/operations_command.hpp"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

#include "cli/output_checks.hpp"
#include "heron/base/error.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/operations/operations.hpp"

namespace heron::cli {

namespace {

std::vector<NamedPath> StudyInputs(const std::string& path, const OperationsStudy& study) {
  std::vector<NamedPath> inputs{{"the operations file", path}};
  for (const Operation& op : study.operations) inputs.push_back({"the case of operation " + op.name, op.case_path});
  return inputs;
}

}  // namespace

std::vector<NamedPath> OperationsInputs(const std::string& path) { return StudyInputs(path, ReadOperations(path)); }

int RunOperationsCommand(RunArguments& args, const std::string& history, bool default_output,
                         std::chrono::steady_clock::time_point start) {
  CheckOperationsOutputs(args.case_path, args.report, args.HistoryOutputsAsked());
  CheckAircraftOption(args.options, args.case_path, nullptr);
  const OperationsStudy study = ReadOperations(args.case_path);
  for (const std::string& w : study.warnings) std::cerr << "heron: warning: " << w << "\n";
  CheckOutputPaths(StudyInputs(args.case_path, study), RunOutputs(args, default_output));
  CheckOutputsWritable(RunOutputs(args, default_output));
  const std::vector<OperationsColumn> columns = OperationsColumns(study, args.per_operation);
  std::vector<std::unique_ptr<OperationsSink>> owned;
  if (!args.hdf5_path.empty())
    owned.push_back(std::make_unique<OperationsHdf5Sink>(args.hdf5_path, study, args.options, columns, history,
                                                         args.compression));
  if (!args.csv_path.empty()) owned.push_back(std::make_unique<OperationsCsvSink>(args.csv_path, columns));
  std::vector<OperationsSink*> sinks;
  for (const auto& sink : owned) sinks.push_back(sink.get());
  OperationsOptions operations;
  operations.per_operation = args.per_operation;
  operations.flyover.settle_sel_a = !args.harmonics_given;  // exact mode only (RunFlyover)
  if (const char* chunk = std::getenv("HERON_FLYOVER_CHUNK_POINTS"); chunk != nullptr && *chunk != '\0')
    operations.flyover.chunk_points = std::strtoull(chunk, nullptr, 10);
  OperationsSummary summary;
  RunOperations(study, args.options, sinks, &summary, {}, operations);
  for (const std::string& w : summary.warnings) std::cerr << "heron: warning: " << w << "\n";
  if (!args.quiet)
    for (const std::string& line : summary.flight_reports) std::cerr << "heron: flight " << line << "\n";
  summary.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PrintEpilogue(default_output ? args.hdf5_path : "", args.options.as_printed, summary.BriefReport(),
                summary.convergence.criterion);
  return ConvergenceStatus(args.options.mode, summary.convergence);
}

}  // namespace heron::cli
