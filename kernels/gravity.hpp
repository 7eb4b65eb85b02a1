// Point-mass gravity of SPEC section 1, per lane:
//   A(t, r) = -mu_c r/|r|^3 + a_0 + sum_b mu_b [ (r_b - r)/|r_b - r|^3 - r_b/|r_b|^3 ].
// The per-stage body data (r_b, mu_b, and the indirect term mu_b r_b/|r_b|^3) is
// common to all lanes and comes precomputed in stage_bodies.
#pragma once

#include "environment_lanes.hpp"
#include "geopotential_lanes.hpp"
#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// Everything but the central body's point mass: a0, the geopotential's
// degrees 2..N when the run has one, plus each third body's tidal term.
// NB = number of third bodies (0, 1 or 2), a compile-time constant so that the
// two-body kernel carries no third-body code at all. Env: whether the kernel
// can meet the environment's forces at all (the general kernels, see
// block_runner.hpp); only those carry the run-time test of st.geopotential,
// whose out-of-line call would otherwise cost the point-mass kernels their
// registers (RK4 two-body ~25% slower with the test in every stage).
// With Env, also the solar radiation pressure of the lanes' cr_area_mass (am,
// non-null in the general kernels): like the geopotential a function of the
// position alone. (Drag, which needs the velocity, is added by the force
// functors: force_models.hpp.)
template <int NB, bool Env, class V>
inline vec3<V> perturbing_acceleration(const vec3<V>& r, const vec3<V>& a0, const stage_bodies& st,
                                       const area_mass<V>* am = nullptr) noexcept {
    using L = lane_ops<V>;
    vec3<V> small = a0;
    if constexpr (Env) {
        if (st.geopotential) small = small + geopotential_acceleration(r, st);
        if (st.radiation_pressure) small = small + radiation_pressure_acceleration(r, am->cr, st);
    }
    static_for<NB>([&](auto b_index) {
        constexpr std::size_t b = decltype(b_index)::value;
        const vec3<V> d{V(st.position[b][0]) - r.x, V(st.position[b][1]) - r.y,
                        V(st.position[b][2]) - r.z};
        const V d2 = norm2(d);
        const V k = V(st.mu[b]) / (d2 * L::sqrt(d2));
        // mu_b d/|d|^3 - mu_b r_b/|r_b|^3: the direct pull minus the central
        // body's own acceleration towards b.
        const vec3<V> tidal{L::fma(k, d.x, V(-st.indirect[b][0])), L::fma(k, d.y, V(-st.indirect[b][1])),
                            L::fma(k, d.z, V(-st.indirect[b][2]))};
        small = small + tidal;
    });
    return small;
}

// The small terms are summed first (a0 plus each body's tidal difference),
// then added to the dominant central term, so they are not rounded away one by
// one against ~9 m/s^2.
template <int NB, bool Env, class V>
inline vec3<V> acceleration(const vec3<V>& r, const vec3<V>& a0, const stage_bodies& st,
                            double mu_central) noexcept {
    using L = lane_ops<V>;
    const vec3<V> small = perturbing_acceleration<NB, Env>(r, a0, st);
    const V r2 = norm2(r);
    const V k = V(-mu_central) / (r2 * L::sqrt(r2));
    return fma3(k, r, small);
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
