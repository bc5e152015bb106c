// verify/run/memory_reuse.h — a process-wide allocator setting for conformance runs. Every term allocates
// and frees buffers of a few MB (inputs, every backend's results, exact values, intervals); glibc serves
// those with mmap and unmaps them on free, so the next term takes a page fault per 4 KiB again, and page
// faults are dear on a VM (a quarter of a run's CPU time went to the kernel here). Serving them from
// the heap and keeping freed memory lets the next term reuse the pages. Call once, from main().
#pragma once
#include <malloc.h>

namespace brdf::verify {

inline void reuse_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum: heap for everything below 32 MiB
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // give memory back to the system only above 1 GiB of free heap
}

}  // namespace brdf::verify
