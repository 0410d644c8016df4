// SPDX-License-Identifier: MIT
// Gives the heap memory the process has freed back to the system. glibc keeps freed blocks in its
// arenas for reuse: after the 4000 x 4000 warehouse (about 1.0 GB resident with the Fill dock open)
// the window stayed at 0.45 GB on map4 although the big map's caches were gone; trimmed, 0.21 GB
// (tests/widgets/mainwindow/memory_release_test.cpp). Elsewhere it does nothing.
#pragma once

namespace bd {

void releaseFreedMemory();

}  // namespace bd
