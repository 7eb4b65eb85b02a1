// The batch propagator: advances every lane of a swarm_state with one method,
// one force model and one time grid.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>

#include "swarmprop/export.hpp"
#include "swarmprop/force_model.hpp"
#include "swarmprop/isa.hpp"
#include "swarmprop/methods.hpp"
#include "swarmprop/state.hpp"

namespace swarmprop {

struct propagator_options {
    method_id method = method_id::rk4;
    force_model forces{};
    // Kernel ISA; nullopt = default_isa() (best, or SWARMPROP_FORCE_ISA).
    std::optional<isa> kernel_isa{};
    // Worker threads; 0 = all cores.
    unsigned threads = 0;
    // Lanes per TBB task (rounded up to the padding); results never depend on it.
    std::size_t tile_lanes = 1024;
    // Lanes with attitude (SPEC section 5) feel the central body's
    // gravity-gradient torque and its damping; off: only their constant tau0.
    bool gravity_gradient = true;
};

struct propagation_summary {
    std::size_t steps = 0;             // steps taken (the last may be shortened)
    std::size_t lanes_failed = 0;      // lanes that left status ok during the call
};

class SWARMPROP_API propagator {
public:
    // Throws input_error for an unsupported ISA or a bad option.
    explicit propagator(const propagator_options& options);
    ~propagator();
    propagator(propagator&&) noexcept;
    propagator& operator=(propagator&&) noexcept;

    const propagator_options& options() const noexcept;
    isa kernel_isa() const noexcept;
    // The worker threads it really uses (options.threads, or TBB's default
    // concurrency, which respects the process's CPU affinity, for 0).
    unsigned thread_count() const noexcept;

    // Lanes with attitude (swarm_state::has_attitude) have their orientation
    // and angular velocity advanced together with the orbit by the same
    // method. Both calls throw input_error, before touching any lane, when a
    // lane with status ok has an attitude that set_attitude would refuse.
    //
    // Advances every lane with status ok from time t (seconds since the epoch)
    // to t + h. h may differ from call to call (the technote's frame steps);
    // it must be finite and non-zero (negative integrates backwards).
    propagation_summary step(swarm_state& state, double t, double h) const;

    // Advances from t0 by `duration` (> 0) in steps of `step` (> 0); when the
    // duration is not a multiple of the step, the last step is shortened to
    // land exactly on t0 + duration.
    propagation_summary propagate(swarm_state& state, double t0, double duration,
                                  double step) const;

private:
    struct impl;
    std::unique_ptr<impl> m_impl;
};

}  // namespace swarmprop
