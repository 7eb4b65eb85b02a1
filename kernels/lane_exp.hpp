// exp of a lane vector, written over lane_ops<V> (fma only through
// lane_ops::fma), so that the scalar path, AVX2+FMA and AVX-512 give the same
// bits, as the rest of the kernels (std::exp and xsimd::exp are different
// approximations). Used by the atmospheres' exponential layers.
//
// Method: x = k ln2 + y with ln2 split in two (ln2_hi has 32 significant
// bits, so k ln2_hi is exact for |k| < 2^20), |y| <= ln2/2, exp(y) by its
// Taylor series to degree 13 (the remainder y^14/14! < 3e-18 at |y| = 0.347,
// below half an ulp of exp(y) >= 0.7), then the factor 2^k as a product of
// exact powers of two picked by the bits of |k| (no bit manipulation: the same
// on every path). Accurate to about 1 ulp; x below -708 gives 0 (the
// densities there are far below anything a drag force resolves), x above 709
// gives exp(709) (the layers' exponents stay far below), NaN stays NaN.
#pragma once

#include <limits>

#include "lane_math.hpp"
#include "lane_trig.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <class V>
inline V lane_exp(const V& x) noexcept {
    using L = lane_ops<V>;
    constexpr double log2e = 0x1.71547652b82fep+0;
    constexpr double ln2_hi = 0x1.62e42fefa0000p-1;
    constexpr double ln2_lo = 0x1.cf79abc9e3b3ap-40;
    const V xc = L::min(L::max(x, V(-708.0)), V(709.0));  // (NaN passes through as x)
    const V k = round_to_integer(xc * V(log2e));
    V y = L::fma(k, V(-ln2_hi), xc);
    y = L::fma(k, V(-ln2_lo), y);
    // Taylor: sum y^j / j!, Horner from degree 13 down.
    constexpr double inverse_factorial[14] = {1.0,
                                              1.0,
                                              1.0 / 2.0,
                                              1.0 / 6.0,
                                              1.0 / 24.0,
                                              1.0 / 120.0,
                                              1.0 / 720.0,
                                              1.0 / 5040.0,
                                              1.0 / 40320.0,
                                              1.0 / 362880.0,
                                              1.0 / 3628800.0,
                                              1.0 / 39916800.0,
                                              1.0 / 479001600.0,
                                              1.0 / 6227020800.0};
    V p(inverse_factorial[13]);
    for (int j = 12; j >= 0; --j) p = L::fma(p, y, V(inverse_factorial[j]));
    // 2^k = prod over the bits of |k| of 2^(+-2^i): every factor and partial
    // product is a power of two within range (|k| <= 1022 here), so exact.
    const auto negative = k < V(0.0);
    V rest = L::abs(k);
    V scale(1.0);
    double power = 2.0;  // 2^(2^i)
    for (int i = 0; i < 10; ++i) {
        const V half = round_to_integer(rest * V(0.5) - V(0.25));  // floor(rest / 2) for whole rest >= 0
        const auto bit = rest - (half + half) != V(0.0);
        scale = L::select(bit, scale * L::select(negative, V(1.0 / power), V(power)), scale);
        rest = half;
        power = power * power;
    }
    // (|k| < 1024 needs bits 0..9; k = 1023 or -1022 at the clamps.)
    const V result = p * scale;
    const V nan(std::numeric_limits<double>::quiet_NaN());
    return L::select(x != x, nan, L::select(x < V(-708.0), V(0.0), result));
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
