#include "estimator/runtime/memory_policy.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gf {

bool keepFreedMemoryInProcess() {
#if defined(__GLIBC__)
  // 32 MB is glibc's largest mmap threshold on 64-bit (DEFAULT_MMAP_THRESHOLD_MAX); setting it
  // also stops glibc's dynamic threshold from moving it back.
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024) == 1;
  return mmap_ok && trim_ok;
#else
  return false;
#endif
}

}  // namespace gf
