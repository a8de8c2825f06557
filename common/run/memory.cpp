#include "common/run/memory.hpp"

#include <malloc.h>

namespace dfb::run {

void keep_large_allocations_mapped() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);  // serve large blocks from the heap...
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // ...and keep freed heap memory for reuse
}

}  // namespace dfb::run
