#include "cli/flyover_command.hpp"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

#include "cli/output_checks.hpp"
#include "heron/base/error.hpp"
#include "heron/flyover/certification.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/flyover/history.hpp"
#include "heron/flyover/sound.hpp"

namespace heron::cli {

int RunFlyoverCommand(RunArguments& args, const Case& rotor_case, const std::string& history, bool default_output,
                      std::chrono::steady_clock::time_point start) {
  CheckFlyoverOutputs(rotor_case, args.report);
  // --history and --wav: checked before any output file is created.
  FlyoverOptions flyover;
  flyover.settle_sel_a = !args.harmonics_given;  // exact mode only (RunFlyover)
  std::unique_ptr<FlyoverHistoryCsvSink> history_csv;
  std::unique_ptr<FlyoverWavSink> wav;
  std::unique_ptr<FlyoverBandHistoryCsvSink> band_history;
  flyover.history.observers = CheckHistoryOutputs(args.case_path, rotor_case, args.HistoryOutputsAsked());
  CheckOutputsWritable(RunOutputs(args, default_output));
  std::vector<std::unique_ptr<ExposureSink>> owned;
  if (!args.hdf5_path.empty())
    owned.push_back(std::make_unique<FlyoverHdf5Sink>(args.hdf5_path, rotor_case, args.options, history,
                                                      args.compression));
  if (!args.csv_path.empty()) owned.push_back(std::make_unique<FlyoverCsvSink>(args.csv_path, rotor_case));
  if (!args.history_path.empty()) {
    history_csv = std::make_unique<FlyoverHistoryCsvSink>(args.history_path);
    flyover.history.sinks.push_back(history_csv.get());
  }
  if (!args.band_history_path.empty()) {
    band_history = std::make_unique<FlyoverBandHistoryCsvSink>(args.band_history_path);
    flyover.history.sinks.push_back(band_history.get());
  }
  if (!args.wav_path.empty()) {
    wav = std::make_unique<FlyoverWavSink>(args.wav_path);
    flyover.history.sinks.push_back(wav.get());
  }
  std::vector<ExposureSink*> sinks;
  for (const auto& sink : owned) sinks.push_back(sink.get());
  // Certification microphones: their EPNL and the flight's level, printed at the end.
  CertificationSummarySink certification(args.options.aircraft);
  const bool certifying = !args.quiet && HasCertificationMicrophones(rotor_case);
  if (certifying) sinks.push_back(&certification);
  // For tests and scripts: the chunk of the stream (outputs do not depend on it).
  if (const char* chunk = std::getenv("HERON_FLYOVER_CHUNK_POINTS"); chunk != nullptr && *chunk != '\0')
    flyover.chunk_points = std::strtoull(chunk, nullptr, 10);
  Progress progress(!args.quiet);
  RunControl control;
  control.progress = [&](std::size_t done, std::size_t total) { progress.Update(done, total); };
  FlyoverSummary summary;
  RunFlyover(rotor_case, args.options, sinks, &summary, control, flyover);
  progress.Done();
  for (const std::string& w : summary.warnings) std::cerr << "heron: warning: " << w << "\n";
  summary.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PrintEpilogue(default_output ? args.hdf5_path : "", args.options.as_printed, summary.BriefReport(),
                summary.evaluation.convergence.criterion);
  if (wav) std::cerr << "heron: " << wav->Description() << "\n";
  if (certifying) std::cerr << certification.Report();
  return ConvergenceStatus(args.options.mode, summary.evaluation.convergence);
}

}  // namespace heron::cli
