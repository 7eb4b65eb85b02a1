// How the steps ask a force functor for an acceleration (force_models.hpp,
// encke.hpp). Functors that depend on the velocity too (drag: the general
// kernels' Cowell force, needs_velocity) are given the stage's velocity,
// which the step supplies as a callable: the point-mass and Encke functors
// never call it, so a step forms no velocity stage it does not need.
#pragma once

#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// For the callers whose functors never need it (Encke's deviation).
struct no_velocity {
    template <class T = void>
    void operator()() const noexcept {}
};

template <class Force>
inline constexpr bool needs_velocity = [] {
    if constexpr (requires { Force::needs_velocity; })
        return Force::needs_velocity;
    else
        return false;
}();

// force(j, r), or force(j, r, v) with v = velocity_of().
template <class Force, std::size_t J, class V, class VelocityOf>
inline vec3<V> force_at(Force& force, stage_index<J> j, const vec3<V>& r, VelocityOf&& velocity_of) noexcept {
    if constexpr (needs_velocity<Force>)
        return force(j, r, velocity_of());
    else
        return force(j, r);
}

// h force(r) of any force functor; the functor's own `scaled` form where it
// has one.
template <class Force, std::size_t J, class V, class VelocityOf>
inline vec3<V> scaled_force(Force& force, stage_index<J> j, const vec3<V>& r, const V& h,
                            VelocityOf&& velocity_of) noexcept {
    if constexpr (needs_velocity<Force>)
        return force.scaled(j, r, velocity_of(), h);
    else if constexpr (requires { force.scaled(j, r, h); })
        return force.scaled(j, r, h);
    else
        return h * force(j, r);
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
