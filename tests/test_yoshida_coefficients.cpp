// Algebraic checks of the Yoshida (1990) composition weights in
// kernels/schemes/yoshida.hpp.
//
// For a symmetric composition of a symmetric second-order method, order 2n
// requires sum w = 1 and sum w^(2k+1) = 0 for k = 1..n-1, but these odd-power
// sums are NECESSARY conditions only: from order 6 on, further conditions
// from nested commutators in the BCH expansion must hold as well (Yoshida
// 1990 solves the full set; see also McLachlan 1995, SIAM J. Sci. Comput. 16,
// 151). Passing here therefore guards against typos and wrong signs, not
// against every possible error; the convergence tests establish the order.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>

#include "schemes/yoshida.hpp"

using namespace swarmprop::schemes;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <std::size_t M>
double power_sum(const leapfrog_composition<M>& comp, int p) {
    double s = 0.0;
    for (double w : comp.w) s += std::pow(w, p);
    return s;
}

template <std::size_t M>
double abs_power_sum(const leapfrog_composition<M>& comp, int p) {
    double s = 0.0;
    for (double w : comp.w) s += std::pow(std::fabs(w), p);
    return s;
}

// Rounding error of evaluating sum w^p in double: each term has relative
// error <= p eps (pow and the stored weight), plus M-1 additions.
template <std::size_t M>
double rounding_bound(const leapfrog_composition<M>& comp, int p) {
    return static_cast<double>(p + M) * eps * abs_power_sum(comp, p);
}

// Yoshida prints his sixth- and eighth-order weights to 15 significant
// digits, so each printed w_k (k >= 1) is off the exact root by up to half a
// unit in its 15th digit, delta_k. With w0 = 1 - 2 sum_{k>=1} w_k the
// residual R_p = w0^p + 2 sum w_k^p moves, to first order, by
//   dR_p/dw_k = 2 p (w_k^(p-1) - w0^(p-1)),
// so |R_p| <= sum_k |dR_p/dw_k| delta_k for the exact root's neighbours.
// For SY8 this is ~7e-13 at p = 5 and ~3e-12 at p = 7 (the exactly evaluated
// residuals of the printed digits are 1.9e-13 and 1.0e-12; solutions A and D
// of the same table behave alike), so a fixed 1e-13 would reject correct
// data. A slip in the 14th or an earlier digit of one of the large weights
// still moves R_7 well past this bound (see the last test case).
template <std::size_t M>
double truncation_bound(const leapfrog_composition<M>& comp, int p) {
    const std::size_t centre = M / 2;
    const double w0 = comp.w[centre];
    double bound = 0.0;
    for (std::size_t k = centre + 1; k < M; ++k) {
        const double w = comp.w[k];
        const double half_unit_15th_digit =
            0.5 * std::pow(10.0, std::floor(std::log10(std::fabs(w))) - 14.0);
        bound += 2.0 * p *
                 std::fabs(std::pow(w, p - 1) - std::pow(w0, p - 1)) *
                 half_unit_15th_digit;
    }
    return bound;
}

template <std::size_t M>
void check_sum_and_symmetry(const leapfrog_composition<M>& comp) {
    INFO("sum w = " << power_sum(comp, 1));
    CHECK(std::fabs(power_sum(comp, 1) - 1.0) <= rounding_bound(comp, 1));
    for (std::size_t k = 0; k < M; ++k) {
        INFO("substep " << k);
        CHECK(comp.w[k] == comp.w[M - 1 - k]);
    }
}

// Printed-digit weights: the condition holds up to truncation and rounding.
template <std::size_t M>
void check_vanishing_power_sum(const leapfrog_composition<M>& comp, int p) {
    const double tol = truncation_bound(comp, p) + rounding_bound(comp, p);
    INFO("sum w^" << p << " = " << power_sum(comp, p) << ", tolerance " << tol);
    CHECK(std::fabs(power_sum(comp, p)) <= tol);
}

}  // namespace

TEST_CASE("the 2^(1/3) literal is the cube root of two", "[schemes][yoshida]") {
    const double r = yoshida_detail::cube_root_of_two;
    CHECK(std::fabs(r * r * r - 2.0) <= 4.0 * eps * 2.0);
    // Its neighbours are strictly worse, i.e. it is the closest double.
    const double below = std::nextafter(r, 0.0), above = std::nextafter(r, 2.0);
    CHECK(std::fabs(r * r * r - 2.0) <= std::fabs(below * below * below - 2.0));
    CHECK(std::fabs(r * r * r - 2.0) <= std::fabs(above * above * above - 2.0));
}

TEST_CASE("substep counts follow SPEC.md section 4", "[schemes][yoshida]") {
    CHECK(sy2_composition.substeps == 1);
    CHECK(sy4_composition.substeps == 3);
    CHECK(sy6_composition.substeps == 7);
    CHECK(sy8_composition.substeps == 15);
    CHECK(sy2_composition.w[0] == 1.0);
}

TEST_CASE("weights sum to one and are symmetric", "[schemes][yoshida]") {
    SECTION("sy2") { check_sum_and_symmetry(sy2_composition); }
    SECTION("sy4") { check_sum_and_symmetry(sy4_composition); }
    SECTION("sy6") { check_sum_and_symmetry(sy6_composition); }
    SECTION("sy8") { check_sum_and_symmetry(sy8_composition); }
}

TEST_CASE("sy4 triple jump cancels the third-order error",
          "[schemes][yoshida]") {
    // Exact closed form: only double rounding remains.
    INFO("sum w^3 = " << power_sum(sy4_composition, 3));
    CHECK(std::fabs(power_sum(sy4_composition, 3)) <=
          rounding_bound(sy4_composition, 3) + 16.0 * eps);
    // ... and it is only fourth order: the fifth-power sum does not vanish.
    CHECK(std::fabs(power_sum(sy4_composition, 5)) > 1e-3);
}

TEST_CASE("sy6 (Table 1, solution A) satisfies the odd-power conditions",
          "[schemes][yoshida]") {
    check_vanishing_power_sum(sy6_composition, 3);
    check_vanishing_power_sum(sy6_composition, 5);
    // Sixth order only: sum w^7 = 0.888..., far from zero.
    CHECK(std::fabs(power_sum(sy6_composition, 7)) > 1e-3);
}

TEST_CASE("sy8 (Table 2, solution C) satisfies the odd-power conditions",
          "[schemes][yoshida]") {
    check_vanishing_power_sum(sy8_composition, 3);
    check_vanishing_power_sum(sy8_composition, 5);
    check_vanishing_power_sum(sy8_composition, 7);
}

TEST_CASE("the tolerance for printed digits is tight enough to catch a typo",
          "[schemes][yoshida]") {
    // A digit slip in the 13th significant digit of w6 (a transcription of
    // solution C in circulation reads 1.369349464169871 instead of
    // 1.36934946416871) must fail the seventh-power check.
    leapfrog_composition<15> slipped = sy8_composition;
    const double wrong_w6 = 1.369349464169871;
    const double shift = wrong_w6 - yoshida_detail::sy8_w6;
    slipped.w[1] = slipped.w[13] = wrong_w6;
    slipped.w[7] -= 2.0 * shift;  // keep sum w == 1, as the header would
    const double tol =
        truncation_bound(slipped, 7) + rounding_bound(slipped, 7);
    CHECK(std::fabs(power_sum(slipped, 7)) > 10.0 * tol);
}
