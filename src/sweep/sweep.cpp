// `heron sweep`: see include/heron/sweep/sweep.hpp.

#include "heron/loads/case_loads.hpp"
#include "heron/sweep/sweep.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "output/hdf5/handle.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/base/error.hpp"
#include "heron/base/output_file.hpp"
#include "heron/case/case.hpp"
#include "heron/sweep/processes.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/run/run.hpp"
#include "heron/source/phase_one.hpp"
#include "heron/output/sinks.hpp"

namespace heron {
namespace {

namespace fs = std::filesystem;

struct SweepCase {
  std::string path;  // as opened (LIST's directory joined)
  std::string name;  // group name: the file's stem
};

std::vector<SweepCase> ReadSweepList(const std::string& list_path) {
  std::ifstream in(list_path);
  if (!in) throw InputError(list_path + ": cannot open the sweep list");
  const fs::path base = fs::path(list_path).parent_path();
  std::vector<std::pair<std::string, std::string>> entries;  // file, where
  if (fs::path(list_path).extension() == ".toml") {
    toml::table table;
    try {
      table = toml::parse_file(list_path);
    } catch (const toml::parse_error& e) {
      std::ostringstream where;
      where << list_path << ":" << e.source().begin.line << ":" << e.source().begin.column;
      throw InputError(where.str() + ": " + std::string(e.description()));
    }
    for (const auto& [key, value] : table) {
      if (key.str() != "cases") throw InputError(list_path + ": unknown key '" + std::string(key.str()) + "' (a sweep file has only cases = [...])");
    }
    const toml::array* cases = table["cases"].as_array();
    if (cases == nullptr) throw InputError(list_path + ": cases: expected an array of case file names");
    for (std::size_t i = 0; i < cases->size(); ++i) {
      const auto* text = (*cases)[i].as_string();
      const std::string where = list_path + ": cases[" + std::to_string(i) + "]";
      if (text == nullptr) throw InputError(where + ": expected a case file name (a string)");
      entries.emplace_back(text->get(), where);
    }
  } else {
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      const auto last = line.find_last_not_of(" \t\r");
      entries.emplace_back(line.substr(first, last - first + 1), list_path + ":" + std::to_string(number));
    }
  }
  if (entries.empty()) throw InputError(list_path + ": the sweep list names no case files");
  std::vector<SweepCase> cases;
  std::set<std::string> names;
  for (const auto& [file, where] : entries) {
    SweepCase c;
    c.path = (fs::path(file).is_absolute() ? fs::path(file) : base / file).string();
    c.name = fs::path(file).stem().string();
    if (c.name.empty() || c.name.find('/') != std::string::npos || c.name == ".")
      throw InputError(where + ": '" + file + "' has no usable file stem for a group name");
    if (!names.insert(c.name).second)
      throw InputError(where + ": a second case named '" + c.name + "' (group names are the file stems; rename one)");
    cases.push_back(c);
  }
  return cases;
}

// Copying a case file into a group of the sweep file.
// H5Ocopy copies the raw (compressed) chunks and the attributes, but not the
// object references inside the vlen attributes of dimension scales
// (DIMENSION_LIST, REFERENCE_LIST): those come out dangling. They are
// deleted in the copy and the scales re-attached as in the source.

using Hid = Hdf5Handle;

hid_t Check(hid_t result, const std::string& what) { return Hdf5Checker{}.Check(result, what); }

// A dimension scale and, in the order they were attached (the order of its
// REFERENCE_LIST), the datasets and dimensions it is attached to; paths are
// below the case file's root.
struct ScaleUse {
  std::string scale;
  std::vector<std::pair<std::string, unsigned>> uses;
};

std::string NameOf(hid_t object) {
  char path[1024];
  const ssize_t n = H5Iget_name(object, path, sizeof path);
  if (n <= 0 || static_cast<std::size_t>(n) >= sizeof path) throw std::runtime_error("cannot name an object");
  return path + 1;  // drop the leading "/"
}

std::vector<ScaleUse> ScaleUses(hid_t file) {
  std::vector<std::string> scales;
  auto callback = [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type != H5O_TYPE_DATASET) return 0;
    const hid_t set = H5Dopen2(root, name, H5P_DEFAULT);
    if (set < 0) return -1;
    if (H5DSis_scale(set) > 0 && H5Aexists(set, "REFERENCE_LIST") > 0)
      static_cast<std::vector<std::string>*>(data)->push_back(name);
    H5Dclose(set);
    return 0;
  };
  Check(H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC, callback, &scales), "cannot read the dimension scales");
  struct Entry {
    hobj_ref_t ref;
    int dimension;
  };
  const Hid type{Check(H5Tcreate(H5T_COMPOUND, sizeof(Entry)), "compound type"), H5Tclose};
  Check(H5Tinsert(type, "dataset", HOFFSET(Entry, ref), H5T_STD_REF_OBJ), "compound type");
  Check(H5Tinsert(type, "dimension", HOFFSET(Entry, dimension), H5T_NATIVE_INT), "compound type");
  std::vector<ScaleUse> result;
  for (const std::string& name : scales) {
    const Hid set{Check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), name), H5Dclose};
    const Hid attribute{Check(H5Aopen(set, "REFERENCE_LIST", H5P_DEFAULT), name), H5Aclose};
    const Hid space{Check(H5Aget_space(attribute), name), H5Sclose};
    std::vector<Entry> entries(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    Check(H5Aread(attribute, type, entries.data()), name + ": REFERENCE_LIST");
    ScaleUse use{name, {}};
    for (const Entry& e : entries) {
      const Hid target{Check(H5Rdereference2(set, H5P_DEFAULT, H5R_OBJECT, &e.ref), name), H5Oclose};
      use.uses.emplace_back(NameOf(target), static_cast<unsigned>(e.dimension));
    }
    result.push_back(use);
  }
  return result;
}

void CopyCase(hid_t target, const std::string& case_file, const std::string& name, const std::string& what) {
  const Hid source{Check(H5Fopen(case_file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), what + ": open " + case_file),
                   H5Fclose};
  const std::vector<ScaleUse> scales = ScaleUses(source);
  Check(H5Ocopy(source, "/", target, name.c_str(), H5P_DEFAULT, H5P_DEFAULT), what + ": copy");
  const Hid group{Check(H5Gopen2(target, name.c_str(), H5P_DEFAULT), what), H5Gclose};
  auto open = [&](const std::string& path) {
    return Hid{Check(H5Dopen2(group, path.c_str(), H5P_DEFAULT), what + ": " + path), H5Dclose};
  };
  // The dangling references go first, then the scales are attached again in
  // the source's order, so that the copy's reference lists match it.
  std::set<std::string> attached;
  for (const ScaleUse& s : scales) {
    const Hid scale = open(s.scale);
    Check(H5Adelete(scale, "REFERENCE_LIST"), what + ": " + s.scale);
    for (const auto& [dataset, dim] : s.uses) attached.insert(dataset);
  }
  for (const std::string& dataset : attached) {
    const Hid set = open(dataset);
    if (H5Aexists(set, "DIMENSION_LIST") > 0) Check(H5Adelete(set, "DIMENSION_LIST"), what + ": " + dataset);
  }
  for (const ScaleUse& s : scales) {
    const Hid scale = open(s.scale);
    for (const auto& [dataset, dim] : s.uses) {
      const Hid set = open(dataset);
      Check(H5DSattach_scale(set, scale, dim), what + ": attach " + s.scale + " to " + dataset);
    }
  }
}

void StringAttribute(hid_t obj, const char* name, const std::string& value, const std::string& what) {
  Hdf5Checker(what).WriteStringAttribute(obj, name, value);
}

// Rank 0: the sweep file from the cases' files, in list order.
void MergeCases(const std::string& target, const std::string& list_path, const std::vector<SweepCase>& cases,
                const std::vector<std::string>& files, const std::string& history) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string what = "cannot write " + target;
  AtomicOutputFile output(target);
  {
    const Hid fapl{Check(H5Pcreate(H5P_FILE_ACCESS), what), H5Pclose};
    Check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), what);
    const Hid file{Check(H5Fcreate(output.temp_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), what + ": create"),
                   H5Fclose};
    std::string names;
    for (const SweepCase& c : cases) names += (names.empty() ? "" : ",") + c.name;
    StringAttribute(file, "Conventions", "CF-1.8", what);
    StringAttribute(file, "title", "heron sweep of " + std::to_string(cases.size()) + " cases (" + list_path + ")", what);
    StringAttribute(file, "source", std::string("heron ") + ProgramVersion(), what);
    StringAttribute(file, "history", history, what);
    StringAttribute(file, "program", "heron", what);
    StringAttribute(file, "version", ProgramVersion(), what);
    StringAttribute(file, "sweep_file", list_path, what);
    StringAttribute(file, "cases", names, what);
    for (std::size_t i = 0; i < cases.size(); ++i) CopyCase(file, files[i], cases[i].name, what + ": case " + cases[i].name);
    Check(H5Fflush(file, H5F_SCOPE_GLOBAL), what + ": flush");
  }
  output.Commit();
}

}  // namespace

int RunSweep(const SweepRequest& request) {
  SweepRequest args = request;
  const std::string& history = args.history;
  const auto start = std::chrono::steady_clock::now();
  const OneProcess alone;
  const Processes& processes = args.processes != nullptr ? *args.processes : alone;
  const int rank = processes.rank(), ranks = processes.size();
  auto agree = [&](const Failure& f) { return processes.Agree(f); };
  auto fail = [&](const Failure& f) {
    if (rank == 0) std::cerr << "heron: error: " << f.message << "\n";
    return f.code;
  };
  if (const Failure f = CaptureFailure([&] { args.options.Validate(); }); f.code != 0) return fail(f);
  if (args.hdf5_path.empty()) args.hdf5_path = fs::path(args.list_path).stem().string() + ".h5";

  std::vector<SweepCase> cases;
  std::string work;  // temporary directory beside the output, for the cases' files
  // The directory and its files <i>.h5 are removed on every exit path, and
  // by the signal handler on SIGINT/SIGTERM/SIGHUP (on every rank that
  // registered it), so an interrupted sweep leaves nothing beside OUT.h5.
  std::unique_ptr<ScratchDirectory> scratch;
  // Every rank lists the directory in its signal-cleanup table before rank 0
  // makes it, and leaves the table only after rank 0 has removed it: a
  // rank's signal handler waits for rank 0's while the directory is there
  // (src/base/output_file.cpp, RemoveDirectory), so that no rank ends (and the
  // launcher kills the others) while rank 0 still has files to remove.
  Failure failure = CaptureFailure([&] {
    cases = ReadSweepList(args.list_path);
    // No case file is the output (the files themselves, not their
    // spellings): refused before any case is read or computed.
    const std::string output_option = request.hdf5_path.empty() ? "the default output" : "-o";
    for (const SweepCase& c : cases) {
      if (SameFile(args.hdf5_path, c.path)) {
        ThrowInputError(output_option + " " + args.hdf5_path, "", "an output path other than the inputs",
                        "case " + c.name + " " + c.path + " of the sweep list " + args.list_path +
                            " (the same file)");
      }
    }
    if (rank == 0) {
      const fs::path dir = fs::path(args.hdf5_path).parent_path();
      work = ((dir.empty() ? fs::path(".") : dir) /
              (fs::path(args.hdf5_path).filename().string() + ".sweep." + std::to_string(::getpid())))
                 .string();
    }
  });
  if (const Failure f = agree(failure); f.code != 0) return fail(f);
  processes.Broadcast(work);
  failure = CaptureFailure([&] {
    if (rank != 0) scratch = std::make_unique<ScratchDirectory>(args.hdf5_path, work, cases.size(), ".h5", false);
  });
  if (const Failure f = agree(failure); f.code != 0) {
    scratch.reset();
    return fail(f);
  }
  failure = CaptureFailure([&] {
    if (rank == 0) scratch = std::make_unique<ScratchDirectory>(args.hdf5_path, work, cases.size(), ".h5", true);
  });
  if (const Failure f = agree(failure); f.code != 0) {
    scratch.reset();
    return fail(f);
  }
  std::vector<std::string> files;
  for (std::size_t i = 0; i < cases.size(); ++i) files.push_back(scratch->File(i));
  // Rank 0 owns the directory: resetting it removes the files and the
  // directory there; elsewhere it only leaves the signal-cleanup table, once
  // rank 0 has done so (and merged: cleanup follows MergeCases).
  auto cleanup = [&] {
    if (rank == 0) scratch.reset();
    processes.Barrier();
    scratch.reset();
  };

  // Every case is read and checked against the options before any is
  // computed, so a bad case late in the list costs no computation.
  std::vector<Case> read(cases.size());
  failure = CaptureFailure([&] {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      try {
        read[i] = LoadCase(cases[i].path);
        ResolveTerms(read[i], args.options);
        if (args.options.mode == Mode::kHeron1) ValidateForHeron1(read[i]);
        CheckAircraftOption(args.options, cases[i].path, &read[i]);
        if (read[i].flight) {
          CheckFlyoverOutputs(read[i], false);
          // A leg's own case file is an input of the sweep too.
          for (const FlightStage& stage : read[i].flight->stages) {
            if (stage.state && SameFile(args.hdf5_path, stage.state->source_name)) {
              ThrowInputError((request.hdf5_path.empty() ? "the default output " : "-o ") + args.hdf5_path, "",
                              "an output path other than the inputs",
                              "the case file " + stage.state->source_name + " of " + stage.origin +
                                  " (the same file)");
            }
          }
        }
      } catch (const InputError& e) {
        throw InputError("case " + cases[i].name + ": " + e.what());
      }
    }
  });
  if (const Failure f = agree(failure); f.code != 0) {
    cleanup();
    return fail(f);
  }

  const ThreadScope threads(args.options.threads);
  std::size_t observers = 0;
  unsigned long long not_converged = 0;  // cases whose criterion failed
  // Rounds of `ranks` cases: case i on rank i mod P; the ranks agree after
  // each round, so one bad case stops the sweep with one message.
  for (std::size_t round = 0; round * ranks < cases.size(); ++round) {
    const std::size_t i = round * ranks + rank;
    failure = CaptureFailure([&] {
      if (i >= cases.size()) return;
      const auto t0 = std::chrono::steady_clock::now();
      const Case& rc = read[i];
      for (const std::string& w : rc.warnings) std::fprintf(stderr, "heron: warning: %s\n", w.c_str());
      ConvergenceSummary c;
      std::size_t n = 0;
      if (rc.flight) {
        // A flyover case as `heron run -o` writes it: exposure of the fixed
        // observers along the path.
        FlyoverHdf5Sink writer(files[i], rc, args.options, history, args.compression);
        ExposureSink* sinks[] = {&writer};
        FlyoverSummary summary;
        FlyoverOptions flyover;
        flyover.settle_sel_a = args.settle_flyover_harmonics;
        RunFlyover(rc, args.options, sinks, &summary, {}, flyover);
        for (const std::string& w : summary.warnings)
          std::fprintf(stderr, "heron: warning: case %s: %s\n", cases[i].name.c_str(), w.c_str());
        c = summary.evaluation.convergence;
        n = summary.observers;
      } else {
        Hdf5Sink writer(files[i], rc, args.options, history, Hdf5Options{args.compression, nullptr});
        Sink* sinks[] = {&writer};
        Summary summary;
        RunCase(rc, args.options, sinks, &summary);
        c = summary.convergence;
        n = summary.observers;
      }
      observers += n;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!args.quiet) {
        std::fprintf(stderr, "heron: sweep: case %zu/%zu %s: %zu observers, %.3f s%s%s\n", i + 1, cases.size(),
                     cases[i].name.c_str(), n, s, ranks > 1 ? ", rank " : "",
                     ranks > 1 ? std::to_string(rank).c_str() : "");
      }
      if (!Converged(args.options.mode, c)) {
        ++not_converged;
        std::fprintf(stderr, "heron: sweep: case %s: %s\n", cases[i].name.c_str(), c.criterion.c_str());
      }
    });
    if (!failure.message.empty() && i < cases.size()) failure.message = "case " + cases[i].name + ": " + failure.message;
    if (const Failure f = agree(failure); f.code != 0) {
      cleanup();
      return fail(f);
    }
  }
  failure = CaptureFailure([&] {
    if (rank == 0) MergeCases(args.hdf5_path, args.list_path, cases, files, history);
  });
  cleanup();
  if (const Failure f = agree(failure); f.code != 0) return fail(f);
  const unsigned long long total = processes.Sum(observers);
  not_converged = processes.Sum(not_converged);
  if (rank == 0) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "heron: sweep: %zu cases, %llu observers, %d rank(s) x %d threads, total %.3f s -> %s\n",
                 cases.size(), total, ranks, threads.threads(), s, args.hdf5_path.c_str());
    if (not_converged > 0)
      std::fprintf(stderr, "heron: error: %llu case(s) did not meet the convergence criterion (exit status 3)\n",
                   not_converged);
  }
  return not_converged > 0 ? kNotConvergedStatus : 0;
}

}  // namespace heron
