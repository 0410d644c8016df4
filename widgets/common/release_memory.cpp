// SPDX-License-Identifier: MIT
#include "widgets/common/release_memory.h"

#include <cstdlib>  // defines __GLIBC__ on glibc (through features.h); nothing before it does

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace bd {

void releaseFreedMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);  // every arena's free pages, the planning worker's too
#endif
}

}  // namespace bd
