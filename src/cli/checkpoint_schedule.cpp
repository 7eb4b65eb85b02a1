#include "cli/checkpoint_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace swarmprop::cli {

std::size_t next_checkpoint(std::size_t done, std::size_t total, double step, double every) {
    // The next multiple of `every` after the time reached (done * step, as
    // the grid computes it) ...
    const double now = double(done) * step;
    const double due = (std::floor(now / every) + 1.0) * every;
    if (!(due < double(total) * step)) return total;
    // ... and the first step end at or after it; the quotient may round
    // either way, so settle it on the products the grid uses.
    double n = std::max(std::ceil(due / step), double(done) + 1.0);
    while (n > double(done) + 1.0 && (n - 1.0) * step >= due) n -= 1.0;
    while (n * step < due) n += 1.0;
    return std::min(total, static_cast<std::size_t>(n));
}

}  // namespace swarmprop::cli
