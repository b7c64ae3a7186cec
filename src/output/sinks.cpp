// A whole Footprint of the plain observer list through a sink, in one block.

#include <sstream>

#include "heron/output/sinks.hpp"

namespace heron {
namespace {

void WriteWhole(Sink& sink, const Case& rotor_case, const Footprint& footprint) {
  const ObserverSet points = PointsSet(rotor_case);
  const BlockLevels levels = ComputeLevels(footprint);
  sink.BeginSet(points, true);
  sink.WriteBlock({points, true, 0, 0, points.points, footprint, levels});
  sink.Finish(footprint.convergence);
}

}  // namespace

void WriteCsv(const Case& rotor_case, const Footprint& footprint, const std::string& path) {
  CsvSink sink(path);
  WriteWhole(sink, rotor_case, footprint);
}

void WriteHdf5(const Case& rotor_case, const Footprint& footprint, const std::string& path) {
  ModelOptions options;
  options.mode = footprint.mode;
  options.as_printed = footprint.as_printed;
  options.free_field = footprint.free_field;
  options.terms = footprint.terms;
  Hdf5Sink sink(path, rotor_case, options, "heron " + std::string(ProgramVersion()));
  WriteWhole(sink, rotor_case, footprint);
}

}  // namespace heron
