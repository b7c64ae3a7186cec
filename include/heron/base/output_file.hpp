// Output safety: every result file is written to a temporary file beside its
// target and renamed onto the target only when complete, so a reader never
// sees half a file and an existing target is replaced only by a whole one.
//
//   heron::InstallSignalCleanup();             // once, at the top of main()
//   heron::AtomicOutputFile out(path);         // creates <path>.tmp.<pid>.<n>
//   ... write everything to out.temp_path() and close it ...
//   out.Commit();                              // fsync + rename onto path
//   // leaving scope without Commit() (an exception) removes the temp file
//
// Live temporary files are kept in a fixed, process-wide table that an
// async-signal-safe handler can walk: after InstallSignalCleanup(), SIGINT,
// SIGTERM or SIGHUP unlinks every live temporary file (and the files of
// every live ScratchDirectory, then the directory), prints one line on
// stderr and ends the process with _exit(128 + signal).
#pragma once

#include <cstddef>
#include <string>

namespace heron {

// Throws std::runtime_error("cannot write TARGET: REASON"), the one form of
// every output's failure.
[[noreturn]] void ThrowCannotWrite(const std::string& target, const std::string& reason);

class AtomicOutputFile {
 public:
  // Creates the empty temporary file `<target>.tmp.<pid>.<n>` in the
  // target's directory (exclusively, mode 0666 & ~umask) and registers it
  // for signal cleanup. Throws std::runtime_error
  // "cannot write <target>: cannot create <temp>: <strerror>" when the
  // directory is missing, is not a directory or is not writable; nothing is
  // left behind then.
  explicit AtomicOutputFile(std::string target);
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;
  // Removes the temporary file unless Commit() succeeded.
  ~AtomicOutputFile();

  const std::string& target() const { return target_; }
  const std::string& temp_path() const { return temp_; }
  bool committed() const { return committed_; }

  // Flushes the temporary file to disk (fsync) and renames it onto the
  // target, replacing any existing file. Call it once, after the writer
  // has closed the file. Throws std::runtime_error naming the target and
  // the strerror text on failure; the temporary file is removed then (by
  // the destructor) and an existing target is left as it was.
  void Commit();

 private:
  std::string target_;
  std::string temp_;
  int slot_ = -1;  // index in the signal-cleanup table
  bool committed_ = false;
};

// A scratch directory for intermediate files that are merged into a target
// and then deleted (heron sweep's per-case files <path>/<i><suffix>, i <
// files). While it lives, SIGINT/SIGTERM/SIGHUP (after InstallSignalCleanup)
// unlink those files, after the process's own live temporary files, and then
// remove the directory if it is empty. Several processes (MPI ranks) may
// register the same directory: each one's handler removes what it can; the
// owner (the process that made it) removes the directory once the others
// have emptied it, and the others end only once it is gone (each wait
// bounded), so that a launcher that kills every process when the first one
// ends leaves nothing behind.
class ScratchDirectory {
 public:
  // create: make the directory (mode 0777 & ~umask; it must not exist) and
  // own it: the destructor then removes the numbered files and the
  // directory. Throws std::runtime_error "cannot write <target>: cannot
  // create <path>: <strerror>"; nothing is left behind then. Without
  // create: only registers a directory another process made.
  ScratchDirectory(std::string target, std::string path, std::size_t files, std::string suffix, bool create);
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory();

  const std::string& path() const { return path_; }
  // <path>/<i><suffix>
  std::string File(std::size_t i) const;

 private:
  std::string path_;
  std::string suffix_;
  std::size_t files_ = 0;
  bool owner_ = false;
  int slot_ = -1;
};

// Whether two paths name one file: the same device and inode when both
// exist, else the same canonical path (so "./a" and "a" are one file, and a
// link is the file it points to).
bool SameFile(const std::string& a, const std::string& b);

// Checks, before any work, that `target` can be written at the end: throws
// std::runtime_error "cannot write <target>: <reason>" when it is a
// directory, or when its directory is missing, not a directory or not
// writable (found by creating and removing the temporary file an
// AtomicOutputFile would create, so the reason is the one a run would meet).
void CheckWritable(const std::string& target);

// Installs the SIGINT/SIGTERM/SIGHUP handler that removes every live
// temporary file of AtomicOutputFile and exits with status 128 + signal.
// Call once in main(), before any output file is opened. Idempotent.
void InstallSignalCleanup();

}  // namespace heron
