// Impacts inside a step. A step's end state can lie far above the surface
// while the object hit it within the step: a stabilised step of hours follows
// the conic of its start, which may pass its periapsis below the surface (an
// object released at rest at 7000 km falls in 386 s). Two detections:
//  - Cowell lanes: the stage samples of the step (the smallest |r|^2 over the
//    positions the method evaluates), kept by tile_runner;
//  - stabilised lanes: the conic of the step start. Its periapsis radius
//    q = p / (1 + e) (p = |r x v|^2 / mu, e^2 = 1 - p alpha) is tested without
//    a root or a division, and only lanes below the surface (a handful: those
//    about to fall) get the crossing time (surface_crossing_time,
//    kernel_api.hpp), which decides whether it lies within the step.
// A lane so detected stops with status impact at the state of its step start
// (its last good state, like every failed lane) and its event time is that of
// the crossing.
#pragma once

#include "kepler_lanes.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// Lanes whose start conic has its periapsis radius q below `radius`:
// q < R  <=>  p < R (1 + e)  <=>  P - mu R < mu R e  (P = p mu = |r x v|^2),
// i.e. P < mu R, or (P - mu R)^2 < (mu R)^2 e^2 with e^2 = 1 - P alpha / mu.
// P = r^2 v^2 - (r.v)^2 = r0^2 v0^2 - mu sigma0^2 from what the Kepler start
// holds (Lagrange's identity); its cancellation for near-radial lanes only
// sends them to the exact scalar test, which they need anyway.
template <class V>
inline typename lane_ops<V>::mask periapsis_below(const kepler_start<V>& k, double mu,
                                                  double radius) noexcept {
    using L = lane_ops<V>;
    const V p_mu = L::fma(k.r0_norm * k.r0_norm, k.v0_sq, V(-mu) * (k.sigma0 * k.sigma0));
    const V mu_r(mu * radius);
    const V gap = p_mu - mu_r;
    const V e2 = L::max(L::fma(-p_mu * V(1.0 / mu), k.alpha, V(1.0)), V(0.0));
    return gap < V(0.0) || gap * gap < (mu_r * mu_r) * e2;
}

// The crossing times of the lanes of `low` within a step of h from (r, v):
// NaN where there is none within it (and for the lanes outside `low`).
template <class V>
inline V crossing_times(const vec3<V>& r, const vec3<V>& v, const typename lane_ops<V>::mask& low, double h,
                        double mu, double radius) noexcept {
    using L = lane_ops<V>;
    constexpr std::size_t W = L::width;
    alignas(64) double x[6][W], flag[W], out[W];
    L::store(x[0], r.x);
    L::store(x[1], r.y);
    L::store(x[2], r.z);
    L::store(x[3], v.x);
    L::store(x[4], v.y);
    L::store(x[5], v.z);
    L::store(flag, L::select(low, V(1.0), V(0.0)));
    for (std::size_t l = 0; l < W; ++l) {
        out[l] = std::numeric_limits<double>::quiet_NaN();
        if (flag[l] == 0.0) continue;
        const double rl[3] = {x[0][l], x[1][l], x[2][l]};
        const double vl[3] = {x[3][l], x[4][l], x[5][l]};
        out[l] = surface_crossing_time(rl, vl, mu, radius, h);
    }
    return L::load(out);
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
