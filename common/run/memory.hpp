// Keeps large buffers mapped between exchanges. glibc hands blocks above its mmap threshold
// (128 KiB at start) back to the kernel on free, so every exchange of a large payload faults
// its pages in again; on virtual machines a page fault costs microseconds, which made a 10^5
// grain exchange 20x slower than the bare transport (docs/performance.md). Called once at the
// start of every program.
#pragma once

namespace dfb::run {
void keep_large_allocations_mapped();
}
