// The checks every command makes of its output paths before it computes
// anything: no output may replace an input or another output, and every
// output must be writable where it is going.
#pragma once

#include <string>
#include <vector>

namespace heron::cli {

// A path the command line names, with what names it: "--csv", "the case
// file", "the case of flight.leg[1] (case.toml:12:8)".
struct NamedPath {
  std::string what;
  std::string path;
};

// Throws InputError (exit 2) naming both paths when an output is the same
// file as an input (heron::SameFile: the file itself, not its spelling) or
// two outputs are one file.
void CheckOutputPaths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// Throws std::runtime_error "cannot write PATH: reason" (exit 1) for the
// first output that could not be written at the end (heron::CheckWritable).
void CheckOutputsWritable(const std::vector<NamedPath>& outputs);

}  // namespace heron::cli
