// Symmetric compositions of the drift-kick-drift leapfrog (Yoshida 1990):
// substep k of length w_k h is
//   drift r += (w_k h / 2) v;  kick v += w_k h A(t, r);  drift r += (w_k h / 2) v,
// with the time advancing with every drift. Adjacent drifts are merged, so M
// substeps cost M evaluations (the technote counts one more: it evaluates at
// both ends of every substep, or its first kick is not shared). Stage k is
// "drift, then kick k"; finish() is the last drift.
#pragma once

#include "force_call.hpp"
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
        // (A velocity-dependent force, drag, sees the velocity before the
        // kick: the leapfrog's explicit form, no longer symplectic for it.)
        s.v = fma3(V(C.w[K]) * h, force_at(force, stage_index<K>{}, s.r, [&] { return s.v; }), s.v);
    }

    // From rest (Encke's deviation, kernels/encke.hpp: r = v = 0 at the step
    // start): the first drift leaves the position exactly zero (+0), so kick
    // 0 takes the force functor's acceleration at rest - the general stage's
    // value, bit for bit, without evaluating the central term there. Later
    // substeps are the general ones (they do not read r and v).
    template <std::size_t K>
    static constexpr bool at_rest() {
        return K == 0;
    }

    template <std::size_t K, class V, class Force>
    static void stage(from_rest, const V& h, Force& force, scratch<V>& s) noexcept {
        const vec3<V> zero{V(0.0), V(0.0), V(0.0)};
        if constexpr (K == 0) {
            s.r = zero;
            s.v = fma3(V(C.w[0]) * h, force.at_rest(stage_index<0>{}), zero);
        } else {
            stage<K>(zero, zero, h, force, s);
        }
    }

    template <class V>
    static void finish(vec3<V>& r, vec3<V>& v, const V& h, const scratch<V>& s) noexcept {
        constexpr double d = drift(C.substeps);
        r = fma3(V(d) * h, s.v, s.r);
        v = s.v;
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
