// The batch propagator: advances every lane of a swarm_state with one method,
// one force model and one time grid.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "swarmprop/environment.hpp"
#include "swarmprop/export.hpp"
#include "swarmprop/force_model.hpp"
#include "swarmprop/isa.hpp"
#include "swarmprop/methods.hpp"
#include "swarmprop/state.hpp"

namespace swarmprop {

// Orbit stabilisation (Encke's method, SPEC section 6), decided per lane and step.
enum class stabilise_mode {
    off,        // Cowell: every lane integrates r and v
    automatic,  // a lane is stabilised when the step covers more than the threshold of its orbit
                // and the central body dominates its acceleration
    always,     // every lane is stabilised at every step
};

// "off", "auto", "always"; throws input_error naming `origin` otherwise.
SWARMPROP_API stabilise_mode parse_stabilise_mode(const std::string& text, const std::string& origin);
SWARMPROP_API const char* stabilise_mode_name(stabilise_mode mode) noexcept;

// The bounds every interface checks against (library, CLI):
// more threads than this is a mistake, not a machine (TBB's arena fails far
// above; no machine we target has a tenth of it) ...
inline constexpr unsigned max_threads = 4096;
// ... and beyond 2^53 steps the step index t0 + k * step is no longer exact in
// a double (duration / step may even overflow to infinity): the grid breaks.
inline constexpr double max_steps = 9007199254740992.0;

// The domain the model serves (README, "Domain"): objects on geocentric
// trajectories. The CLI refuses input beyond it (check_objects_in_domain,
// swarmprop/io.hpp); the library propagates whatever it is given (a lane
// that overflows is marked nonfinite), and check_in_domain below is there for
// a program that wants the CLI's rule.
// Distance from the Earth's centre, m: twice the Earth's Hill radius
// a (mu_earth / (3 mu_sun))^(1/3) = 1.4966e9 m (a = 1 au; where the Sun-Earth
// L1 and L2 points lie; no orbit bound to the Earth reaches beyond it), so
// that trajectories that cross it (departures, fly-bys from its edge) stay in.
inline constexpr double max_distance = 3e9;
// Speed relative to the Earth's centre, m/s: above 72.8 km/s, the fastest a
// body bound to the Sun can meet the Earth (solar escape speed at 1 au,
// 42.1 km/s, plus the Earth's 29.8 km/s head-on, with the Earth's escape
// speed 11.19 km/s added in quadrature: the meteors' upper limit), and 8.9
// times that escape speed at the surface.
inline constexpr double max_speed = 1e5;

// Throws input_error, "origin: lane i: |r| = ... m is beyond the model's
// domain ...", for the first lane with status ok and finite r and v whose
// |r| > max_distance or |v| > max_speed.
SWARMPROP_API void check_in_domain(const swarm_state& state, const std::string& origin);

struct propagator_options {
    method_id method = method_id::rk4;
    force_model forces{};
    // Kernel ISA; nullopt = default_isa() (best, or SWARMPROP_FORCE_ISA).
    std::optional<isa> kernel_isa{};
    // Worker threads; 0 = all cores.
    unsigned threads = 0;
    // Lanes per TBB task (rounded up to the padding); results never depend on it.
    std::size_t tile_lanes = 1024;
    stabilise_mode stabilise = stabilise_mode::automatic;
    // Fraction of an orbit (of 2 pi of mean anomaly) per step beyond which
    // automatic mode stabilises a lane; > 0 and finite.
    double stabilise_threshold = 1e-3;
    // Lanes with attitude (SPEC section 5) feel the central body's
    // gravity-gradient torque and its damping; off: only their constant tau0.
    bool gravity_gradient = true;
    // Forces beyond the point masses (SPEC section 8): the geopotential of
    // degree and order environment.geopotential_degree (0, the default: the
    // point-mass Earth, bit for bit). The propagator reads the coefficients
    // once, at construction (input_error naming the file and line, or the
    // degree beyond the file's or above 120).
    environment_options environment{};
};

// Steps of the grid propagate(state, t0, duration, step) takes: the whole
// steps, plus a shortened last one when the remainder is more than 1e-9 of a
// step; at least one. Throws input_error for a step or duration that is not
// finite and > 0, or more than max_steps steps.
SWARMPROP_API std::size_t grid_steps(double duration, double step);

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
    // The worker threads it really uses: options.threads (TBB's default
    // concurrency, which respects the process's CPU affinity, for 0), but no
    // more than TBB allows the process at the time of the call
    // (tbb::global_control::max_allowed_parallelism: by default the cores).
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

    // Steps first .. last-1 of the grid of propagate(state, t0, duration, step)
    // (grid_steps(duration, step) steps; step k starts at t0 + k * step, the
    // last ends at t0 + duration), for a run taken in parts: the parts
    // [0, a), [a, b), ..., [z, grid_steps) give the lanes the same bits as one
    // propagate() call, so a program may stop after any step, keep the state
    // (every array of swarm_state, statuses and stabilised_steps included)
    // and go on later, even in another process (checkpoint and resume).
    // Throws input_error as propagate() does, and for first >= last or
    // last > grid_steps(duration, step).
    propagation_summary propagate_steps(swarm_state& state, double t0, double duration, double step,
                                        std::size_t first, std::size_t last) const;

private:
    struct impl;
    std::unique_ptr<impl> m_impl;
};

}  // namespace swarmprop
