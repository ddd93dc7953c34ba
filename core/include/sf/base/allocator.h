// Allocator settings for programs that render frame after frame.
#pragma once

namespace sf {

// A frame allocates and frees tens of MB of sample and image arrays. With glibc's defaults
// those large blocks are mmap'ed and returned to the OS on free, so every frame pays fresh page
// faults — on this project's VMs that was 30–50 ms of a 60 ms sampling step. This keeps freed
// memory in the heap for reuse (at most what the process already peaked at). Call once at the
// start of main(); a no-op where the C library is not glibc.
void tuneAllocatorForFrames();

}  // namespace sf
