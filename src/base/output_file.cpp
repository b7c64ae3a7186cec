// AtomicOutputFile and the signal cleanup of its temporary files.
//
// The table of live temporary files is a fixed array of slots whose state is
// a lock-free atomic int, so that the signal handler may walk it (it calls
// only atomic operations, unlink, rmdir, access, nanosleep, write and _exit,
// all async-signal-safe).
// A slot's path pointer is written before the slot is published as live and
// stays valid until the owner has taken the slot back; the owner can take it
// back only while no handler is using it (the handler claims a slot before
// reading its path and never gives it back: it ends the process).

#include "heron/base/output_file.hpp"

#include "base/test_hold.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

namespace heron {
namespace {

enum SlotState : int { kFree = 0, kClaimed = 1, kLive = 2, kCleaning = 3 };

struct Slot {
  std::atomic<int> state{kFree};
  const char* path = nullptr;  // valid while state is kLive or kCleaning
  // A scratch directory (ScratchDirectory) rather than a file: the handler
  // unlinks <path>/<i><suffix> for i < files, then removes the directory.
  bool directory = false;
  // The process that made the directory: only its handler removes it
  // (see CleanupAndExit).
  bool owner = false;
  unsigned long files = 0;
  const char* suffix = nullptr;
};

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

// More than enough: heron has at most two outputs (HDF5, CSV) open at once.
constexpr int kSlots = 64;
Slot g_slots[kSlots];
std::atomic<int> g_exiting{0};            // set first thing by the handler
std::atomic<unsigned long> g_sequence{0};  // the <n> of <target>.tmp.<pid>.<n>

// Never returns: the signal handler, running on some thread, is about to
// _exit the process.
[[noreturn]] void WaitForExit() {
  for (;;) ::pause();
}

int Register(const char* path, bool directory = false, bool owner = false, unsigned long files = 0,
             const char* suffix = nullptr) {
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (g_slots[i].state.compare_exchange_strong(expected, kClaimed)) {
      g_slots[i].path = path;
      g_slots[i].directory = directory;
      g_slots[i].owner = owner;
      g_slots[i].files = files;
      g_slots[i].suffix = suffix;
      g_slots[i].state.store(kLive);
      return i;
    }
  }
  return -1;
}

void Unregister(int slot) {
  if (slot < 0) return;
  int expected = kLive;
  if (!g_slots[slot].state.compare_exchange_strong(expected, kFree)) {
    // kCleaning: the handler holds the path; it is ending the process.
    WaitForExit();
  }
}

std::string ErrnoText(int error) { return std::strerror(error); }

// The directory part of `path` ("." for a bare file name).
std::string DirectoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

void WriteAll(const char* text, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, size);
    if (n <= 0) return;
    text += n;
    size -= static_cast<std::size_t>(n);
  }
}

// <directory>/<i><suffix> into `out` (PATH_MAX bytes), without allocating;
// false when it does not fit.
bool NumberedPath(char* out, std::size_t size, const char* directory, unsigned long i, const char* suffix) {
  std::size_t n = 0;
  const auto put = [&](const char* s) {
    while (*s != '\0') {
      if (n + 1 >= size) return false;
      out[n++] = *s++;
    }
    return true;
  };
  char digits[24];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + i % 10);
    i /= 10;
  } while (i > 0);
  if (!put(directory) || !put("/")) return false;
  while (d > 0) {
    if (n + 1 >= size) return false;
    out[n++] = digits[--d];
  }
  if (!put(suffix)) return false;
  out[n] = '\0';
  return true;
}

// How long a handler waits for the other processes sharing a scratch
// directory (MPI ranks) to clean up: in steps of kNapNs, at most 2 s.
constexpr long kNapNs = 2'000'000;
constexpr int kNaps = 1000;

void Nap() {
  struct timespec t {0, kNapNs};
  ::nanosleep(&t, nullptr);
}

// Unlinks <path>/<i><suffix> for i < files; the number removed.
int UnlinkNumbered(const Slot& slot) {
  int removed = 0;
  char path[4096];
  for (unsigned long i = 0; i < slot.files; ++i) {
    if (NumberedPath(path, sizeof path, slot.path, i, slot.suffix) && ::unlink(path) == 0) ++removed;
  }
  return removed;
}

// A scratch directory is shared by every MPI rank, each with its own
// temporary files in it, and a job launcher (mpirun) sends SIGTERM to every
// rank and then SIGKILL to every rank as soon as the first one has exited.
// So no handler may end its process while another rank may still have files
// to remove: the owner (rank 0) removes the directory once it is empty,
// waiting for the other ranks' handlers to remove their files, and the other
// ranks wait until the owner has removed it (the owner's own files, a
// sweep's merged output among them, are gone by then). Each wait is bounded
// (kNaps): a process that never runs its handler delays the others, it
// cannot keep them.
int RemoveDirectory(const Slot& slot) {
  int removed = UnlinkNumbered(slot);
  if (slot.owner) {
    for (int k = 0;; ++k) {
      if (::rmdir(slot.path) == 0) return removed + 1;
      if ((errno != ENOTEMPTY && errno != EEXIST) || k == kNaps) return removed;
      Nap();
      removed += UnlinkNumbered(slot);  // a case a rank committed meanwhile
    }
  }
  for (int k = 0; k < kNaps; ++k) {
    if (::access(slot.path, F_OK) != 0 && errno == ENOENT) return removed;
    Nap();
  }
  if (::rmdir(slot.path) == 0) ++removed;  // the owner never did
  return removed;
}

extern "C" void CleanupAndExit(int sig) {
  g_exiting.store(1);
  int removed = 0;
  // Files first (a scratch directory's temporary files among them), then
  // the scratch directories (RemoveDirectory).
  for (const bool directories : {false, true}) {
    for (Slot& slot : g_slots) {
      if (slot.state.load() != kLive || slot.directory != directories) continue;
      int expected = kLive;
      if (!slot.state.compare_exchange_strong(expected, kCleaning)) continue;
      if (!directories) {
        if (::unlink(slot.path) == 0) ++removed;
        continue;
      }
      removed += RemoveDirectory(slot);
    }
  }
  // "heron: interrupted by signal NN; removed N temporary output file(s) or
  // directories\n",
  // formatted without stdio.
  char line[96];
  std::size_t n = 0;
  const auto put = [&](const char* s) {
    while (*s != '\0' && n < sizeof line) line[n++] = *s++;
  };
  const auto put_int = [&](int v) {
    char digits[12];
    int d = 0;
    do {
      digits[d++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v > 0 && d < 12);
    while (d > 0 && n < sizeof line) line[n++] = digits[--d];
  };
  put("heron: interrupted by signal ");
  put_int(sig);
  put("; removed ");
  put_int(removed);
  put(" temporary output file(s) or directories\n");
  WriteAll(line, n);
  ::_exit(128 + sig);
}

}  // namespace

void ThrowCannotWrite(const std::string& target, const std::string& reason) {
  throw std::runtime_error("cannot write " + target + ": " + reason);
}

AtomicOutputFile::AtomicOutputFile(std::string target) : target_(std::move(target)) {
  temp_ = target_ + ".tmp." + std::to_string(::getpid()) + "." +
          std::to_string(g_sequence.fetch_add(1));
  // Registered before it exists, so that no moment has an unlisted file.
  slot_ = Register(temp_.c_str());
  if (slot_ < 0) {
    throw std::runtime_error("cannot write " + target_ + ": too many output files open at once");
  }
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int error = errno;
    Unregister(slot_);
    slot_ = -1;
    throw std::runtime_error("cannot write " + target_ + ": cannot create " + temp_ + ": " +
                             ErrnoText(error));
  }
  ::close(fd);
  // A handler that started before the file existed may have missed it.
  if (g_exiting.load() != 0) {
    ::unlink(temp_.c_str());
    WaitForExit();
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) ::unlink(temp_.c_str());  // unlink first, then leave the table
  Unregister(slot_);
}

void AtomicOutputFile::Commit() {
  if (committed_) return;
  HoldIfAsked("commit");
  // Data on disk before the name: after a crash the target is either the old
  // file or the whole new one.
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error("cannot write " + target_ + ": cannot reopen " + temp_ + ": " +
                             ErrnoText(errno));
  }
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    throw std::runtime_error("cannot write " + target_ + ": " + ErrnoText(error));
  }
  ::close(fd);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error("cannot write " + target_ + ": cannot rename " + temp_ +
                             " onto it: " + ErrnoText(errno));
  }
  committed_ = true;
  Unregister(slot_);
  slot_ = -1;
  // The new directory entry itself; best effort (not every file system
  // lets a directory be opened or synced).
  const int dir = ::open(DirectoryOf(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

ScratchDirectory::ScratchDirectory(std::string target, std::string path, std::size_t files, std::string suffix,
                                   bool create)
    : path_(std::move(path)), suffix_(std::move(suffix)), files_(files), owner_(create) {
  // Registered before it exists, as for AtomicOutputFile.
  slot_ = Register(path_.c_str(), true, create, files_, suffix_.c_str());
  if (slot_ < 0) {
    throw std::runtime_error("cannot write " + target + ": too many output files open at once");
  }
  if (create && ::mkdir(path_.c_str(), 0777) != 0) {
    const int error = errno;
    Unregister(slot_);
    slot_ = -1;
    owner_ = false;
    throw std::runtime_error("cannot write " + target + ": cannot create " + path_ + ": " + ErrnoText(error));
  }
  if (g_exiting.load() != 0) {
    if (create) ::rmdir(path_.c_str());
    WaitForExit();
  }
}

std::string ScratchDirectory::File(std::size_t i) const { return path_ + "/" + std::to_string(i) + suffix_; }

ScratchDirectory::~ScratchDirectory() {
  if (owner_) {
    for (std::size_t i = 0; i < files_; ++i) ::unlink(File(i).c_str());
    ::rmdir(path_.c_str());
  }
  Unregister(slot_);
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  const bool a_exists = ::stat(a.c_str(), &sa) == 0;
  const bool b_exists = ::stat(b.c_str(), &sb) == 0;
  if (a_exists && b_exists) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  if (a_exists != b_exists) return false;
  namespace fs = std::filesystem;
  std::error_code ea, eb;
  const fs::path aa = fs::absolute(a, ea).lexically_normal(), ab = fs::absolute(b, eb).lexically_normal();
  if (ea || eb) return false;
  const fs::path ca = fs::weakly_canonical(aa, ea), cb = fs::weakly_canonical(ab, eb);
  return ea || eb ? aa == ab : ca == cb;
}

void CheckWritable(const std::string& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw std::runtime_error("cannot write " + target + ": " + ErrnoText(EISDIR));
  }
  const AtomicOutputFile probe(target);  // created, and removed again here
}

void InstallSignalCleanup() {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0) continue;
    // A signal ignored when heron started (nohup, a background job of a
    // non-interactive shell) stays ignored, as the caller intended.
    if (old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = CleanupAndExit;
    sigfillset(&action.sa_mask);  // no second signal while cleaning up
    action.sa_flags = 0;
    ::sigaction(sig, &action, nullptr);
  }
}

}  // namespace heron
