#include "cli/progress_meter.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace swarmprop::cli {

namespace {

// About 1e6 object-steps per part: 0.1 to 1 s at the rates of
// docs/performance.md (1e6 to 1e7 object-steps/s), so the line moves at
// least every second or so, while the cost of a call (a scan of the lanes'
// attitude, the time-span check, one TBB dispatch) stays far below a part's.
constexpr double object_steps_per_part = 1e6;

void clock_text(char* out, std::size_t size, double seconds) {
    const long s = long(std::max(0.0, seconds) + 0.5);
    std::snprintf(out, size, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace

progress_meter::progress_meter(std::size_t objects, std::size_t steps_total, std::size_t first_step)
    : m_objects(objects), m_total(steps_total), m_first(first_step) {
    const char* ci = std::getenv("CI");
    m_enabled = ::isatty(STDERR_FILENO) == 1 && (ci == nullptr || *ci == '\0');
    // SWARMPROP_PROGRESS_AFTER=SECONDS: when the line may first appear
    // (default 2; the tests use 0 so as not to depend on the machine's speed).
    if (const char* after = std::getenv("SWARMPROP_PROGRESS_AFTER")) {
        char* end = nullptr;
        const double value = std::strtod(after, &end);
        if (end != after && *end == '\0' && value >= 0.0) m_after = value;
    }
    m_part = m_enabled
                 ? std::max<std::size_t>(
                       1, std::size_t(object_steps_per_part / double(std::max<std::size_t>(objects, 1))))
                 : steps_total;
    m_start = m_last = std::chrono::steady_clock::now();
}

progress_meter::~progress_meter() {
    finish();
}

void progress_meter::finish() {
    if (m_shown) std::fputs("\r\033[K", stderr);
    m_shown = false;
}

void progress_meter::update(std::size_t steps_done) {
    if (!m_enabled) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    if (elapsed < m_after || (m_shown && std::chrono::duration<double>(now - m_last).count() < 0.5)) return;
    m_last = now;
    const double done = double(m_objects) * double(steps_done - m_first);
    const double left = double(m_objects) * double(m_total - steps_done);
    const double rate = done / elapsed;
    char remaining[32];
    clock_text(remaining, sizeof remaining, rate > 0.0 ? left / rate : 0.0);
    std::fprintf(stderr,
                 "\r\033[Kswarmprop: %.4g of %.4g object-steps (%.1f%%), %.3g object-steps/s, %s left",
                 double(m_objects) * double(steps_done), double(m_objects) * double(m_total),
                 100.0 * double(steps_done) / double(std::max<std::size_t>(m_total, 1)), rate, remaining);
    std::fflush(stderr);
    m_shown = true;
}

propagation_summary propagate_with_progress(const propagator& engine, swarm_state& state, double duration,
                                            double step, std::size_t first, std::size_t last,
                                            progress_meter& meter) {
    propagation_summary total;
    for (std::size_t done = first; done < last;) {
        const std::size_t until = std::min(last, done + meter.steps_per_part());
        const propagation_summary part = engine.propagate_steps(state, 0.0, duration, step, done, until);
        total.steps += part.steps;
        total.lanes_failed += part.lanes_failed;
        done = until;
        meter.update(done);
    }
    return total;
}

}  // namespace swarmprop::cli
