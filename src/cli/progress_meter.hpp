// Progress of a long run on a terminal (issue 21): objects x steps done, the
// rate and the time left, on one line of stderr rewritten in place - only
// when stderr is a terminal and the environment is not CI (CI set), never in
// a pipe or a log, and only once the run has taken more than two seconds
// (SWARMPROP_PROGRESS_AFTER=SECONDS changes that; at most two lines a second).
#pragma once

#include <chrono>
#include <cstddef>

#include "swarmprop/propagator.hpp"

namespace swarmprop::cli {

class progress_meter {
public:
    progress_meter(std::size_t objects, std::size_t steps_total, std::size_t first_step);
    progress_meter(const progress_meter&) = delete;
    progress_meter& operator=(const progress_meter&) = delete;
    ~progress_meter();  // clears the line

    bool enabled() const noexcept { return m_enabled; }
    // Steps per propagate_steps call so that the line can move about once a
    // second or more often (every step's end is a valid stop: the parts give
    // the bits of one call).
    std::size_t steps_per_part() const noexcept { return m_part; }
    void update(std::size_t steps_done);
    // Clears the line (before the summary goes to the same terminal).
    void finish();

private:
    bool m_enabled = false;
    bool m_shown = false;
    std::size_t m_objects, m_total, m_first, m_part = 0;
    double m_after = 2.0;  // s before the line may appear
    std::chrono::steady_clock::time_point m_start, m_last;
};

// engine.propagate_steps(state, 0, duration, step, first, last) in parts of
// meter.steps_per_part() steps, updating the meter after each.
propagation_summary propagate_with_progress(const propagator& engine, swarm_state& state, double duration,
                                            double step, std::size_t first, std::size_t last,
                                            progress_meter& meter);

}  // namespace swarmprop::cli
