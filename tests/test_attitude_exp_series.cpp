// The power series of the exponential map (kernels/attitude_exp_series.hpp)
// against the closed forms in long double: within one ulp on their range
// phi <= 1, and the closed-form fallback beyond it. The kernel header is
// instantiated here for plain doubles in a namespace of this test's own (no
// ISA flags: the scalar path's arithmetic, fma through std::fma).
#include <catch2/catch.hpp>

#include <cmath>

#define SWARMPROP_KERNEL_NS test_exp_series
#include "attitude_exp_series.hpp"
#undef SWARMPROP_KERNEL_NS

namespace {

namespace k = swarmprop::kernels::test_exp_series;

// |B_2n| / (2n)! for n = 1..N from the recurrence sum_{j<m} C(m+1, j) B_j = -(m+1) B_m,
// written as B_m / m! = -sum_{j<m} (B_j / j!) / (m + 1 - j)!: independent of
// the kernel's table, in long double.
struct c_series {
    long double coefficient[30];  // of x^k, k = 0..29: |B_(2k+2)| / (2k+2)!
    c_series() {
        long double b[62];  // B_m / m!
        long double inv_factorial[63];
        inv_factorial[0] = 1.0L;
        for (int i = 1; i < 63; ++i) inv_factorial[i] = inv_factorial[i - 1] / i;
        b[0] = 1.0L;
        for (int m = 1; m < 62; ++m) {
            long double sum = 0.0L;
            for (int j = 0; j < m; ++j) sum += b[j] * inv_factorial[m + 1 - j];
            b[m] = -sum;
        }
        for (int kk = 0; kk < 30; ++kk) coefficient[kk] = std::fabs(b[2 * kk + 2]);
    }
    long double operator()(long double x) const {
        long double p = 0.0L;
        for (int kk = 29; kk >= 0; --kk) p = p * x + coefficient[kk];
        return p;
    }
};

struct reference {
    long double cos_half, sinc_half, dexp_c;
};

// For x <= 4 the 30 terms of c's series leave < 1e-30; its closed form
// (1 - y cot y) / (4 y^2), y = phi/2, cancels for small phi and is used as a
// second check above x = 1/4.
reference exact(double x, const c_series& c) {
    const long double phi = std::sqrt(static_cast<long double>(x));
    const long double y = phi / 2;
    reference r{std::cos(y), x == 0.0 ? 0.5L : std::sin(y) / phi, c(x)};
    if (x >= 0.25) {
        const long double closed = (1.0L - y * std::cos(y) / std::sin(y)) / (4.0L * y * y);
        CHECK(std::fabs(closed - r.dexp_c) < 1e-18L);
    }
    return r;
}

// The error in ulps of the double nearest to the exact value.
double ulps(double got, long double exact_value) {
    const double nearest = static_cast<double>(exact_value);
    return static_cast<double>(std::fabs(static_cast<long double>(got) - exact_value)) /
           (std::nextafter(std::fabs(nearest), INFINITY) - std::fabs(nearest));
}

}  // namespace

TEST_CASE("the exponential map's power series are within one ulp for phi <= 1", "[attitude][exp-map]") {
    const c_series c;
    double worst_cos = 0.0, worst_sinc = 0.0, worst_c = 0.0;
    for (int i = 0; i <= 4096; ++i) {
        // x from 0 up to the bound 1, denser near 0 (x = (i/4096)^2), and the bound itself.
        const double t = i / 4096.0;
        const double x = t * t;
        REQUIRE(x <= k::exp_series_bound);
        const k::exp_coefficients<double> got = k::exp_coefficients_of<true>(x);
        const reference want = exact(x, c);
        worst_cos = std::max(worst_cos, ulps(got.cos_half, want.cos_half));
        worst_sinc = std::max(worst_sinc, ulps(got.sinc_half, want.sinc_half));
        worst_c = std::max(worst_c, ulps(got.dexp_c, want.dexp_c));
    }
    INFO("worst errors (ulp): cos(phi/2) " << worst_cos << ", sin(phi/2)/phi " << worst_sinc << ", c "
                                           << worst_c);
    CHECK(worst_cos <= 1.0);
    CHECK(worst_sinc <= 1.0);
    CHECK(worst_c <= 1.0);
    // phi = 0 exactly: the identity rotation and c = 1/12 to rounding.
    const k::exp_coefficients<double> zero = k::exp_coefficients_of<true>(0.0);
    CHECK(zero.cos_half == 1.0);
    CHECK(zero.sinc_half == 0.5);
    CHECK(zero.dexp_c == 1.0 / 12.0);
}

TEST_CASE("beyond phi = 1 the closed forms take over, continuous at the bound", "[attitude][exp-map]") {
    const c_series c;
    // Just above the bound and up to phi = 2 (x = 4): sincos-based, a few ulps
    // for cos and sin/phi; c loses digits to cancellation (~16 ulp measured).
    for (const double x : {std::nextafter(1.0, 2.0), 1.01, 1.5, 2.25, 3.0, 4.0}) {
        const k::exp_coefficients<double> got = k::exp_coefficients_of<true>(x);
        const reference want = exact(x, c);
        INFO("x = " << x);
        CHECK(ulps(got.cos_half, want.cos_half) <= 4.0);
        CHECK(ulps(got.sinc_half, want.sinc_half) <= 4.0);
        CHECK(ulps(got.dexp_c, want.dexp_c) <= 64.0);
    }
    // The two sides of the bound agree to rounding.
    const k::exp_coefficients<double> below = k::exp_coefficients_of<true>(1.0);
    const k::exp_coefficients<double> above = k::exp_coefficients_of<true>(std::nextafter(1.0, 2.0));
    CHECK(std::fabs(above.cos_half - below.cos_half) < 1e-15);
    CHECK(std::fabs(above.sinc_half - below.sinc_half) < 1e-15);
    CHECK(std::fabs(above.dexp_c - below.dexp_c) < 1e-15);
    // Without c (the orientation update) the same two functions.
    const k::exp_coefficients<double> no_c = k::exp_coefficients_of<false>(0.3);
    const k::exp_coefficients<double> with_c = k::exp_coefficients_of<true>(0.3);
    CHECK(no_c.cos_half == with_c.cos_half);
    CHECK(no_c.sinc_half == with_c.sinc_half);
}
