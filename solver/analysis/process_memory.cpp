// glibc malloc thresholds for repeated analyses (process_memory.h).
#include "analysis/process_memory.h"

#include <cstdlib>  // defines __GLIBC__ (through <features.h>) on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace femdem {

bool keep_freed_memory_in_process() {
#if defined(__GLIBC__)
  // M_MMAP_THRESHOLD: blocks below it come from the heap, not from mmap; 32 MiB is glibc's
  // largest accepted value on 64-bit (DEFAULT_MMAP_THRESHOLD_MAX). Setting it also switches off
  // the dynamic threshold. M_TRIM_THRESHOLD: free memory at the heap top above it is returned
  // to the kernel; 1 GiB keeps it for the next run.
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024) == 1;
  return mmap_ok && trim_ok;
#else
  return false;
#endif
}

}  // namespace femdem
