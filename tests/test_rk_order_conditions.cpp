// Algebraic checks of the Runge-Kutta tableaux in kernels/schemes/rk_tableaux.hpp:
// consistency (c = row sums of A), explicitness, stage counts (SPEC.md Table
// 1), and the Butcher order conditions over all rooted trees, so that every
// tableau has *exactly* its nominal order - a mistyped coefficient shows up
// as a failing tree here long before it shows up in a convergence plot.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "rooted_trees.hpp"
#include "schemes/method_schemes.hpp"
#include "schemes/rk_tableaux.hpp"
#include "swarmprop/methods.hpp"

using namespace swarmprop::schemes;
using swarmprop::testing::compute_elementary_weights;
using swarmprop::testing::generate_rooted_trees;
using swarmprop::testing::rooted_tree;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Order 9 is needed to show that the eighth-order table is not of order 9.
const std::vector<rooted_tree>& trees_up_to_order_9() {
    static const std::vector<rooted_tree> trees = generate_rooted_trees(9);
    return trees;
}

// The order conditions are compared relative to 1/gamma(t), which ranges from
// 1 down to 1/9! over these trees, so an absolute tolerance would be
// meaningless for the tall trees. The observed relative residuals of the
// correct tables are <= 4e-15 (rounding of the coefficients and of the sums);
// 1e-12 leaves a wide margin, while for every table the worst condition of
// order p+1 misses by more than 6e-2 relative.
constexpr double order_tolerance = 1e-12;
constexpr double violated_margin = 1e-6;

template <std::size_t S>
void check_order_is_exactly(const explicit_rk_tableau<S>& tab, int order) {
    const auto& trees = trees_up_to_order_9();
    const auto weights = compute_elementary_weights(tab, trees);
    double worst_next_order = 0.0;
    for (std::size_t k = 0; k < trees.size(); ++k) {
        const double relative_residual =
            std::fabs(weights.phi[k] * trees[k].gamma - 1.0);
        if (trees[k].order <= order) {
            INFO("tree #" << k << " of order " << trees[k].order
                          << ", gamma = " << trees[k].gamma
                          << ", b.g(t) = " << weights.phi[k]);
            CHECK(relative_residual <= order_tolerance);
        } else if (trees[k].order == order + 1) {
            worst_next_order = std::max(worst_next_order, relative_residual);
        }
    }
    // At least one condition of order p+1 must fail by far more than
    // rounding, otherwise the nominal order understates the method (or the
    // weights of a different member of a pair were copied).
    INFO("largest relative residual at order " << order + 1 << ": "
                                               << worst_next_order);
    CHECK(worst_next_order > violated_margin);
}

// Row-sum condition c_j = sum_i a_ji and a strictly lower triangular A. Each
// stored coefficient carries a relative rounding error <= eps/2 and the sum
// adds at most (S-1) more, so S * eps * sum_i |a_ji| bounds the discrepancy
// between two correctly rounded representations of the same rational.
template <std::size_t S>
void check_consistency(const explicit_rk_tableau<S>& tab) {
    for (std::size_t j = 0; j < S; ++j) {
        double sum = 0.0, sum_abs = 0.0;
        for (std::size_t i = 0; i < j; ++i) {
            sum += tab.a[j][i];
            sum_abs += std::fabs(tab.a[j][i]);
        }
        INFO("stage " << j + 1 << ": c = " << tab.c[j] << ", row sum = " << sum);
        CHECK(std::fabs(sum - tab.c[j]) <= S * eps * sum_abs);
        for (std::size_t i = j; i < S; ++i) {
            INFO("a[" << j << "][" << i << "] on or above the diagonal");
            CHECK(tab.a[j][i] == 0.0);
        }
    }
}

}  // namespace

TEST_CASE("rooted trees are counted correctly up to order 9", "[schemes][rk]") {
    // OEIS A000081: 1, 1, 2, 4, 9, 20, 48, 115, 286 rooted trees of order 1..9.
    const std::vector<int> expected{1, 1, 2, 4, 9, 20, 48, 115, 286};
    std::vector<int> counted(expected.size(), 0);
    for (const auto& t : trees_up_to_order_9()) {
        ++counted.at(static_cast<std::size_t>(t.order - 1));
    }
    CHECK(counted == expected);
}

TEST_CASE("tree densities match hand-computed values", "[schemes][rk]") {
    // Order 3: the bushy tree [tau, tau] has gamma 3 and the tall tree
    // [[tau]] has gamma 6; together with 1/gamma = 1/3 and 1/6 these are the
    // textbook conditions b.c^2 = 1/3 and b.A c = 1/6.
    std::vector<double> order3;
    for (const auto& t : trees_up_to_order_9()) {
        if (t.order == 3) order3.push_back(t.gamma);
    }
    std::sort(order3.begin(), order3.end());
    CHECK(order3 == std::vector<double>{3.0, 6.0});

    // The tallest tree of order n has gamma = n!, the bushiest has gamma = n.
    double max_gamma9 = 0.0, min_gamma9 = 1e300;
    for (const auto& t : trees_up_to_order_9()) {
        if (t.order == 9) {
            max_gamma9 = std::max(max_gamma9, t.gamma);
            min_gamma9 = std::min(min_gamma9, t.gamma);
        }
    }
    CHECK(max_gamma9 == 362880.0);
    CHECK(min_gamma9 == 9.0);
}

TEST_CASE("stage counts follow SPEC.md Table 1", "[schemes][rk]") {
    CHECK(euler_tableau.stages == 1);
    CHECK(rk2a_tableau.stages == 2);
    CHECK(rk2b_tableau.stages == 2);
    CHECK(rk3_tableau.stages == 3);
    CHECK(rk4_tableau.stages == 4);
    CHECK(rk5_tableau.stages == 6);
    CHECK(rk6_tableau.stages == 8);
    CHECK(rk7_tableau.stages == 11);
    CHECK(rk8_tableau.stages == 13);
}

TEST_CASE("tableaux are explicit and c equals the row sums of A",
          "[schemes][rk]") {
    SECTION("euler") { check_consistency(euler_tableau); }
    SECTION("rk2a") { check_consistency(rk2a_tableau); }
    SECTION("rk2b") { check_consistency(rk2b_tableau); }
    SECTION("rk3") { check_consistency(rk3_tableau); }
    SECTION("rk4") { check_consistency(rk4_tableau); }
    SECTION("rk5") { check_consistency(rk5_tableau); }
    SECTION("rk6") { check_consistency(rk6_tableau); }
    SECTION("rk7") { check_consistency(rk7_tableau); }
    SECTION("rk8") { check_consistency(rk8_tableau); }
}

TEST_CASE("euler has order exactly 1", "[schemes][rk]") {
    check_order_is_exactly(euler_tableau, 1);
}

TEST_CASE("rk2a (Heun) has order exactly 2", "[schemes][rk]") {
    check_order_is_exactly(rk2a_tableau, 2);
}

TEST_CASE("rk2b (midpoint) has order exactly 2", "[schemes][rk]") {
    check_order_is_exactly(rk2b_tableau, 2);
}

TEST_CASE("rk3 (Kutta) has order exactly 3", "[schemes][rk]") {
    check_order_is_exactly(rk3_tableau, 3);
}

TEST_CASE("rk4 (classical) has order exactly 4", "[schemes][rk]") {
    check_order_is_exactly(rk4_tableau, 4);
}

TEST_CASE("rk5 (Dormand-Prince 5(4)) has order exactly 5", "[schemes][rk]") {
    check_order_is_exactly(rk5_tableau, 5);
}

TEST_CASE("rk6 (Verner 6(5), DVERK) has order exactly 6", "[schemes][rk]") {
    check_order_is_exactly(rk6_tableau, 6);
}

TEST_CASE("rk7 (Fehlberg 7(8), 11 stages) has order exactly 7",
          "[schemes][rk]") {
    check_order_is_exactly(rk7_tableau, 7);
}

TEST_CASE("rk8 (Fehlberg 7(8), 13 stages) has order exactly 8",
          "[schemes][rk]") {
    check_order_is_exactly(rk8_tableau, 8);
}

// The order the kernels see (scheme_of<M>::order: the rotational step
// truncates dexp^-1 by it, kernels/attitude_rk.hpp) is the registry's, and
// the tableau really has it.
TEST_CASE("the kernels' Runge-Kutta orders are the registry's and the tableaux'", "[schemes][rk]") {
    swarmprop::schemes::for_each_method([](auto m) {
        constexpr swarmprop::method_id M = decltype(m)::value;
        using S = scheme_of<M>;
        if constexpr (S::kind == scheme_kind::runge_kutta) {
            INFO(swarmprop::method(M).name);
            CHECK(S::order == swarmprop::method(M).order);
            check_order_is_exactly(S::data, S::order);
        }
    });
}
