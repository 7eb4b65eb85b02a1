// When `swarmprop propagate --checkpoint-every T` writes its snapshots: after
// the first step that ends at or after each multiple of T (T, 2T, ...; a step
// passing several multiples writes one), never after the last step (the
// output is written then). It depends on the steps done alone, so a resumed
// run goes on with the schedule of the run it continues.
#pragma once

#include <cstddef>

namespace swarmprop::cli {

// The step count after which the next snapshot is due, given `done` steps of
// `step` seconds (step k ends at (k + 1) * step after the start); > done,
// and `total` when no snapshot is due before the run's end.
std::size_t next_checkpoint(std::size_t done, std::size_t total, double step, double every);

}  // namespace swarmprop::cli
