// `heron sweep LIST [-o OUT.h5] ...`: the options; the sweep itself is
// heron::RunSweep (heron/sweep/sweep.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "heron/sweep/sweep.hpp"

namespace heron::cli {

struct SweepArguments {
  SweepRequest request;
  std::string mode = "exact";
};

void AddSweepOptions(CLI::App& sweep, SweepArguments& args);
int RunSweepCommand(SweepArguments& args, const std::string& history);

}  // namespace heron::cli
