// One SIMD batch of lanes while a block runs: its registers, the health
// check of a state (finite, outside the central body), and loading, storing
// and accepting a step with the per-lane freeze that keeps one failed lane
// from touching its neighbours.
#pragma once

#include <cstddef>

#include "attitude_lanes.hpp"
#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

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
inline std::size_t store_batch(const lane_arrays& la, const std::size_t* lane,
                               const batch_state<V>& b) noexcept {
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
// the central body, or that met it inside the step (`crossed`,
// impact_events.hpp), keeps its old state, gets a status code and stops.
// `decayed`: lanes whose new state lies below the decay altitude (general
// kernels with an atmosphere); those still healthy otherwise stop with status
// decayed, their old state kept.
template <class V>
inline void retire_decayed(batch_state<V>& b, const typename lane_ops<V>::mask& decayed) noexcept {
    using L = lane_ops<V>;
    const auto d = b.alive && decayed;
    b.code = L::select(d, V(double(lane_status::decayed)), b.code);
    b.alive = b.alive && !d;
}

template <class V>
inline void accept_step(batch_state<V>& b, const vec3<V>& r1, const vec3<V>& v1,
                        const typename lane_ops<V>::mask& crossed, const step_block& block,
                        const typename lane_ops<V>::mask& decayed) noexcept {
    lane_health<V> health = check_state(r1, v1, block);
    health.outside = health.outside && !crossed;
    retire_unhealthy(b, health);
    retire_decayed(b, decayed);
    b.r = select3(b.alive, r1, b.r);
    b.v = select3(b.alive, v1, b.v);
}

// After a step with attitude: as accept_step, and a lane with attitude whose
// new q or omega is not finite is retired too (its whole state kept).
template <class V, class AttStep>
inline void accept_coupled_step(batch_state<V>& b, attitude_tile<AttStep, V>& at, const vec3<V>& r1,
                                const vec3<V>& v1, const quat<V>& q1, const vec3<V>& w1,
                                const typename lane_ops<V>::mask& crossed, const step_block& block,
                                const typename lane_ops<V>::mask& decayed) noexcept {
    lane_health<V> health = check_state(r1, v1, block);
    health.outside = health.outside && !crossed;
    health.finite = health.finite && (attitude_finite(q1, w1) || !at.a.has);
    retire_unhealthy(b, health);
    retire_decayed(b, decayed);
    b.r = select3(b.alive, r1, b.r);
    b.v = select3(b.alive, v1, b.v);
    accept_attitude(at.a, b.alive && at.a.has, q1, w1);
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
