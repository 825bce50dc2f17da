// Tesseract runs several times faster single-threaded, but its OpenMP reads OMP_THREAD_LIMIT only
// when the library loads, before main(); setenv() in the process is too late (measured: 7 threads
// with it, 4 without). A process that is about to run OCR calls this first.
#pragma once

namespace foonkb::video {

// When OMP_THREAD_LIMIT is unset, re-executes this process with OMP_THREAD_LIMIT=1 and the same
// arguments; returns when it is set, or when the process cannot re-execute itself (the run goes on,
// only slower).
void restart_with_single_omp_thread();

}  // namespace foonkb::video
