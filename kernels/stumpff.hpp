// Stumpff functions c_k(psi) = sum_j (-psi)^j / (2j + k)!, k = 0..3, per lane,
// for either sign of psi (elliptic psi > 0, hyperbolic psi < 0) with no
// transcendental library call: psi is divided by 4 until |psi| <= 1/2, the
// series are summed there, and the quadrupling formulas (Danby 1988,
// "Fundamentals of Celestial Mechanics", sec. 6.9; Stumpff 1959)
//   c0(4z) = 2 c0(z)^2 - 1,  c1(4z) = c0(z) c1(z),
//   c2(4z) = c1(z)^2 / 2,    c3(4z) = (c3(z) + c1(z) c2(z)) / 4
// climb back. Only +, *, fma and exact scalings by 4 are used, so the result
// is the same on every ISA that has a fused multiply-add (scalar, AVX2,
// AVX-512); SSE2 rounds its multiply-adds twice.
#pragma once

#include "lane_math.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <class V>
struct stumpff_values {
    V c0, c1, c2, c3;
};

// Where the series is summed. At |z| <= 1/2 the terms of c2 and c3 beyond
// j = 9 are below 1e-21 of the sum.
inline constexpr double stumpff_series_limit = 0.5;
// |psi| beyond ~4^30 * 0.5 would mean cosh(sqrt|psi|) overflows long before;
// the cap keeps the loop finite for inf and NaN (which stay non-finite).
inline constexpr int stumpff_max_quarterings = 40;

template <class V>
inline stumpff_values<V> stumpff_any(const V& psi) noexcept {
    using L = lane_ops<V>;
    V z = psi;
    V quarterings(0.0);
    auto large = L::abs(z) > V(stumpff_series_limit);
    for (int i = 0; i < stumpff_max_quarterings && L::any(large); ++i) {
        z = L::select(large, V(0.25) * z, z);
        quarterings = L::select(large, quarterings + V(1.0), quarterings);
        large = L::abs(z) > V(stumpff_series_limit);
    }
    // Horner in -z of sum_{j=0..9} (-z)^j / (2j+k)! for k = 2 and 3.
    constexpr double inv_fact[24] = {1.0,
                                     1.0,
                                     1.0 / 2,
                                     1.0 / 6,
                                     1.0 / 24,
                                     1.0 / 120,
                                     1.0 / 720,
                                     1.0 / 5040,
                                     1.0 / 40320,
                                     1.0 / 362880,
                                     1.0 / 3628800,
                                     1.0 / 39916800,
                                     1.0 / 479001600,
                                     1.0 / 6227020800.0,
                                     1.0 / 87178291200.0,
                                     1.0 / 1307674368000.0,
                                     1.0 / 20922789888000.0,
                                     1.0 / 355687428096000.0,
                                     1.0 / 6402373705728000.0,
                                     1.0 / 121645100408832000.0,
                                     1.0 / 2432902008176640000.0,
                                     1.0 / 51090942171709440000.0,
                                     1.0 / 1124000727777607680000.0,
                                     1.0 / 25852016738884976640000.0};
    const V minus_z = -z;
    V c2(inv_fact[20]);
    V c3(inv_fact[21]);
    for (int j = 8; j >= 0; --j) {
        c2 = L::fma(c2, minus_z, V(inv_fact[2 * j + 2]));
        c3 = L::fma(c3, minus_z, V(inv_fact[2 * j + 3]));
    }
    stumpff_values<V> c{L::fma(minus_z, c2, V(1.0)), L::fma(minus_z, c3, V(1.0)), c2, c3};
    for (int i = 0; i < stumpff_max_quarterings && L::any(quarterings > V(double(i))); ++i) {
        const auto m = quarterings > V(double(i));
        const V c3n = V(0.25) * L::fma(c.c1, c.c2, c.c3);
        const V c2n = V(0.5) * (c.c1 * c.c1);
        const V c1n = c.c0 * c.c1;
        const V c0n = L::fma(V(2.0) * c.c0, c.c0, V(-1.0));
        c = {L::select(m, c0n, c.c0), L::select(m, c1n, c.c1), L::select(m, c2n, c.c2),
             L::select(m, c3n, c.c3)};
    }
    return c;
}

// Short arcs (|psi| <= 1e-2: a step of up to ~1/60 of an orbit, every LEO
// step below a minute) need five terms of each series: the first omitted,
// psi^5/12! and psi^5/13!, is below 5e-19 of c2 and c3.
inline constexpr double stumpff_short_limit = 1e-2;

template <class V>
inline stumpff_values<V> stumpff_short(const V& psi) noexcept {
    using L = lane_ops<V>;
    const V minus_z = -psi;
    const V c2 = L::fma(L::fma(L::fma(L::fma(minus_z, V(1.0 / 3628800), V(1.0 / 40320)), minus_z, V(1.0 / 720)),
                               minus_z, V(1.0 / 24)),
                        minus_z, V(1.0 / 2));
    const V c3 = L::fma(L::fma(L::fma(L::fma(minus_z, V(1.0 / 39916800), V(1.0 / 362880)), minus_z, V(1.0 / 5040)),
                               minus_z, V(1.0 / 120)),
                        minus_z, V(1.0 / 6));
    return {L::fma(minus_z, c2, V(1.0)), L::fma(minus_z, c3, V(1.0)), c2, c3};
}

// Each lane by its own |psi|: the short series, or the general evaluation
// (which the batch only computes when one of the lanes it cares about needs it).
template <class V>
inline stumpff_values<V> stumpff(const V& psi, const typename lane_ops<V>::mask& care) noexcept {
    using L = lane_ops<V>;
    const auto short_arc = L::abs(psi) <= V(stumpff_short_limit);
    stumpff_values<V> s = stumpff_short(psi);
    if (!L::all(short_arc || !care)) {
        const stumpff_values<V> a = stumpff_any(psi);
        s = {L::select(short_arc, s.c0, a.c0), L::select(short_arc, s.c1, a.c1), L::select(short_arc, s.c2, a.c2),
             L::select(short_arc, s.c3, a.c3)};
    }
    return s;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
