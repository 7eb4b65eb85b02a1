// One explicit Runge-Kutta step (SPEC section 3) of the first-order system
// y = (r, v), f = (v, A(t, r)), for any tableau known at compile time:
//   k_j = h f(t + c_j h, y + sum_{i<j} a_ji k_i),  y_{n+1} = y_n + sum_j b_j k_j.
//
// Written as stages (see block_runner.hpp): stage<j> computes k_j from the
// k_i already in the scratch, finish() forms y_{n+1}. force(stage_index<j>, r)
// is the acceleration at stage j (see force_models.hpp).
#pragma once

#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// sum_{i<N} w[i] k[i] over the non-zero weights (known at compile time): the
// first term is a product, the others fused multiply-adds, in ascending i.
template <std::size_t N, class W, class V>
inline vec3<V> weighted_sum(const W& w, const vec3<V>* k) noexcept {
    vec3<V> sum{V(0.0), V(0.0), V(0.0)};
    bool started = false;
    static_for<N>([&](auto i_index) {
        constexpr std::size_t i = decltype(i_index)::value;
        if (w[i] != 0.0) {
            sum = started ? fma3(V(w[i]), k[i], sum) : V(w[i]) * k[i];
            started = true;
        }
    });
    return sum;
}

template <const auto& T>
struct rk_step {
    static constexpr std::size_t evaluations = T.stages;

    template <class V>
    struct scratch {
        vec3<V> kr[T.stages];
        vec3<V> kv[T.stages];
    };

    template <std::size_t J, class V, class Force>
    static void stage(const vec3<V>& r, const vec3<V>& v, const V& h, Force& force,
                      scratch<V>& s) noexcept {
        if constexpr (J == 0) {
            s.kr[0] = h * v;
            s.kv[0] = h * force(stage_index<J>{}, r);
        } else {
            // The increment sum_i a_ji k_i is formed first and added to y
            // last, so the small increments are not rounded against |y|.
            const vec3<V> sr = weighted_sum<J>(T.a[J], s.kr);
            const vec3<V> sv = weighted_sum<J>(T.a[J], s.kv);
            s.kr[J] = h * (v + sv);
            s.kv[J] = h * force(stage_index<J>{}, r + sr);
        }
    }

    template <class V>
    static void finish(vec3<V>& r, vec3<V>& v, const V&, const scratch<V>& s) noexcept {
        r = r + weighted_sum<T.stages>(T.b, s.kr);
        v = v + weighted_sum<T.stages>(T.b, s.kv);
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
