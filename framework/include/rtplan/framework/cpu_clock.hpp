#pragma once

namespace rtplan {

/// CPU time consumed by the calling thread [s]; unaffected by other processes' load,
/// unlike wall-clock time.
double threadCpuSeconds();
/// Monotonic wall-clock time [s], for real-time budgets only.
double wallSeconds();

}  // namespace rtplan
