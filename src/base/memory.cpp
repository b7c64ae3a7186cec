#include "heron/base/memory.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc systems, before it is tested

// Not in the MPI build: there, with these settings, a SIGTERM during an
// np 2 sweep left one rank running on (tests/mpi/run.sh, 3 runs in 7; the
// cause, presumably OpenMPI's own hooks on the allocator, is not known).
#if defined(__GLIBC__) && !defined(HERON_WITH_MPI)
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
