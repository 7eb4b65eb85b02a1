// Arithmetic on "lane vectors": a plain double (the scalar path) or an xsimd
// batch. Kernels are written once against lane_ops<V>.
//
// Reproducibility: every TU is built with -ffp-contract=off, so a*b+c is two
// roundings unless fma() is called. fma() is a fused, correctly rounded
// multiply-add on the scalar path (std::fma), AVX2+FMA and AVX-512, so those
// three give identical bits; SSE2 has no FMA instruction and rounds twice.
//
// Included only by the kernel TUs (cmake/swarmprop_kernels.cmake), inside their ISA's namespace
// SWARMPROP_KERNEL_NS, so that inline functions compiled with different ISA
// flags never merge at link time (one-definition rule).
#pragma once

#include <cmath>
#include <cstddef>
#include <immintrin.h>
#include <xsimd/xsimd.hpp>

#include "kernel_api.hpp"

// A kernel's common path is one function with everything inlined into it
// (GCC's inlining limits would otherwise leave calls to the stages and the
// force inside the loops). The build turns this off for the ISAs that serve
// as references, not for speed (SWARMPROP_KERNEL_INLINE_ALL=0, see
// cmake/swarmprop_kernels.cmake): compiling them so would cost most of the
// build's time.
#if !defined(SWARMPROP_KERNEL_INLINE_ALL) || SWARMPROP_KERNEL_INLINE_ALL
#define SWARMPROP_KERNEL_FLATTEN [[gnu::flatten]]
#else
#define SWARMPROP_KERNEL_FLATTEN
#endif

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <class V>
struct lane_ops;

template <>
struct lane_ops<double> {
    using mask = bool;
    static constexpr std::size_t width = 1;
    static double load(const double* p) noexcept { return *p; }
    static void store(double* p, double v) noexcept { *p = v; }
    static double fma(double a, double b, double c) noexcept { return std::fma(a, b, c); }
    // a b - c and c - a b, fused: exactly fma(a, b, -c) and fma(-a, b, c)
    // (negation is exact), without a separate negation on any ISA.
    static double fms(double a, double b, double c) noexcept { return std::fma(a, b, -c); }
    static double fnma(double a, double b, double c) noexcept { return std::fma(-a, b, c); }
    static double sqrt(double a) noexcept { return std::sqrt(a); }
    static double select(bool m, double a, double b) noexcept { return m ? a : b; }
    static bool any(bool m) noexcept { return m; }
    static bool all(bool m) noexcept { return m; }
    static double abs(double a) noexcept { return std::fabs(a); }
    static double max(double a, double b) noexcept { return a > b ? a : b; }
    static double min(double a, double b) noexcept { return a < b ? a : b; }
    static double nearbyint(double a) noexcept { return std::nearbyint(a); }
};

template <class A>
struct lane_ops<xsimd::batch<double, A>> {
    using V = xsimd::batch<double, A>;
    using mask = xsimd::batch_bool<double, A>;
    static constexpr std::size_t width = V::size;
    static V load(const double* p) noexcept { return V::load_aligned(p); }
    static void store(double* p, const V& v) noexcept { v.store_aligned(p); }
    static V fma(const V& a, const V& b, const V& c) noexcept {
#if defined(__AVX512F__)
        // xsimd 8.1 has no fused avx512f::fma (it falls back to a*b+c).
        if constexpr (std::is_same_v<A, xsimd::avx512f>) return V(_mm512_fmadd_pd(a, b, c));
#endif
        return xsimd::fma(a, b, c);
    }
    // (xsimd 8.1 negates on AVX-512 as 0 - x, an extra instruction that also
    // loses the sign of zero; these need no negation.)
    static V fms(const V& a, const V& b, const V& c) noexcept {
#if defined(__AVX512F__)
        if constexpr (std::is_same_v<A, xsimd::avx512f>) return V(_mm512_fmsub_pd(a, b, c));
#endif
        return xsimd::fms(a, b, c);
    }
    static V fnma(const V& a, const V& b, const V& c) noexcept {
#if defined(__AVX512F__)
        if constexpr (std::is_same_v<A, xsimd::avx512f>) return V(_mm512_fnmadd_pd(a, b, c));
#endif
        return xsimd::fnma(a, b, c);
    }
    static V sqrt(const V& a) noexcept { return xsimd::sqrt(a); }
    static V select(const mask& m, const V& a, const V& b) noexcept { return xsimd::select(m, a, b); }
    static bool any(const mask& m) noexcept { return xsimd::any(m); }
    static bool all(const mask& m) noexcept { return xsimd::all(m); }
    static V abs(const V& a) noexcept { return xsimd::abs(a); }
    // a > b ? a : b (and a < b ? a : b) per lane, written out so NaN handling is
    // the same on every ISA.
    static V max(const V& a, const V& b) noexcept { return xsimd::select(a > b, a, b); }
    static V min(const V& a, const V& b) noexcept { return xsimd::select(a < b, a, b); }
    // Round to nearest, ties to even (the default rounding mode, as std::nearbyint).
    static V nearbyint(const V& a) noexcept { return xsimd::nearbyint(a); }
};

template <class V>
struct vec3 {
    V x, y, z;
};

template <class V>
inline vec3<V> load3(const double* x, const double* y, const double* z, std::size_t i) noexcept {
    using L = lane_ops<V>;
    return {L::load(x + i), L::load(y + i), L::load(z + i)};
}

template <class V>
inline void store3(double* x, double* y, double* z, std::size_t i, const vec3<V>& v) noexcept {
    using L = lane_ops<V>;
    L::store(x + i, v.x);
    L::store(y + i, v.y);
    L::store(z + i, v.z);
}

template <class V>
inline vec3<V> operator+(const vec3<V>& a, const vec3<V>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
inline vec3<V> operator-(const vec3<V>& a, const vec3<V>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
inline vec3<V> operator*(const V& s, const vec3<V>& a) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}

// s * a + b, fused.
template <class V>
inline vec3<V> fma3(const V& s, const vec3<V>& a, const vec3<V>& b) noexcept {
    using L = lane_ops<V>;
    return {L::fma(s, a.x, b.x), L::fma(s, a.y, b.y), L::fma(s, a.z, b.z)};
}

template <class V>
inline V dot(const vec3<V>& a, const vec3<V>& b) noexcept {
    using L = lane_ops<V>;
    return L::fma(a.x, b.x, L::fma(a.y, b.y, a.z * b.z));
}

template <class V>
inline V norm2(const vec3<V>& a) noexcept {
    return dot(a, a);
}

template <class V>
inline vec3<V> select3(const typename lane_ops<V>::mask& m, const vec3<V>& a, const vec3<V>& b) noexcept {
    using L = lane_ops<V>;
    return {L::select(m, a.x, b.x), L::select(m, a.y, b.y), L::select(m, a.z, b.z)};
}

// One component of W lanes of a tile, gathered through the tile's lane order.
template <class V>
inline V gather(const double* p, const std::size_t* lane) noexcept {
    using L = lane_ops<V>;
    alignas(64) double g[L::width];
    for (std::size_t l = 0; l < L::width; ++l) g[l] = p[lane[l]];
    return L::load(g);
}

template <class V>
inline void scatter(double* p, const std::size_t* lane, const V& v) noexcept {
    using L = lane_ops<V>;
    alignas(64) double g[L::width];
    L::store(g, v);
    for (std::size_t l = 0; l < L::width; ++l) p[lane[l]] = g[l];
}

// The index of a stage within a step, as a type: force models are called with
// it so that stage-dependent data (body positions, reference orbits) is picked
// at compile time.
template <std::size_t J>
using stage_index = std::integral_constant<std::size_t, J>;

// Tag of the step forms that start from rest (d = 0, d' = 0: Encke's
// deviation, kernels/encke.hpp); see rk_step.hpp and symplectic_step.hpp.
struct from_rest {};

// Calls f(std::integral_constant<std::size_t, I>{}) for I = 0..N-1, unrolled at
// compile time so that tableau coefficients are constants (zeros vanish).
template <std::size_t N, class F>
inline void static_for(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (f(std::integral_constant<std::size_t, I>{}), ...);
    }(std::make_index_sequence<N>{});
}

// Calls f(t) for every batch t < batches: G at a time written out at compile
// time, so that the compiler interleaves the independent batches' long
// dependency chains (sqrt, div, Horner) instead of leaving the out-of-order
// window to find them (measured, RK4 two-body, 65,536 objects: 3.1 -> 2.7 ns
// per object-step with G = 4 in the stage loop; G = 8 no better), then the
// rest one by one.
template <std::size_t G, class F>
inline void for_each_batch(std::size_t batches, F&& f) noexcept {
    std::size_t t = 0;
    if constexpr (G > 1)
        for (; t + G <= batches; t += G) static_for<G>([&](auto g) { f(t + g); });
    for (; t < batches; ++t) f(t);
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
