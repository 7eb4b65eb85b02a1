// The gravity micro-kernel: point-mass accelerations and nothing else, over
// structure-of-arrays positions that stay in L1, many independent SIMD batches
// in flight. No integrator, no state update, no checks: its evaluations per
// second are what the square roots and divisions of SPEC section 1's formula
//   A(r) = -mu_c r/|r|^3 + sum_b mu_b [ (r_b - r)/|r_b - r|^3 - r_b/|r_b|^3 ]
// allow on this machine (one sqrt and one div per point mass), the yardstick
// for every method's throughput (bench/, issue 5). Same operation count per
// point mass as kernels/gravity.hpp, written separately so it stays bare.
#pragma once

#include "gravity_limit_api.hpp"
#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <int NB, class V>
inline vec3<V> point_mass_pull(const vec3<V>& r, const stage_bodies& st, double mu) noexcept {
    using L = lane_ops<V>;
    const V r2 = norm2(r);
    const V k = V(-mu) / (r2 * L::sqrt(r2));
    vec3<V> a = k * r;
    static_for<NB>([&](auto b_index) {
        constexpr std::size_t b = decltype(b_index)::value;
        const vec3<V> d{V(st.position[b][0]) - r.x, V(st.position[b][1]) - r.y, V(st.position[b][2]) - r.z};
        const V d2 = norm2(d);
        const V kb = V(st.mu[b]) / (d2 * L::sqrt(d2));
        a = a + vec3<V>{L::fma(kb, d.x, V(-st.indirect[b][0])), L::fma(kb, d.y, V(-st.indirect[b][1])),
                        L::fma(kb, d.z, V(-st.indirect[b][2]))};
    });
    return a;
}

// Batches in flight per loop iteration: enough independent sqrt/div chains
// to cover their latency. Measured on the AVX-512 machine: 16 batches give
// ~3% more evaluations per second than 8.
inline constexpr std::size_t limit_batches = 16;

template <int NB, class V>
[[gnu::flatten]] void gravity_limit_run(const gravity_limit_arrays& g, const stage_bodies& st, double mu,
                                        std::size_t repeats) noexcept {
    using L = lane_ops<V>;
    constexpr std::size_t W = L::width;
    for (std::size_t rep = 0; rep < repeats; ++rep) {
        std::size_t i = 0;
        for (; i + limit_batches * W <= g.lanes; i += limit_batches * W) {
            static_for<limit_batches>([&](auto t_index) {
                const std::size_t j = i + decltype(t_index)::value * W;
                const vec3<V> a = point_mass_pull<NB>(load3<V>(g.x, g.y, g.z, j), st, mu);
                store3(g.ax, g.ay, g.az, j, load3<V>(g.ax, g.ay, g.az, j) + a);
            });
        }
        for (; i < g.lanes; i += W) {
            const vec3<V> a = point_mass_pull<NB>(load3<V>(g.x, g.y, g.z, i), st, mu);
            store3(g.ax, g.ay, g.az, i, load3<V>(g.ax, g.ay, g.az, i) + a);
        }
    }
}

template <class V>
gravity_limit_table make_gravity_limit_table() noexcept {
    return {lane_ops<V>::width,
            {&gravity_limit_run<0, V>, &gravity_limit_run<1, V>, &gravity_limit_run<2, V>}};
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
