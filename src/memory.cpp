#include "heron/memory.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc systems, before it is tested

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace heron {

void RetainFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest allowed value
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace heron
