// One tile of SIMD batches running through a block of steps, in phases: load
// (and order the lanes by expected mode), choose each lane's mode, the stage
// passes, finish the step, check and store. kernels/block_runner.hpp drives it.
#pragma once

#include <cstddef>
#include <type_traits>

#include "batch_state.hpp"
#include "encke.hpp"
#include "force_models.hpp"
#include "impact_events.hpp"
#include "method_steps.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// Batches per tile: as many as keep the tile's state and stage scratch within
// ~24 KiB of L1 (between 2 and 16), a multiple of the group size G of
// for_each_batch; Extra: the rotational registers of a batch in the attitude
// kernel. (Stabilised batches also use a second scratch and their reference
// orbit: they spill to L2, which their Kepler solves hide.)
template <class Step, class V, std::size_t G, std::size_t Extra = 0>
constexpr std::size_t tile_batches() {
    constexpr std::size_t bytes = sizeof(batch_state<V>) + sizeof(typename Step::template scratch<V>) + Extra;
    constexpr std::size_t fit = 24576 / bytes;
    constexpr std::size_t clamped = fit < 2 ? 2 : (fit > 16 ? 16 : fit);
    return clamped < G ? G : clamped / G * G;
}

// The order in which a tile's lanes fill its batches. With automatic
// stabilisation the lanes expected to be stabilised (the decision for the
// block's first step) come first, so that a tile mixing LEO and GEO lanes
// runs mostly batches of one mode (a batch of both modes computes both).
// Which slot a lane gets changes none of its arithmetic. The decision is made
// W lanes at a time, by the same function as the steps' (a scalar decision
// per lane would cost a square root and a division per lane and block).
template <int NB, bool Env, class V, std::size_t N>
inline void order_tile_lanes(const lane_arrays& la, std::size_t first, std::size_t count,
                             const step_block& block, const kepler_mu& mu_constants,
                             std::size_t (&lane)[N]) noexcept {
    using L = lane_ops<V>;
    constexpr std::size_t W = L::width;
    if (block.stabilise != stabilise_mode_code::automatic) {
        for (std::size_t l = 0; l < count; ++l) lane[l] = first + l;
        return;
    }
    bool expected[N];
    // The tile's lanes are contiguous and start at a multiple of W (kernel_api.hpp:
    // the arrays are 64-byte aligned, begin a multiple of the batch width).
    for (std::size_t l = 0; l < count; l += W) {
        const std::size_t i = first + l;
        alignas(64) double ok[W];
        for (std::size_t k = 0; k < W; ++k) ok[k] = la.status[i + k] == lane_status::ok ? 1.0 : 0.0;
        const vec3<V> r{L::load(la.x + i), L::load(la.y + i), L::load(la.z + i)};
        const vec3<V> v{L::load(la.vx + i), L::load(la.vy + i), L::load(la.vz + i)};
        const vec3<V> a0{L::load(la.ax0 + i), L::load(la.ay0 + i), L::load(la.az0 + i)};
        area_mass<V> am{V(0.0), V(0.0)};
        if (la.cd_area_mass != nullptr) am = {L::load(la.cd_area_mass + i), L::load(la.cr_area_mass + i)};
        kepler_start<V> k;
        set_kepler_start(k, r, v, mu_constants);
        vec3<V> other;
        bool other_known;
        const auto m =
            stabilised_lanes<NB, Env>(k, a0, L::load(ok) != V(0.0), V(block.h[0]), block.stages[0], block,
                                 {.central_only = false, .exact_wanted = false}, other, other_known, &am);
        alignas(64) double e[W];
        L::store(e, L::select(m, V(1.0), V(0.0)));
        for (std::size_t j = 0; j < W; ++j) expected[l + j] = e[j] != 0.0;
    }
    // A stable partition: expected-stabilised lanes first, each group in index order.
    std::size_t front = 0;
    for (std::size_t l = 0; l < count; ++l)
        if (expected[l]) lane[front++] = first + l;
    for (std::size_t l = 0; l < count; ++l)
        if (!expected[l]) lane[front++] = first + l;
}

// A stage and the end of the deviation's step (Encke), which starts at rest:
// the step type's from_rest form where it has one, else its general form
// with r = v = 0.
template <class Step, std::size_t J, class V, class Force, class Scratch>
inline void deviation_stage(const V& h, Force& force, Scratch& s) noexcept {
    if constexpr (requires { Step::template stage<J>(from_rest{}, h, force, s); }) {
        Step::template stage<J>(from_rest{}, h, force, s);
    } else {
        const vec3<V> zero{V(0.0), V(0.0), V(0.0)};
        Step::template stage<J>(zero, zero, h, force, s);
    }
}
template <class Step, class V, class Scratch>
inline void deviation_finish(vec3<V>& dr, vec3<V>& dv, const V& h, const Scratch& s) noexcept {
    if constexpr (requires { Step::finish(from_rest{}, dr, dv, h, s); }) {
        Step::finish(from_rest{}, dr, dv, h, s);
    } else {
        dr = dv = vec3<V>{V(0.0), V(0.0), V(0.0)};
        Step::finish(dr, dv, h, s);
    }
}

// When a kernel checks its lanes' health (finite, outside the central body).
enum class lane_checks {
    // Once at the end of the block, keeping the smallest |r|^2 of the block:
    // a lane that fails inside a block is non-finite at its end (a non-finite
    // component stays so through every later step: an infinite position gives
    // 0 * inf in its acceleration, a non-finite start state a non-finite Kepler
    // solve, a non-finite q or omega a non-finite rotation vector; the orbit
    // never reads the attitude back) or came inside the impact radius at some
    // step end. A tile with such a lane is not stored but replayed with
    // every_step checks, which does the same arithmetic, so every lane ends
    // exactly as if checked every step.
    end_of_block,
    // After every step (the replay): a failed lane keeps its last good state.
    every_step,
};

// Which integration modes a kernel's lanes can be in (encke.hpp).
enum class lane_modes {
    cowell_only,  // --stabilise off: no mode decision, none of the Encke code in the stage loop
    per_lane,     // each lane and step Cowell or stabilised
};

// What is common to all batches of a tile in one step.
template <class V>
struct step_inputs {
    std::size_t n;               // index of the step in the block
    V h;                         // its length
    V minus_mu_h;                // -mu h (cowell_force)
    const stage_bodies* bodies;  // its stages' third-body data
};

// One tile of up to T SIMD batches while it runs through a block: the
// registers of every batch and the phases of a step over them. Within a step
// the order is stage-major: stage j is computed for every batch of the tile
// before stage j+1. One batch's stages form a long dependency chain (sqrt and
// div latency in every evaluation); the batches of a tile are independent, so
// a stage pass over them keeps the floating-point units busy instead of
// waiting. The tile stays in L1 for all steps of the block. The arithmetic per
// lane is the same for any tile size and slot, so the tiling changes no result.
//
// Per step, each batch's lanes are split by mode (encke.hpp): Cowell lanes
// integrate r, v; stabilised lanes their deviation from the reference orbit.
// A batch whose lanes are all of one mode computes only that one. With
// AttStep (the attitude kernel) every translational stage j is followed by the
// rotational stage j at the stage's absolute position (the force functor's
// last_position and last_r5, Cowell or Encke), in batches that have an
// attitude lane.
template <method_id M, int NB, class V, lane_modes Modes, class AttStep, lane_checks Checks>
class tile_runner {
    using L = lane_ops<V>;
    using mask = typename L::mask;
    using Step = step_for<M>;
    using scratch = typename Step::template scratch<V>;
    static constexpr bool with_attitude = !std::is_same_v<AttStep, no_attitude>;
    // The general kernels (those with AttStep) also evaluate the environment's
    // forces when the run has them (gravity.hpp, block_runner.hpp).
    static constexpr bool with_environment = with_attitude;
    static constexpr bool stabilising = Modes == lane_modes::per_lane;
    static constexpr bool deferred_checks = Checks == lane_checks::end_of_block;
    // Cowell-only, deferred checks, no attitude: the pass that finishes step n
    // also computes stages 0 and 1 of step n+1, batch by batch, so the
    // finishing arithmetic overlaps the next step's square roots and divisions
    // instead of running in a pass of its own (same operations in the same
    // order per batch: same bits; docs/performance.md has the measurements).
    static constexpr bool fused = deferred_checks && !stabilising && !with_attitude;
    // Fused, with the first evaluation at the step start (every Runge-Kutta
    // method, L/s, L/d, Q; not the compositions, which drift first): that
    // evaluation of step n+1 forms |r1|^2 of step n, the deferred check's.
    static constexpr bool start_r2_reused = fused && stage_fractions<M>[0] == 0.0;
    static constexpr std::size_t E = Step::evaluations;
    static constexpr std::size_t W = L::width;
    // Loops over the batches run in groups of G where they have no per-batch
    // branches (the stages of a Cowell-only run, the reference orbits); the
    // tile is a multiple of G.
    static constexpr std::size_t G = 4;
    static constexpr std::size_t G_stages = (!stabilising && !with_attitude) ? G : 1;
    // (With attitude the tile is sized with the rotational registers, so that
    // it stays in L1 like the translational one.)
    static constexpr std::size_t T = tile_batches < Step, V, G,
                                 with_attitude ? sizeof(attitude_tile<AttStep, V>) : 0 > ();

public:
    static constexpr std::size_t capacity = T * W;  // lanes per tile

    tile_runner(const lane_arrays& lanes, const step_block& block) noexcept
        : m_lanes(lanes),
          m_block(block),
          m_torques{block.mu_central, block.gravity_gradient},
          m_mu(block.mu_central) {}

    // Loads lanes [first, first + min(capacity, end - first)) in the order of
    // order_tile_lanes and checks their input. Returns whether any is alive.
    bool load(std::size_t first, std::size_t end) noexcept {
        // (A ternary, not std::min: no inline function shared with baseline code.)
        m_batches = (end - first) / W < T ? (end - first) / W : T;
        order_tile_lanes<NB, with_environment, V>(m_lanes, first, m_batches * W, m_block, m_mu, m_lane);
        bool any_alive = false;
        for (std::size_t t = 0; t < m_batches; ++t) {
            batch_state<V>& b = m_batch[t];
            any_alive = load_batch(m_lanes, lanes_of(t), m_block, b) || any_alive;
            // Lanes that arrive inside the central body met it at the start.
            if (L::any(b.code == V(double(lane_status::impact))))
                record_event_times(t, b.code == V(double(lane_status::impact)), m_block.t[0], 0.0);
            if constexpr (with_attitude) {
                // (A general kernel runs states without attitude arrays too,
                // for the environment's forces: no lane of theirs rotates.)
                if (m_lanes.attitude.inertia[0] != nullptr) {
                    const auto finite = load_attitude(m_lanes.attitude, lanes_of(t), m_attitude[t].a);
                    retire_unhealthy(b, lane_health<V>{finite, finite || !finite});
                    m_attitude[t].any = L::any(b.alive && m_attitude[t].a.has);
                } else {
                    m_attitude[t].a.has = b.alive && !b.alive;
                    m_attitude[t].any = false;
                }
            }
            if constexpr (with_environment) load_environment(t);
            m_pure_kepler[t] = NB == 0 && !with_attitude &&
                               !L::any(b.a0.x != V(0.0) || b.a0.y != V(0.0) || b.a0.z != V(0.0));
            if constexpr (deferred_checks) m_closest_r2[t] = V(m_block.impact_radius_sq);
        }
        if constexpr (!stabilising)
            for (std::size_t t = 0; t < m_batches; ++t) m_any_cowell[t] = true;
        return any_alive;
    }

    // Step n of the block for every batch: choose the lanes' modes, the stage
    // passes, then finish (and, fused, start the next step).
    void step(std::size_t n) noexcept {
        const step_inputs<V> in{n, V(m_block.h[n]), V(-m_block.mu_central * m_block.h[n]),
                                m_block.stages + n * E};
        if (n == 0 || (!fused && m_block.h[n] != m_block.h[n - 1]))
            for (std::size_t t = 0; t < m_batches; ++t) m_batch[t].h_a0 = in.h * m_batch[t].a0;
        if constexpr (!deferred_checks)
            for (std::size_t t = 0; t < m_batches; ++t)
                m_step_min_r2[t] = V(std::numeric_limits<double>::infinity());
        if constexpr (stabilising) choose_modes(in);
        static_for<E>([&](auto j) {
            constexpr std::size_t J = decltype(j)::value;
            // Fused: stages 0 and 1 of every step but the first were computed
            // by the previous step's finish.
            if (m_stage_work && (!fused || J > 1 || n == 0))
                for_each_batch<G_stages>(m_batches, [&](std::size_t t) { stage<J>(t, in); });
        });
        finish_step(in);
    }

    // Deferred checks, at the end of the block: whether some alive lane failed
    // inside it (then the tile is replayed, not stored).
    bool some_lane_failed() const noexcept {
        bool failed = false;
        for (std::size_t t = 0; t < m_batches; ++t) {
            const batch_state<V>& b = m_batch[t];
            const lane_health<V> end = check_state(b.r, b.v, m_block);
            mask healthy = end.finite && m_closest_r2[t] >= V(m_block.impact_radius_sq);
            if constexpr (with_environment) {
                if (decay_active()) healthy = healthy && m_lowest_height[t] >= V(m_block.decay_altitude);
            }
            if constexpr (with_attitude) {
                const attitude_tile<AttStep, V>& at = m_attitude[t];
                if (at.any) healthy = healthy && (attitude_finite(at.a.q, at.a.omega) || !at.a.has);
            }
            failed = failed || L::any(b.alive && !healthy);
        }
        return failed;
    }

    // Stores every batch back; returns how many lanes failed in this block.
    std::size_t store() noexcept {
        std::size_t failed = 0;
        for (std::size_t t = 0; t < m_batches; ++t) {
            batch_state<V>& b = m_batch[t];
            const std::size_t* lane = lanes_of(t);
            if constexpr (with_attitude) {
                attitude_tile<AttStep, V>& at = m_attitude[t];
                if (at.any) {
                    // (Deferred checks: lanes without attitude, frozen or pad
                    // lanes computed on with stand-ins; they store what they loaded.)
                    if (deferred_checks && !L::all(b.alive && at.a.has))
                        restore_attitude(m_lanes.attitude, lane, b.alive && at.a.has, at.a);
                    store_attitude(m_lanes.attitude, lane, at.a);
                }
            }
            if constexpr (deferred_checks) {
                // Frozen and pad lanes computed on unchecked: their stored state is the loaded one.
                if (!L::all(b.alive)) {
                    const vec3<V> r0{gather<V>(m_lanes.x, lane), gather<V>(m_lanes.y, lane),
                                     gather<V>(m_lanes.z, lane)};
                    const vec3<V> v0{gather<V>(m_lanes.vx, lane), gather<V>(m_lanes.vy, lane),
                                     gather<V>(m_lanes.vz, lane)};
                    b.r = select3(b.alive, b.r, r0);
                    b.v = select3(b.alive, b.v, v0);
                }
            }
            failed += store_batch(m_lanes, lane, b);
        }
        return failed;
    }

private:
    const std::size_t* lanes_of(std::size_t t) const noexcept { return m_lane + t * W; }

    // A Cowell stage's |r|^2: the step's samples of the trajectory (only its
    // Cowell lanes': a stabilised lane's Cowell arithmetic, in a batch of
    // both modes, is not its trajectory). Only stages within the step count:
    // the compositions' drifts of SY6 and SY8 overshoot its end (partial sums
    // of their coefficients beyond 1), to positions the trajectory reaches
    // in a later step, if at all. (A stage at the step start is the step
    // before's end, checked as such.)
    template <std::size_t J>
    void note_cowell_sample(std::size_t t, const V& r2) noexcept {
        if constexpr (stage_fractions<M>[J] <= 0.0 || stage_fractions<M>[J] > 1.0) return;
        V& closest = deferred_checks ? m_closest_r2[t] : m_step_min_r2[t];
        if constexpr (stabilising)
            closest = L::select(m_batch[t].alive && !m_stabilised[t], L::min(closest, r2), closest);
        else
            closest = L::min(closest, r2);
    }

    const area_mass<V>* area_of(std::size_t t) const noexcept {
        if constexpr (with_environment)
            return &m_area[t];
        else
            return nullptr;
    }

    // Decay is checked with an atmosphere only (the driver sets the
    // altitude to -inf otherwise).
    bool decay_active() const noexcept { return m_block.decay_altitude > -std::numeric_limits<double>::infinity(); }

    // The pole at step n (the third row of its first stage's GCRS -> ITRS
    // rotation, set for every stage with an atmosphere): the height needs no
    // more (environment_lanes.hpp).
    const double (&pole_at(std::size_t n) const noexcept)[3] { return m_block.stages[n * E].rotation[2]; }

    // Batch t's coefficients, and its lanes that arrive below the decay
    // altitude: decayed at the block's start.
    void load_environment(std::size_t t) noexcept {
        batch_state<V>& b = m_batch[t];
        const std::size_t* lane = lanes_of(t);
        if (m_lanes.cd_area_mass != nullptr)
            m_area[t] = {gather<V>(m_lanes.cd_area_mass, lane), gather<V>(m_lanes.cr_area_mass, lane)};
        else
            m_area[t] = {V(0.0), V(0.0)};
        if (!decay_active()) return;
        const mask low = b.alive && geodetic_height(b.r, pole_at(0)) < V(m_block.decay_altitude);
        if (L::any(low)) {
            retire_decayed(b, low);
            record_event_times(t, low, m_block.t[0], 0.0);
        }
        if constexpr (deferred_checks) m_lowest_height[t] = V(std::numeric_limits<double>::infinity());
    }

    // The decay times of batch t's lanes that just stopped with decayed in
    // step n, from (r0, v0) to (r1, v1): decay_crossing_time per lane.
    void record_decay_times(std::size_t t, const mask& lanes, const vec3<V>& r0, const vec3<V>& v0,
                            const vec3<V>& r1, const vec3<V>& v1, std::size_t n) noexcept {
        alignas(64) double flag[W], s0[6][W], s1[6][W];
        L::store(flag, L::select(lanes, V(1.0), V(0.0)));
        const V* parts0[6] = {&r0.x, &r0.y, &r0.z, &v0.x, &v0.y, &v0.z};
        const V* parts1[6] = {&r1.x, &r1.y, &r1.z, &v1.x, &v1.y, &v1.z};
        for (int c = 0; c < 6; ++c) {
            L::store(s0[c], *parts0[c]);
            L::store(s1[c], *parts1[c]);
        }
        const std::size_t* lane = lanes_of(t);
        for (std::size_t l = 0; l < W; ++l) {
            if (flag[l] == 0.0) continue;
            const double a[3] = {s0[0][l], s0[1][l], s0[2][l]}, va[3] = {s0[3][l], s0[4][l], s0[5][l]};
            const double c[3] = {s1[0][l], s1[1][l], s1[2][l]}, vc[3] = {s1[3][l], s1[4][l], s1[5][l]};
            m_lanes.event_time[lane[l]] =
                m_block.t[n] + decay_crossing_time(a, va, c, vc, pole_at(n), m_block.decay_altitude, m_block.h[n]);
        }
    }

    // The event times of the lanes of batch t that just stopped with impact
    // in the step [t_start, t_start + h] (h = 0: at load, the event is at the
    // start), written to the arrays at once (a tile that checks every step
    // is always stored). Their state is frozen at the step start; the event
    // is the conic's crossing within the step, or the step's end where the
    // conic does not cross (a perturbed lane, a stage sample below the surface).
    void record_event_times(std::size_t t, const mask& lanes, double t_start, double h) noexcept {
        const batch_state<V>& b = m_batch[t];
        V offset(0.0);
        if (h != 0.0) {
            const V times = crossing_times(b.r, b.v, lanes, h, m_block.mu_central, m_block.impact_radius);
            offset = L::select(times == times, times, V(h));
        }
        alignas(64) double flag[W], event[W];
        L::store(flag, L::select(lanes, V(1.0), V(0.0)));
        L::store(event, V(t_start) + offset);
        const std::size_t* lane = lanes_of(t);
        for (std::size_t l = 0; l < W; ++l)
            if (flag[l] != 0.0) m_lanes.event_time[lane[l]] = event[l];
    }

    // Per batch: which lanes are stabilised this step, and their reference
    // orbits (the reference orbit's start is also what the decision needs).
    void choose_modes(const step_inputs<V>& in) noexcept {
        for_each_batch<G>(m_batches, [&](std::size_t t) {
            set_kepler_start(m_start[t], m_batch[t].r, m_batch[t].v, m_mu);
        });
        // Kernels with attitude always run the stage passes.
        m_stage_work = with_attitude;
        for (std::size_t t = 0; t < m_batches; ++t) {
            const batch_state<V>& b = m_batch[t];
            m_stabilised[t] = stabilised_lanes<NB, with_environment>(
                m_start[t], b.a0, b.alive, in.h, in.bodies[0], m_block,
                {.central_only = m_pure_kepler[t], .exact_wanted = stage_fractions<M>[0] == 0.0},
                m_start_other[t], m_start_other_known[t], area_of(t));
            m_any_stabilised[t] = L::any(m_stabilised[t]);
            m_any_cowell[t] = L::any(b.alive && !m_stabilised[t]);
            // Stabilised lanes whose conic comes down to the surface within
            // the step (impact_events.hpp).
            m_crossing[t] = mask(false);
            if (m_any_stabilised[t]) {
                const auto low =
                    m_stabilised[t] && periapsis_below(m_start[t], m_block.mu_central, m_block.impact_radius);
                if (L::any(low)) {
                    const V times = crossing_times(b.r, b.v, low, m_block.h[in.n], m_block.mu_central,
                                                   m_block.impact_radius);
                    m_crossing[t] = times == times;
                }
            }
            // No stage work for a batch whose live lanes are all stabilised and
            // pure Kepler: its step is its reference's end point alone.
            m_stage_work = m_stage_work | m_any_cowell[t] | (m_any_stabilised[t] & !m_pure_kepler[t]);
        }
        make_encke_references<E, stage_fractions<M>, stage_at_rest<M>>(
            m_start, m_stabilised, m_any_stabilised, m_pure_kepler, m_batches, in.h, m_block.mu_central,
            m_reference);
    }

    // Stage J of batch t: Cowell lanes, stabilised lanes' deviation, then the
    // rotational stage at the stage's absolute position.
    template <std::size_t J>
    void stage(std::size_t t, const step_inputs<V>& in) noexcept {
        batch_state<V>& b = m_batch[t];
        vec3<V> position = b.r;  // the stage's absolute position, for the torque (set below)
        V position_r5 = V(1.0);  // |position|^5
        if (!stabilising || m_any_cowell[t]) {
            cowell_force<NB, V, with_environment> force{b.a0,          in.bodies,       m_block.mu_central,
                                                        b.h_a0,        in.minus_mu_h,   area_of(t)};
            Step::template stage<J>(b.r, b.v, in.h, force, m_cowell[t]);
            position = force.last_position;
            position_r5 = force.last_r5;
            note_cowell_sample<J>(t, force.last_r2);
        }
        if constexpr (stabilising) {
            if (m_any_stabilised[t] && !m_pure_kepler[t]) {
                encke_force<NB, V, E, stage_fractions<M>, with_environment> force{
                    b.r,
                    b.a0,
                    in.bodies,
                    &m_reference[t],
                    m_stabilised[t],
                    b.h_a0,
                    m_start_other_known[t] ? &m_start_other[t] : nullptr,
                    area_of(t)};
                deviation_stage<Step, J>(in.h, force, m_deviation[t]);
                position = m_any_cowell[t] ? select3(m_stabilised[t], force.last_position, position)
                                           : force.last_position;
                position_r5 =
                    m_any_cowell[t] ? L::select(m_stabilised[t], force.last_r5, position_r5) : force.last_r5;
            }
        }
        if constexpr (with_attitude) {
            attitude_tile<AttStep, V>& at = m_attitude[t];
            if (at.any) AttStep::template stage<J>(position, position_r5, at.a, in.h, m_torques, at.s);
        }
    }

    // The step's end state of every batch: Cowell lanes from their stages,
    // stabilised lanes by rectification; then accepted (checked now, or the
    // block's closest approach kept for the deferred check).
    void finish_step(const step_inputs<V>& in) noexcept {
        const std::size_t n = in.n;
        const bool next_step = fused && n + 1 < m_block.n_steps;
        const V h_next(next_step ? m_block.h[n + 1] : 0.0);
        const V minus_mu_h_next(next_step ? -m_block.mu_central * m_block.h[n + 1] : 0.0);
        const bool h_changes = next_step && m_block.h[n + 1] != m_block.h[n];
        const stage_bodies* bodies_next = m_block.stages + (n + 1) * E;
        for (std::size_t t = 0; t < m_batches; ++t) {
            batch_state<V>& b = m_batch[t];
            vec3<V> r1 = b.r;
            vec3<V> v1 = b.v;
            if (!stabilising || m_any_cowell[t]) Step::finish(r1, v1, in.h, m_cowell[t]);
            if (stabilising && m_any_stabilised[t]) {
                // Rectification: the new osculating state, the reference's
                // end point plus the deviation. In a pure-Kepler batch the
                // deviation stays +0 and is added all the same: an end-point
                // coordinate of -0 becomes +0 there as it does in a batch that
                // integrates its deviation.
                vec3<V> dr{V(0.0), V(0.0), V(0.0)}, dv = dr;
                if (!m_pure_kepler[t]) deviation_finish<Step>(dr, dv, in.h, m_deviation[t]);
                r1 = select3(m_stabilised[t], m_reference[t].r_end + dr, r1);
                v1 = select3(m_stabilised[t], m_reference[t].v_end + dv, v1);
            }
            if constexpr (deferred_checks) {
                if (!start_r2_reused || !next_step) m_closest_r2[t] = L::min(m_closest_r2[t], norm2(r1));
                if constexpr (with_environment) {
                    if (decay_active())
                        m_lowest_height[t] = L::min(m_lowest_height[t], geodetic_height(r1, pole_at(n)));
                }
                if constexpr (stabilising)
                    m_closest_r2[t] = L::select(m_crossing[t], V(0.0), m_closest_r2[t]);
                b.r = r1;
                b.v = v1;
                if constexpr (with_attitude) {
                    attitude_tile<AttStep, V>& at = m_attitude[t];
                    if (at.any) {
                        quat<V> q1;
                        vec3<V> w1;
                        AttStep::finish(at.a, in.h, at.s, q1, w1);
                        at.a.q = q1;
                        at.a.omega = w1;
                    }
                }
                if constexpr (fused) {
                    if (next_step) {
                        if (h_changes) b.h_a0 = h_next * b.a0;
                        cowell_force<NB, V, with_environment> force{b.a0, bodies_next, m_block.mu_central, b.h_a0,
                                                  minus_mu_h_next};
                        Step::template stage<0>(b.r, b.v, h_next, force, m_cowell[t]);
                        // With start_r2_reused, stage 0 is at r1: its |r|^2
                        // is the check of r1. Otherwise a sample of its step.
                        if constexpr (start_r2_reused)
                            m_closest_r2[t] = L::min(m_closest_r2[t], force.last_r2);
                        else
                            note_cowell_sample<0>(t, force.last_r2);
                        if constexpr (E > 1) {
                            Step::template stage<1>(b.r, b.v, h_next, force, m_cowell[t]);
                            note_cowell_sample<1>(t, force.last_r2);
                        }
                    }
                }
            } else {
                // Lanes that met the surface inside the step: a stage sample
                // below it (Cowell), or the conic's crossing (stabilised).
                mask crossed = m_step_min_r2[t] < V(m_block.impact_radius_sq);
                if constexpr (stabilising) crossed = crossed || m_crossing[t];
                const mask was_alive = b.alive;
                // Lanes whose step ends below the decay altitude.
                mask low = b.alive && !b.alive;
                if constexpr (with_environment) {
                    if (decay_active()) low = geodetic_height(r1, pole_at(n)) < V(m_block.decay_altitude);
                }
                const vec3<V> r0 = b.r, v0 = b.v;
                bool accepted = false;
                if constexpr (with_attitude) {
                    attitude_tile<AttStep, V>& at = m_attitude[t];
                    if (at.any) {
                        quat<V> q1;
                        vec3<V> w1;
                        AttStep::finish(at.a, in.h, at.s, q1, w1);
                        accept_coupled_step(b, at, r1, v1, q1, w1, crossed, m_block, low);
                        accepted = true;
                    }
                }
                if (!accepted) accept_step(b, r1, v1, crossed, m_block, low);
                const mask impacted = was_alive && !b.alive && b.code == V(double(lane_status::impact));
                if (L::any(impacted)) record_event_times(t, impacted, m_block.t[n], m_block.h[n]);
                if constexpr (with_environment) {
                    const mask decayed = was_alive && !b.alive && b.code == V(double(lane_status::decayed));
                    if (L::any(decayed)) record_decay_times(t, decayed, r0, v0, r1, v1, n);
                }
            }
            if constexpr (stabilising)
                b.stabilised = L::select(m_stabilised[t] && b.alive, b.stabilised + V(1.0), b.stabilised);
        }
    }

    const lane_arrays& m_lanes;
    const step_block& m_block;
    const torque_model m_torques;
    const kepler_mu m_mu;
    std::size_t m_batches = 0;  // batches of the tile now loaded (<= T)
    // Whether some batch has stage work this step (see choose_modes).
    bool m_stage_work = true;
    std::size_t m_lane[T * W];  // the lane in each slot, batch-major
    batch_state<V> m_batch[T];
    scratch m_cowell[T];     // the Cowell lanes' stage scratch
    scratch m_deviation[T];  // the stabilised lanes' (their deviation's)
    encke_reference<V, E> m_reference[T];
    kepler_start<V> m_start[T];  // the osculating orbit at the step start
    mask m_stabilised[T];
    // The mode decision's other accelerations at the step start (encke_force::start_other).
    vec3<V> m_start_other[T];
    bool m_start_other_known[T];
    bool m_any_cowell[T], m_any_stabilised[T];
    // Batches whose stabilised lanes feel nothing but the central body
    // (two-body kernel, a0 = 0, no attitude to couple): their deviation stays
    // exactly zero, so they skip its integration and the interior references -
    // every K_j would be +-0 and the result is the reference's end point either way.
    bool m_pure_kepler[T];
    attitude_tile<AttStep, V> m_attitude[T];
    V m_closest_r2[T];   // deferred checks: the smallest |r1|^2 (and stage sample) of the block so far
    V m_step_min_r2[T];  // checks every step: the smallest Cowell stage sample of this step
    mask m_crossing[T];  // stabilised lanes whose conic crosses the surface in this step
    // General kernels: the lanes' area-to-mass coefficients, and (deferred
    // checks, with decay) the lowest geodetic height at the block's step ends.
    static constexpr std::size_t TE = with_environment ? T : 1;
    area_mass<V> m_area[TE];
    V m_lowest_height[TE];
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
