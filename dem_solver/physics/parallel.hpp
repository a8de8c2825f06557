#pragma once
// OpenMP policy: loops over fewer items than this run on one thread (fork/join costs more than
// the work, and on a busy machine spinning threads stall small runs). Results do not depend on
// it: every parallel loop writes disjoint items or reduces integers / maxima.
namespace dfb::dem {
inline constexpr long kParallelMin = 1024;
}
