// How the process hands freed memory back to the system. Every camera frame allocates a few
// image-sized buffers (OpenCV's corner detector and pyramids allocate their own, 0.3-4 MB at
// 640x480) and frees them again. With glibc's defaults such buffers are mmap()ed and unmapped
// each time, or the heap's top is trimmed, and every page is faulted in afresh on the next
// frame: measured on office3 at 640x480 (docs/performance.md), that was two thirds of the front
// end (detection 18.2 ms of 21.8 per frame; 2.6 ms with the memory kept).
#pragma once

namespace gf {

/// Keeps freed blocks up to 32 MB in the heap (M_MMAP_THRESHOLD) and up to 512 MB of free
/// heap before trimming (M_TRIM_THRESHOLD). Process-wide: call it once from main(), as the
/// groundfusion CLI does; a program that embeds the estimator should do the same (or set the
/// glibc tunables glibc.malloc.mmap_threshold and glibc.malloc.trim_threshold to these sizes).
/// Returns false when the C library refused (not glibc): nothing changed then.
bool keepFreedMemoryInProcess();

}  // namespace gf
