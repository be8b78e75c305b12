#pragma once
/// \file
/// Process-wide heap settings for real-time-like loops.

namespace lc3sim {

/// lp_solve mallocs and frees its work arrays on every solve; with glibc's defaults the
/// freed heap top goes back to the kernel each time and the next solve page-faults it in
/// again (measured on the original implementation: an LC³ step 4× slower). This keeps the
/// heap top (README, "Controller step").
/// Call once at start-up, before threads start; `lc3sim` does unless --default-heap.
void KeepHeapTop();

}  // namespace lc3sim
