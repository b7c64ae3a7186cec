#include "heron/base/memory.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc systems, before it is tested

// In the MPI build too. It was once left out there because a SIGTERM during
// an np 2 sweep left a scratch directory behind; the cause was not these
// settings but mpirun, which sends SIGKILL to every rank as soon as the first
// one has exited, so a rank still in its signal handler died with its files
// in place (the settings only moved the timing). The handlers now wait for
// one another (src/base/output_file.cpp, RemoveDirectory).
#if defined(__GLIBC__)
#define HERON_RETAIN_FREED_MEMORY 1
#include <malloc.h>
#endif

namespace heron {

void RetainFreedMemory() {
#if defined(HERON_RETAIN_FREED_MEMORY)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest allowed value
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace heron
