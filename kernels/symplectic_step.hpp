// Symmetric compositions of the drift-kick-drift leapfrog (Yoshida 1990):
// substep k of length w_k h is
//   drift r += (w_k h / 2) v;  kick v += w_k h A(t, r);  drift r += (w_k h / 2) v,
// with the time advancing with every drift. Adjacent drifts are merged, so M
// substeps cost M evaluations (the technote counts one more: it evaluates at
// both ends of every substep, or its first kick is not shared). Stage k is
// "drift, then kick k"; finish() is the last drift.
#pragma once

#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <const auto& C>
struct composition_step {
    static constexpr std::size_t evaluations = C.substeps;

    // Drift coefficient before kick k (k = 0..M), in units of h.
    static constexpr double drift(std::size_t k) {
        if (k == 0) return 0.5 * C.w[0];
        if (k == C.substeps) return 0.5 * C.w[C.substeps - 1];
        return 0.5 * (C.w[k - 1] + C.w[k]);
    }

    template <class V>
    struct scratch {
        vec3<V> r, v;  // the state between substeps
    };

    template <std::size_t K, class V, class Force>
    static void stage(const vec3<V>& r, const vec3<V>& v, const V& h, Force& force,
                      scratch<V>& s) noexcept {
        constexpr double d = drift(K);
        if constexpr (K == 0) {
            s.r = fma3(V(d) * h, v, r);
            s.v = v;
        } else {
            s.r = fma3(V(d) * h, s.v, s.r);
        }
        s.v = fma3(V(C.w[K]) * h, force(stage_index<K>{}, s.r), s.v);
    }

    template <class V>
    static void finish(vec3<V>& r, vec3<V>& v, const V& h, const scratch<V>& s) noexcept {
        constexpr double d = drift(C.substeps);
        r = fma3(V(d) * h, s.v, s.r);
        v = s.v;
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
