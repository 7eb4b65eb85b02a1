// The accelerations a step type integrates, as functors called
// force(stage_index<j>{}, r) at every stage j of a step (see rk_step.hpp).
// cowell_force: the full acceleration at the absolute position r (SPEC
// section 1). Encke's deviation model is in encke.hpp.
// Every functor records the absolute position of its last evaluation in
// last_position, and |r|^5 there in last_r5: couplings that need them (the
// gravity-gradient torque, 3 mu/|r|^5) read them after the stage whatever the
// mode.
#pragma once

#include "force_call.hpp"
#include "gravity.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <int NB, class V, bool Env = false>
struct cowell_force {
    const vec3<V>& a0;            // constant extra acceleration of the lanes
    const stage_bodies* stages;   // the step's stage data, one per evaluation
    double mu;                    // central body's GM
    const vec3<V>& h_a0;          // h a0, formed once per step by the caller
    V minus_mu_h;                 // -mu h of this step
    // Env: the lanes' area-to-mass coefficients (drag, radiation pressure).
    const area_mass<V>* am = nullptr;
    vec3<V> last_position{};
    V last_r5{};
    // |r|^2 at the last evaluation: for a step whose first one is at r
    // itself, the deferred impact check's |r1|^2 of the step before
    // (tile_runner.hpp).
    V last_r2{};

    // The general kernels' functor takes the velocity too (drag).
    static constexpr bool needs_velocity = Env;

    template <std::size_t J>
    vec3<V> operator()(stage_index<J>, const vec3<V>& r) noexcept
        requires(!Env)
    {
        using L = lane_ops<V>;
        last_position = r;
        // (The same r2 and r2 sqrt(r2) as in acceleration(): the compiler
        // computes them once; the torque pays one multiplication.)
        const V r2 = norm2(r);
        last_r2 = r2;
        last_r5 = r2 * (r2 * L::sqrt(r2));
        return acceleration<NB, Env>(r, a0, stages[J], mu);
    }

    template <std::size_t J>
    vec3<V> operator()(stage_index<J>, const vec3<V>& r, const vec3<V>& v) noexcept
        requires Env
    {
        using L = lane_ops<V>;
        last_position = r;
        const V r2 = norm2(r);
        last_r2 = r2;
        const V r3 = r2 * L::sqrt(r2);
        last_r5 = r2 * r3;
        return fma3(V(-mu) / r3, r, others<J>(r, v));
    }

    // h A(r), the stage increment of the Runge-Kutta steps: h is folded into
    // the central term's coefficient, -mu h / |r|^3, and into h a0, which
    // saves the three products h A per stage (of ~25 multiply-unit
    // operations per evaluation, which compete with the sqrt and div).
    template <std::size_t J>
    vec3<V> scaled(stage_index<J>, const vec3<V>& r, const V& h) noexcept
        requires(!Env)
    {
        using L = lane_ops<V>;
        last_position = r;
        const V r2 = norm2(r);
        last_r2 = r2;
        const V r3 = r2 * L::sqrt(r2);
        last_r5 = r2 * r3;
        const V k = minus_mu_h / r3;
        if constexpr (NB == 0)
            return fma3(k, r, h_a0);
        else
            return fma3(k, r, h * perturbing_acceleration<NB, Env>(r, a0, stages[J]));
    }

    template <std::size_t J>
    vec3<V> scaled(stage_index<J>, const vec3<V>& r, const vec3<V>& v, const V& h) noexcept
        requires Env
    {
        using L = lane_ops<V>;
        last_position = r;
        const V r2 = norm2(r);
        last_r2 = r2;
        const V r3 = r2 * L::sqrt(r2);
        last_r5 = r2 * r3;
        const V k = minus_mu_h / r3;
        const stage_bodies& st = stages[J];
        // Without any of the environment's forces at this stage the sum is
        // the point-mass kernels' own (h a0 formed once per step).
        if (NB == 0 && !st.geopotential && !st.atmosphere && !st.radiation_pressure) return fma3(k, r, h_a0);
        return fma3(k, r, h * others<J>(r, v));
    }

  private:
    // Everything but the central term: a0, third bodies, geopotential and
    // radiation pressure (perturbing_acceleration), and drag.
    template <std::size_t J>
    vec3<V> others(const vec3<V>& r, const vec3<V>& v) const noexcept {
        const stage_bodies& st = stages[J];
        vec3<V> small = perturbing_acceleration<NB, Env>(r, a0, st, am);
        if (st.atmosphere) small = small + drag_acceleration(r, v, am->cd, st);
        return small;
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
