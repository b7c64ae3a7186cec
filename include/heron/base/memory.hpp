#pragma once

namespace heron {

// For executables, once at start-up: freed memory stays in the process
// (glibc: no mmap below 32 MiB, no trimming) so that the next block of a
// streamed run, or the next benchmark iteration, reuses pages already
// mapped instead of touching new ones (a first touch is serial where the
// memory is zeroed, and would otherwise recur for every block:
// BENCHMARKS.md).
void RetainFreedMemory();

}  // namespace heron
