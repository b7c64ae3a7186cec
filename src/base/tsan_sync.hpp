// ThreadSanitizer cannot see the fork and join of a tbb::parallel_for inside
// Debian's uninstrumented libtbb.so, so it would report the hand-over of data
// to and from the workers as races. Release before the loop, acquire and
// release in each body, acquire after: that announces the happens-before
// edges TBB provides. Outside TSan builds these do nothing.
#pragma once

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
namespace heron {
inline void TsanRelease(const void* token) { __tsan_release(const_cast<void*>(token)); }
inline void TsanAcquire(const void* token) { __tsan_acquire(const_cast<void*>(token)); }
}  // namespace heron
#else
namespace heron {
inline void TsanRelease(const void*) {}
inline void TsanAcquire(const void*) {}
}  // namespace heron
#endif
