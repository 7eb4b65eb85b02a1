// Runs a block of steps over a range of lanes: each SIMD batch is loaded once,
// advanced through every step of the block in registers, checked once per
// block (with an exact replay of a tile with a failed lane, see run_tiles),
// and stored once. A lane that fails
// (non-finite, or inside the central body) is frozen at its last good state
// and gets a status; its neighbours in the batch go on untouched. Pad lanes
// are masked like frozen lanes.
#pragma once

#include <algorithm>
#include <array>
#include <utility>
#include <type_traits>

#include "attitude_polynomial.hpp"
#include "attitude_rk.hpp"
#include "attitude_symplectic.hpp"
#include "encke.hpp"
#include "force_models.hpp"
#include "lane_math.hpp"
#include "polynomial_step.hpp"
#include "rk_step.hpp"
#include "schemes/method_schemes.hpp"
#include "symplectic_step.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <method_id M>
constexpr auto step_type_for() {
    using S = schemes::scheme_of<M>;
    if constexpr (S::kind == schemes::scheme_kind::runge_kutta)
        return std::type_identity<rk_step<S::data>>{};
    else if constexpr (S::kind == schemes::scheme_kind::composition)
        return std::type_identity<composition_step<S::data>>{};
    else if constexpr (S::kind == schemes::scheme_kind::linear)
        return std::type_identity<linear_step<S::passes>>{};
    else
        return std::type_identity<quadratic_step>{};
}
template <method_id M>
using step_for = typename decltype(step_type_for<M>())::type;

// The stage times of method M as fractions of h (static storage: a template
// argument of the Encke reference).
template <method_id M>
inline constexpr auto stage_fractions = schemes::evaluation_fractions<M>();

// Per stage of method M: whether its step form from rest evaluates Encke's
// deviation where it is still exactly zero (the step's at_rest<J>(); none for
// steps without one). Static storage, like stage_fractions.
template <method_id M>
constexpr auto deviation_at_rest() {
    using Step = step_for<M>;
    std::array<bool, Step::evaluations> at_rest{};
    if constexpr (requires { Step::template at_rest<0>(); })
        [&]<std::size_t... J>(std::index_sequence<J...>) {
            ((at_rest[J] = Step::template at_rest<J>()), ...);
        }(std::make_index_sequence<Step::evaluations>{});
    return at_rest;
}
template <method_id M>
inline constexpr auto stage_at_rest = deviation_at_rest<M>();

// The rotational part of the same method (SPEC section 5).
template <method_id M>
constexpr auto attitude_step_type_for() {
    using S = schemes::scheme_of<M>;
    if constexpr (S::kind == schemes::scheme_kind::runge_kutta)
        return std::type_identity<attitude_rk<S::data, S::order>>{};
    else if constexpr (S::kind == schemes::scheme_kind::composition)
        return std::type_identity<attitude_composition<S::data>>{};
    else if constexpr (S::kind == schemes::scheme_kind::linear)
        return std::type_identity<attitude_linear<S::passes>>{};
    else
        return std::type_identity<attitude_quadratic>{};
}
template <method_id M>
using attitude_step_for = typename decltype(attitude_step_type_for<M>())::type;

// The rotational registers of one batch, for kernels that advance attitude
// (AttStep = no_attitude: none at all, the kernel is the translational one).
struct no_attitude {};
template <class AttStep, class V>
struct attitude_tile {
    attitude_batch<V> a;
    typename AttStep::template scratch<V> s;
    bool any;  // some alive lane of the batch has attitude
};
template <class V>
struct attitude_tile<no_attitude, V> {};

// The registers of one SIMD batch of lanes while a block runs.
template <class V>
struct batch_state {
    vec3<V> r, v, a0;
    vec3<V> h_a0;  // h a0 for the step being taken (cowell_force::scaled)
    typename lane_ops<V>::mask alive;
    V code;        // 0 = still ok, else the lane_status the lane failed with
    V stabilised;  // steps of this block taken stabilised
};

// The per-lane check of a state: finite and outside the central body.
template <class V>
struct lane_health {
    typename lane_ops<V>::mask finite, outside;
};

// 0 x is +-0 for every finite x and NaN for NaN and +-inf, so this sum of
// such products is zero exactly when all six components are finite. (A plain
// sum of the components would also overflow for huge finite ones - and stop
// overflowing a few steps later, which the block-end check below relies on
// not happening: a non-finite component stays non-finite, see run_tiles.)
template <class V>
inline V finiteness_probe(const vec3<V>& r, const vec3<V>& v) noexcept {
    using L = lane_ops<V>;
    const V zero(0.0);
    const V velocity = L::fma(zero, v.x, L::fma(zero, v.y, zero * v.z));
    return L::fma(zero, r.x, L::fma(zero, r.y, L::fma(zero, r.z, velocity)));
}

template <class V>
inline lane_health<V> check_state(const vec3<V>& r, const vec3<V>& v, const step_block& block) noexcept {
    return {finiteness_probe(r, v) == V(0.0), norm2(r) >= V(block.impact_radius_sq)};
}

// Lanes that are alive but unhealthy get their status code and stop; their
// state stays as it is.
template <class V>
inline void retire_unhealthy(batch_state<V>& b, const lane_health<V>& health) noexcept {
    using L = lane_ops<V>;
    b.code = L::select(b.alive && !health.finite, V(double(lane_status::nonfinite)), b.code);
    b.code = L::select(b.alive && health.finite && !health.outside, V(double(lane_status::impact)), b.code);
    b.alive = b.alive && health.finite && health.outside;
}

// Loads the lanes lane[0..W) into a batch and checks their input (non-finite
// state or a0, or inside the central body), so no separate validation pass
// over the arrays is needed. Returns whether any lane of it is alive.
template <class V>
inline bool load_batch(const lane_arrays& la, const std::size_t* lane, const step_block& block,
                       batch_state<V>& b) noexcept {
    using L = lane_ops<V>;
    alignas(64) double ok[L::width];
    for (std::size_t l = 0; l < L::width; ++l) ok[l] = la.status[lane[l]] == lane_status::ok ? 1.0 : 0.0;
    b.alive = L::load(ok) != V(0.0);
    b.r = {gather<V>(la.x, lane), gather<V>(la.y, lane), gather<V>(la.z, lane)};
    b.v = {gather<V>(la.vx, lane), gather<V>(la.vy, lane), gather<V>(la.vz, lane)};
    b.a0 = {gather<V>(la.ax0, lane), gather<V>(la.ay0, lane), gather<V>(la.az0, lane)};
    b.code = V(0.0);
    b.stabilised = V(0.0);
    lane_health<V> health = check_state(b.r, b.v, block);
    const V a0_sum = (b.a0.x + b.a0.y) + b.a0.z;
    health.finite = health.finite && (a0_sum - a0_sum) == V(0.0);
    retire_unhealthy(b, health);
    return L::any(b.alive);
}

template <class V>
inline std::size_t store_batch(const lane_arrays& la, const std::size_t* lane, const batch_state<V>& b) noexcept {
    using L = lane_ops<V>;
    scatter(la.x, lane, b.r.x);
    scatter(la.y, lane, b.r.y);
    scatter(la.z, lane, b.r.z);
    scatter(la.vx, lane, b.v.x);
    scatter(la.vy, lane, b.v.y);
    scatter(la.vz, lane, b.v.z);
    alignas(64) double code[L::width];
    alignas(64) double stabilised[L::width];
    L::store(code, b.code);
    L::store(stabilised, b.stabilised);
    std::size_t failed = 0;
    for (std::size_t l = 0; l < L::width; ++l) {
        la.stabilised_steps[lane[l]] += stabilised[l];
        if (code[l] != 0.0) {
            la.status[lane[l]] = static_cast<lane_status>(static_cast<int>(code[l]));
            ++failed;
        }
    }
    return failed;
}

// After a step: a lane whose new state (r1, v1) is not finite or lies inside
// the central body keeps its old state, gets a status code and stops.
template <class V>
inline void accept_step(batch_state<V>& b, const vec3<V>& r1, const vec3<V>& v1,
                        const step_block& block) noexcept {
    retire_unhealthy(b, check_state(r1, v1, block));
    b.r = select3(b.alive, r1, b.r);
    b.v = select3(b.alive, v1, b.v);
}

// After a step with attitude: as accept_step, and a lane with attitude whose
// new q or omega is not finite is retired too (its whole state kept).
template <class V, class AttStep>
inline void accept_coupled_step(batch_state<V>& b, attitude_tile<AttStep, V>& at, const vec3<V>& r1,
                                const vec3<V>& v1, const quat<V>& q1, const vec3<V>& w1,
                                const step_block& block) noexcept {
    lane_health<V> health = check_state(r1, v1, block);
    health.finite = health.finite && (attitude_finite(q1, w1) || !at.a.has);
    retire_unhealthy(b, health);
    b.r = select3(b.alive, r1, b.r);
    b.v = select3(b.alive, v1, b.v);
    accept_attitude(at.a, b.alive && at.a.has, q1, w1);
}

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
// W lanes at a time, as the steps make it: one lane at a time it took a scalar
// square root and division per lane and block (with Moon and Sun, for lanes
// the root-free bound does not clear, two more of each), 2-4% of a
// stabilised two-body step (standalone probe, 2026-12-14).
template <int NB, class V, std::size_t N>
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
        kepler_start<V> k;
        set_kepler_start(k, r, v, mu_constants);
        vec3<V> other;
        bool other_known;
        const auto m = stabilised_lanes<NB>(k, a0, L::load(ok) != V(0.0), V(block.h[0]), block.stages[0],
                                            block, false, false, other, other_known);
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

// Runs lanes [begin, end) through the block, a tile of batches at a time.
// Within a step the loop order is stage-major: stage j is computed for every
// batch of the tile before stage j+1. One batch's stages form a long
// dependency chain (sqrt and div latency in every evaluation); the batches of
// a tile are independent, so the stage loop over them keeps the
// floating-point units busy instead of waiting. The tile stays in L1 for all
// steps of the block. The arithmetic per lane is the same for any tile size,
// so the tiling changes no result.
// Per step, each batch's lanes are split by mode (encke.hpp): Cowell lanes
// integrate r, v; stabilised lanes their deviation from the reference orbit.
// A batch whose lanes are all of one mode computes only that one.
// flatten: the stages, the static_for lambdas and the gravity are all inlined
// into the loops; GCC's inlining limits would otherwise leave calls there.
// Stabilise = false: the Cowell-only loop of a run with stabilisation off
// (no mode decision, none of the Encke code in the stage loop).
// With AttStep (the attitude kernel) every translational stage j is followed
// by the rotational stage j at the stage's absolute position (the force
// functor's last_position and last_r5, Cowell or Encke), in batches that have an
// attitude lane.
// CheckEveryStep = false (every run; true only for the replay): the health
// check of every step is replaced by one at the end of the block. A lane that
// fails inside a block is non-finite at its end (a non-finite component stays
// so through every later step: an infinite position gives 0 * inf in its
// acceleration, a non-finite start state a non-finite Kepler solve, a
// non-finite q or omega a non-finite rotation vector; the orbit never reads
// the attitude back) or came closer than the
// impact radius at some step end (the minimum of |r1|^2 is kept, four
// operations per step instead of the check and the selects). A tile with
// such a lane is not stored; it is run through the block again from the
// unchanged arrays with the per-step check, which does the same arithmetic,
// so every lane ends exactly as with checks every step (frozen at its last
// good state, with the step's status). Frozen and pad lanes, and the
// stand-in attitude of lanes without one, compute on unchecked and are
// restored from the arrays. (Attitude kernel, RK4 two-body, standalone
// probe: -12% per object-step against checking every step.)
// Fused (Cowell-only, without attitude): stages 0 and 1 of step n+1 are
// computed in the pass that finishes step n, batch by batch, so the finishing
// arithmetic overlaps the next step's square roots and divisions instead of
// running in a pass of its own, and two passes' loads and stores of the
// batch state go (same operations in the same order per batch: same bits).
// Measured on RK4 two-body (same-run A/B of a standalone probe): stage 0
// alone -4%, stage 1 as well a further -7%, all stages (batch-major) +8%
// instead: one batch's chain of square roots and divisions is then too long
// for the batches around it to hide.
template <method_id M, int NB, class V, bool Stabilise, class AttStep>
std::size_t replay_checked(const lane_arrays& la, std::size_t begin, std::size_t end,
                           const step_block& block) noexcept;

template <method_id M, int NB, class V, bool Stabilise, class AttStep, bool CheckEveryStep = true>
[[gnu::flatten]] std::size_t run_tiles(const lane_arrays& la, std::size_t begin, std::size_t end,
                                       const step_block& block) noexcept {
    using L = lane_ops<V>;
    constexpr bool with_attitude = !std::is_same_v<AttStep, no_attitude>;
    constexpr bool deferred_checks = !CheckEveryStep;
    constexpr bool fused = deferred_checks && !Stabilise && !with_attitude;
    // Fused, with the first evaluation at the step start (every Runge-Kutta
    // method, L/s, L/d, Q; not the compositions, which drift first): that
    // evaluation of step n+1 forms |r1|^2 of step n, the deferred check's.
    constexpr bool start_r2_reused = fused && stage_fractions<M>[0] == 0.0;
    using Step = step_for<M>;
    using mask = typename L::mask;
    constexpr std::size_t W = L::width;
    // Loops over the batches run in groups of G = 4 where they have no
    // per-batch branches: the stages of a Cowell-only run, and the Encke
    // path's reference orbits; the tile is a multiple of G.
    constexpr std::size_t G = 4;
    constexpr std::size_t attitude_bytes = with_attitude ? sizeof(attitude_tile<AttStep, V>) : 0;
    constexpr std::size_t T = tile_batches<Step, V, G, attitude_bytes>();
    constexpr std::size_t G_stages = (!Stabilise && !with_attitude) ? G : 1;
    constexpr std::size_t E = Step::evaluations;
    batch_state<V> b[T];
    typename Step::template scratch<V> s[T];
    typename Step::template scratch<V> deviation[T];
    encke_reference<V, E> reference[T];
    kepler_start<V> start[T];
    mask stabilised[T];
    // The mode decision's other accelerations at the step start (encke_force::start_other).
    vec3<V> start_other[T];
    bool start_other_known[T];
    bool any_cowell[T], any_stabilised[T];
    // Batches whose stabilised lanes feel nothing but the central body (two-body
    // kernel, a0 = 0, no attitude to couple): their deviation stays exactly
    // zero, so they skip its integration and the interior references - every
    // K_j would be +-0 and the result is the reference's end point either way.
    bool pure_kepler[T];
    std::size_t lane[T * W];
    // (With attitude the tile is sized with the rotational registers, so that
    // it stays in L1 like the translational one.)
    attitude_tile<AttStep, V> at[T];
    V closest_r2[T];  // deferred_checks: the smallest |r1|^2 of the block so far
    const torque_model torques{block.mu_central, block.gravity_gradient};
    const kepler_mu mu_constants(block.mu_central);
    if constexpr (!Stabilise)
        for (std::size_t t = 0; t < T; ++t) any_cowell[t] = true;
    // Whether some batch of the tile has stage work this step: none when no
    // batch has a Cowell lane or a stabilised lane with a deviation to
    // integrate (every live lane pure Kepler and stabilised: two-body LEO at
    // long steps, whose step is its reference's end point alone). Kernels
    // with attitude always run the stage loop, as before.
    bool stage_work = true;
    std::size_t failed = 0;
    for (std::size_t i = begin; i < end; i += T * W) {
        // (A ternary, not std::min: no inline function shared with baseline code.)
        const std::size_t batches = (end - i) / W < T ? (end - i) / W : T;
        order_tile_lanes<NB, V>(la, i, batches * W, block, mu_constants, lane);
        bool any = false;
        for (std::size_t t = 0; t < batches; ++t) {
            any = load_batch(la, lane + t * W, block, b[t]) || any;
            if constexpr (with_attitude) {
                const auto finite = load_attitude(la.attitude, lane + t * W, at[t].a);
                retire_unhealthy(b[t], lane_health<V>{finite, finite || !finite});
                at[t].any = L::any(b[t].alive && at[t].a.has);
            }
            pure_kepler[t] = NB == 0 && !with_attitude &&
                             !L::any(b[t].a0.x != V(0.0) || b[t].a0.y != V(0.0) || b[t].a0.z != V(0.0));
            if constexpr (deferred_checks) closest_r2[t] = V(block.impact_radius_sq);
        }
        for (std::size_t n = 0; any && n < block.n_steps; ++n) {
            const V h(block.h[n]);
            const V minus_mu_h(-block.mu_central * block.h[n]);
            const stage_bodies* st = block.stages + n * E;
            if (n == 0 || (!fused && block.h[n] != block.h[n - 1]))
                for (std::size_t t = 0; t < batches; ++t) b[t].h_a0 = h * b[t].a0;
            if constexpr (Stabilise) {
                // The reference orbit's start is also what the decision needs.
                for_each_batch<G>(batches, [&](std::size_t t) {
                    set_kepler_start(start[t], b[t].r, b[t].v, mu_constants);
                });
                stage_work = with_attitude;
                for (std::size_t t = 0; t < batches; ++t) {
                    stabilised[t] = stabilised_lanes<NB>(start[t], b[t].a0, b[t].alive, h, st[0], block,
                                                         pure_kepler[t], stage_fractions<M>[0] == 0.0, start_other[t],
                                                         start_other_known[t]);
                    any_stabilised[t] = L::any(stabilised[t]);
                    any_cowell[t] = L::any(b[t].alive && !stabilised[t]);
                    stage_work = stage_work | any_cowell[t] | (any_stabilised[t] & !pure_kepler[t]);
                }
                make_encke_references<E, stage_fractions<M>, stage_at_rest<M>>(
                    start, stabilised, any_stabilised, pure_kepler, batches, h, block.mu_central, reference);
            }
            static_for<E>([&](auto j) {
                constexpr std::size_t J = decltype(j)::value;
                const auto stage_of = [&](std::size_t t) {
                    vec3<V> position = b[t].r;  // the stage's absolute position, for the torque (set below)
                    V position_r5 = V(1.0);     // |position|^5
                    if (!Stabilise || any_cowell[t]) {
                        cowell_force<NB, V> force{b[t].a0, st, block.mu_central, b[t].h_a0, minus_mu_h};
                        Step::template stage<J>(b[t].r, b[t].v, h, force, s[t]);
                        position = force.last_position;
                        position_r5 = force.last_r5;
                    }
                    if constexpr (Stabilise) {
                        if (any_stabilised[t] && !pure_kepler[t]) {
                            encke_force<NB, V, E, stage_fractions<M>> force{
                                b[t].r,    b[t].a0, st, &reference[t], stabilised[t], b[t].h_a0,
                                start_other_known[t] ? &start_other[t] : nullptr};
                            deviation_stage<Step, J>(h, force, deviation[t]);
                            position = any_cowell[t] ? select3(stabilised[t], force.last_position, position)
                                                     : force.last_position;
                            position_r5 = any_cowell[t] ? L::select(stabilised[t], force.last_r5, position_r5)
                                                        : force.last_r5;
                        }
                    }
                    if constexpr (with_attitude) {
                        if (at[t].any)
                            AttStep::template stage<J>(position, position_r5, at[t].a, h, torques, at[t].s);
                    }
                };
                if (stage_work && (!fused || J > 1 || n == 0)) for_each_batch<G_stages>(batches, stage_of);
            });
            const bool next_step = fused && n + 1 < block.n_steps;
            const V h_next(next_step ? block.h[n + 1] : 0.0);
            const V minus_mu_h_next(next_step ? -block.mu_central * block.h[n + 1] : 0.0);
            const bool h_changes = next_step && block.h[n + 1] != block.h[n];
            const stage_bodies* st_next = block.stages + (n + 1) * E;
            for (std::size_t t = 0; t < batches; ++t) {
                vec3<V> r1 = b[t].r;
                vec3<V> v1 = b[t].v;
                if (!Stabilise || any_cowell[t]) Step::finish(r1, v1, h, s[t]);
                if (Stabilise && any_stabilised[t]) {
                    // Rectification: the new osculating state, the reference's
                    // end point plus the deviation. In a pure-Kepler batch the
                    // deviation stays +0 and is added all the same: an
                    // end-point coordinate of -0 becomes +0 there as it does
                    // in a batch that integrates its deviation.
                    vec3<V> dr{V(0.0), V(0.0), V(0.0)}, dv = dr;
                    if (!pure_kepler[t]) deviation_finish<Step>(dr, dv, h, deviation[t]);
                    r1 = select3(stabilised[t], reference[t].r_end + dr, r1);
                    v1 = select3(stabilised[t], reference[t].v_end + dv, v1);
                }
                if constexpr (deferred_checks) {
                    if (!start_r2_reused || !next_step) closest_r2[t] = L::min(closest_r2[t], norm2(r1));
                    b[t].r = r1;
                    b[t].v = v1;
                    if constexpr (with_attitude) {
                        if (at[t].any) {
                            quat<V> q1;
                            vec3<V> w1;
                            AttStep::finish(at[t].a, h, at[t].s, q1, w1);
                            at[t].a.q = q1;
                            at[t].a.omega = w1;
                        }
                    }
                    if constexpr (fused) {
                        if (next_step) {
                            if (h_changes) b[t].h_a0 = h_next * b[t].a0;
                            cowell_force<NB, V> force{b[t].a0, st_next, block.mu_central, b[t].h_a0,
                                                      minus_mu_h_next};
                            Step::template stage<0>(b[t].r, b[t].v, h_next, force, s[t]);
                            if constexpr (start_r2_reused) closest_r2[t] = L::min(closest_r2[t], force.last_r2);
                            if constexpr (E > 1)
                                Step::template stage<1>(b[t].r, b[t].v, h_next, force, s[t]);
                        }
                    }
                } else {
                    bool accepted = false;
                    if constexpr (with_attitude) {
                        if (at[t].any) {
                            quat<V> q1;
                            vec3<V> w1;
                            AttStep::finish(at[t].a, h, at[t].s, q1, w1);
                            accept_coupled_step(b[t], at[t], r1, v1, q1, w1, block);
                            accepted = true;
                        }
                    }
                    if (!accepted) accept_step(b[t], r1, v1, block);
                }
                if constexpr (Stabilise)
                    b[t].stabilised =
                        L::select(stabilised[t] && b[t].alive, b[t].stabilised + V(1.0), b[t].stabilised);
            }
        }
        if constexpr (deferred_checks) {
            bool replay = false;
            for (std::size_t t = 0; t < batches; ++t) {
                const lane_health<V> end = check_state(b[t].r, b[t].v, block);
                mask healthy = end.finite && closest_r2[t] >= V(block.impact_radius_sq);
                if constexpr (with_attitude) {
                    if (at[t].any) healthy = healthy && (attitude_finite(at[t].a.q, at[t].a.omega) || !at[t].a.has);
                }
                replay = replay || L::any(b[t].alive && !healthy);
            }
            if (replay) {
                // The whole tile again, checked every step: the same lane
                // order (order_tile_lanes reads only the unchanged arrays)
                // and the same arithmetic. Rare: a lane fails once.
                failed += replay_checked<M, NB, V, Stabilise, AttStep>(la, i, i + batches * W, block);
                continue;
            }
        }
        for (std::size_t t = 0; t < batches; ++t) {
            if constexpr (with_attitude) {
                if (at[t].any) {
                    // (Deferred checks: lanes without attitude, frozen or pad
                    // lanes computed on with stand-ins; they store what they loaded.)
                    if (deferred_checks && !L::all(b[t].alive && at[t].a.has))
                        restore_attitude(la.attitude, lane + t * W, b[t].alive && at[t].a.has, at[t].a);
                    store_attitude(la.attitude, lane + t * W, at[t].a);
                }
            }
            if constexpr (deferred_checks) {
                // Frozen and pad lanes computed on unchecked: their stored state is the loaded one.
                if (!L::all(b[t].alive)) {
                    const std::size_t* l = lane + t * W;
                    const vec3<V> r0{gather<V>(la.x, l), gather<V>(la.y, l), gather<V>(la.z, l)};
                    const vec3<V> v0{gather<V>(la.vx, l), gather<V>(la.vy, l), gather<V>(la.vz, l)};
                    b[t].r = select3(b[t].alive, b[t].r, r0);
                    b[t].v = select3(b[t].alive, b[t].v, v0);
                }
            }
            failed += store_batch(la, lane + t * W, b[t]);
        }
    }
    return failed;
}

// The checked run of a tile with a failed lane, out of line: flatten would
// otherwise inline a second copy of the whole kernel into the first, which
// slows the common path (measured: stabilised RK4 ~20% slower).
template <method_id M, int NB, class V, bool Stabilise, class AttStep>
[[gnu::noinline]] std::size_t replay_checked(const lane_arrays& la, std::size_t begin, std::size_t end,
                                             const step_block& block) noexcept {
    return run_tiles<M, NB, V, Stabilise, AttStep, true>(la, begin, end, block);
}

template <method_id M, int NB, class V, class AttStep = no_attitude>
std::size_t run_block(const lane_arrays& la, std::size_t begin, std::size_t end, const step_block& block) noexcept {
    return block.stabilise == stabilise_mode_code::off
               ? run_tiles<M, NB, V, false, AttStep, false>(la, begin, end, block)
               : run_tiles<M, NB, V, true, AttStep, false>(la, begin, end, block);
}

// The table of one ISA: every method x every third-body count, without and
// with attitude.
template <class V>
kernel_table make_kernel_table() noexcept {
    kernel_table table{};
    table.batch_lanes = lane_ops<V>::width;
    schemes::for_each_method([&](auto m) {
        constexpr method_id M = decltype(m)::value;
        using Step = step_for<M>;
        static_assert(Step::evaluations == schemes::evaluation_fractions<M>().size());
        table.run[int(M)][0] = &run_block<M, 0, V>;
        table.run[int(M)][1] = &run_block<M, 1, V>;
        table.run[int(M)][2] = &run_block<M, 2, V>;
        using AttStep = attitude_step_for<M>;
        table.run_attitude[int(M)][0] = &run_block<M, 0, V, AttStep>;
        table.run_attitude[int(M)][1] = &run_block<M, 1, V, AttStep>;
        table.run_attitude[int(M)][2] = &run_block<M, 2, V, AttStep>;
    });
    return table;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
