// The accelerations a step type integrates, as functors called
// force(stage_index<j>{}, r) at every stage j of a step (see rk_step.hpp).
// cowell_force: the full acceleration at the absolute position r (SPEC
// section 1). Encke's deviation model is in encke_force.hpp.
// Every functor records the absolute position of its last evaluation in
// last_position, and |r|^5 there in last_r5: couplings that need them (the
// gravity-gradient torque, 3 mu/|r|^5) read them after the stage whatever the
// mode.
#pragma once

#include "gravity.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <int NB, class V>
struct cowell_force {
    vec3<V> a0;                   // constant extra acceleration of the lanes
    const stage_bodies* stages;   // the step's stage data, one per evaluation
    double mu;                    // central body's GM
    vec3<V> last_position{};
    V last_r5{};

    template <std::size_t J>
    vec3<V> operator()(stage_index<J>, const vec3<V>& r) noexcept {
        using L = lane_ops<V>;
        last_position = r;
        // (The same r2 and r2 sqrt(r2) as in acceleration(): the compiler
        // computes them once; the torque pays one multiplication.)
        const V r2 = norm2(r);
        last_r5 = r2 * (r2 * L::sqrt(r2));
        return acceleration<NB>(r, a0, stages[J], mu);
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
