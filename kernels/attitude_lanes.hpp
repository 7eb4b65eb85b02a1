// The rotational state of one SIMD batch while a block runs: loading it from
// swarm_state's attitude arrays, checking it, accepting a step, storing it.
// A lane has attitude when its I1 is non-zero (the propagator has checked
// that such lanes have valid moments). Lanes without attitude in a batch that
// has some are computed with harmless stand-in moments and never stored over.
#pragma once

#include "attitude_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <class V>
struct attitude_batch {
    quat<V> q;
    vec3<V> omega;
    rigid_body<V> body;
    typename lane_ops<V>::mask has;  // the lane carries attitude
};

template <class V>
inline V finite_probe(const V& sum) noexcept {
    return sum - sum;  // 0 for finite, NaN for NaN and +-inf
}

// Whether q and omega are finite, per lane. (A sum of the components: it
// would call |omega| > ~1e307 non-finite, but such a lane has stopped long
// before, at 2^24 rad per stage, lane_trig.hpp.)
template <class V>
inline typename lane_ops<V>::mask attitude_finite(const quat<V>& q, const vec3<V>& w) noexcept {
    const V sum = ((q.w + q.x) + (q.y + q.z)) + ((w.x + w.y) + w.z);
    return finite_probe(sum) == V(0.0);
}

// Loads the lanes lane[0..W) (the tile's lane order, tile_runner.hpp).
// Returns the lanes whose attitude data is all finite (true for lanes without
// attitude); `a.has` says which lanes have attitude at all.
template <class V>
inline typename lane_ops<V>::mask load_attitude(const attitude_arrays& aa, const std::size_t* lane,
                                                attitude_batch<V>& a) noexcept {
    using L = lane_ops<V>;
    a.q = {gather<V>(aa.q[0], lane), gather<V>(aa.q[1], lane), gather<V>(aa.q[2], lane), gather<V>(aa.q[3], lane)};
    a.omega = {gather<V>(aa.omega[0], lane), gather<V>(aa.omega[1], lane), gather<V>(aa.omega[2], lane)};
    const vec3<V> inertia{gather<V>(aa.inertia[0], lane), gather<V>(aa.inertia[1], lane),
                          gather<V>(aa.inertia[2], lane)};
    const vec3<V> torque{gather<V>(aa.torque[0], lane), gather<V>(aa.torque[1], lane),
                         gather<V>(aa.torque[2], lane)};
    const V damping = gather<V>(aa.damping, lane);
    a.has = inertia.x != V(0.0);
    // A batch of plain lanes only: nothing to prepare (its attitude stages are skipped).
    if (!L::any(a.has)) return a.has || !a.has;
    const V data_sum = ((inertia.x + inertia.y) + (inertia.z + damping)) + ((torque.x + torque.y) + torque.z);
    const auto finite = attitude_finite(a.q, a.omega) && finite_probe(data_sum) == V(0.0);
    // Stand-ins for lanes without attitude: a unit sphere with no torque.
    const vec3<V> one{V(1.0), V(1.0), V(1.0)};
    const vec3<V> zero{V(0.0), V(0.0), V(0.0)};
    a.body.inertia = select3(a.has, inertia, one);
    a.body.inv_inertia = {V(1.0) / a.body.inertia.x, V(1.0) / a.body.inertia.y, V(1.0) / a.body.inertia.z};
    const vec3<V>& m = a.body.inertia;
    a.body.cyclic_ratio = {m.z / m.y, m.x / m.z, m.y / m.x};
    a.body.cyclic_ratio_inv = {m.y / m.z, m.z / m.x, m.x / m.y};
    a.body.torque = select3(a.has, torque, zero);
    a.body.damping = L::select(a.has, damping, V(0.0));
    // (Quotients, not products with 1/I: one rounding each, once per block.)
    const vec3<V>& t = a.body.torque;
    a.body.euler_ratio = {(m.y - m.z) / m.x, (m.z - m.x) / m.y, (m.x - m.y) / m.z};
    a.body.torque_rate = {t.x / m.x, t.y / m.y, t.z / m.z};
    a.body.damping_rate = {a.body.damping / m.x, a.body.damping / m.y, a.body.damping / m.z};
    return finite || !a.has;
}

template <class V>
inline void store_attitude(const attitude_arrays& aa, const std::size_t* lane, const attitude_batch<V>& a) noexcept {
    scatter(aa.q[0], lane, a.q.w);
    scatter(aa.q[1], lane, a.q.x);
    scatter(aa.q[2], lane, a.q.y);
    scatter(aa.q[3], lane, a.q.z);
    scatter(aa.omega[0], lane, a.omega.x);
    scatter(aa.omega[1], lane, a.omega.y);
    scatter(aa.omega[2], lane, a.omega.z);
}

// Lanes not in `keep` get their stored q and omega back (the block-end
// check of block_runner.hpp: lanes that computed on unchecked).
template <class V>
inline void restore_attitude(const attitude_arrays& aa, const std::size_t* lane,
                             const typename lane_ops<V>::mask& keep, attitude_batch<V>& a) noexcept {
    using L = lane_ops<V>;
    a.q = {L::select(keep, a.q.w, gather<V>(aa.q[0], lane)), L::select(keep, a.q.x, gather<V>(aa.q[1], lane)),
           L::select(keep, a.q.y, gather<V>(aa.q[2], lane)), L::select(keep, a.q.z, gather<V>(aa.q[3], lane))};
    a.omega = {L::select(keep, a.omega.x, gather<V>(aa.omega[0], lane)),
               L::select(keep, a.omega.y, gather<V>(aa.omega[1], lane)),
               L::select(keep, a.omega.z, gather<V>(aa.omega[2], lane))};
}

// Takes the new rotational state for the lanes in `accept` (alive, with
// attitude); the others keep theirs bit for bit.
template <class V>
inline void accept_attitude(attitude_batch<V>& a, const typename lane_ops<V>::mask& accept, const quat<V>& q1,
                            const vec3<V>& w1) noexcept {
    using L = lane_ops<V>;
    a.q = {L::select(accept, q1.w, a.q.w), L::select(accept, q1.x, a.q.x), L::select(accept, q1.y, a.q.y),
           L::select(accept, q1.z, a.q.z)};
    a.omega = select3(accept, w1, a.omega);
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
