// Butcher tableaux of the explicit Runge-Kutta schemes RK1..RK8 (SPEC.md
// section 3). Every coefficient is written as an exact rational evaluated in
// constexpr double arithmetic, so each entry is the correctly rounded value of
// the published fraction rather than a hand-truncated decimal. Rows of `a` list
// only their leading entries; aggregate initialisation zero-fills the rest.
// The algebraic order of every table is checked tree by tree in
// tests/test_rk_order_conditions.cpp.
#pragma once

#include "schemes/tableau.hpp"

namespace swarmprop::schemes {

// Forward Euler (RK1): y_{n+1} = y_n + h f(t_n, y_n).
inline constexpr explicit_rk_tableau<1> euler_tableau = {
    {0.0},
    {{}},
    {1.0},
};

// RK2(a), Heun's method (explicit trapezoidal rule); SPEC.md section 3.
inline constexpr explicit_rk_tableau<2> rk2a_tableau = {
    {0.0, 1.0},
    {
        {},
        {1.0},
    },
    {1.0 / 2.0, 1.0 / 2.0},
};

// RK2(b), explicit midpoint method; SPEC.md section 3.
inline constexpr explicit_rk_tableau<2> rk2b_tableau = {
    {0.0, 1.0 / 2.0},
    {
        {},
        {1.0 / 2.0},
    },
    {0.0, 1.0},
};

// RK3, Kutta's third-order method (W. Kutta 1901, "Beitrag zur
// naeherungsweisen Integration totaler Differentialgleichungen", Z. Math.
// Phys. 46, 435-453).
inline constexpr explicit_rk_tableau<3> rk3_tableau = {
    {0.0, 1.0 / 2.0, 1.0},
    {
        {},
        {1.0 / 2.0},
        {-1.0, 2.0},
    },
    {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0},
};

// RK4, the classical Runge-Kutta method (Kutta 1901); SPEC.md section 3.
inline constexpr explicit_rk_tableau<4> rk4_tableau = {
    {0.0, 1.0 / 2.0, 1.0 / 2.0, 1.0},
    {
        {},
        {1.0 / 2.0},
        {0.0, 1.0 / 2.0},
        {0.0, 0.0, 1.0},
    },
    {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
};

// RK5: Dormand & Prince (1980), "A family of embedded Runge-Kutta formulae",
// J. Comput. Appl. Math. 6, 19-26: the RK5(4)7M table on p. 23 (the
// "DOPRI5" coefficients). The fifth-order weights have b7 = 0, so the seventh
// (FSAL) stage only serves the embedded fourth-order error estimate; a
// fixed-step propagator drops it, leaving the six stages of SPEC.md Table 1.
inline constexpr explicit_rk_tableau<6> rk5_tableau = {
    {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0},
    {
        {},
        {1.0 / 5.0},
        {3.0 / 40.0, 9.0 / 40.0},
        {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
        {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
        {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
    },
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
};

// RK6: Verner's 8-stage 6(5) pair, J. H. Verner (1978), "Explicit Runge-Kutta
// methods with estimates of the local truncation error", SIAM J. Numer. Anal.
// 15, 772-790, in the form implemented by DVERK (Hull, Enright & Jackson 1976,
// Univ. of Toronto Dept. of Computer Science Tech. Rep. 100). The weights are
// the sixth-order ones (which skip stage 6); the fifth-order weights
// (13/160, 0, 2375/5984, 5/16, 12/85, 3/44, 0, 0) are not used. Note that
// c7 = 1/15 is out of order - this is as published.
inline constexpr explicit_rk_tableau<8> rk6_tableau = {
    {0.0, 1.0 / 6.0, 4.0 / 15.0, 2.0 / 3.0, 5.0 / 6.0, 1.0, 1.0 / 15.0, 1.0},
    {
        {},
        {1.0 / 6.0},
        {4.0 / 75.0, 16.0 / 75.0},
        {5.0 / 6.0, -8.0 / 3.0, 5.0 / 2.0},
        {-165.0 / 64.0, 55.0 / 6.0, -425.0 / 64.0, 85.0 / 96.0},
        {12.0 / 5.0, -8.0, 4015.0 / 612.0, -11.0 / 36.0, 88.0 / 255.0},
        {-8263.0 / 15000.0, 124.0 / 75.0, -643.0 / 680.0, -81.0 / 250.0, 2484.0 / 10625.0, 0.0},
        {3501.0 / 1720.0, -300.0 / 43.0, 297275.0 / 52632.0, -319.0 / 2322.0, 24068.0 / 84065.0, 0.0,
         3850.0 / 26703.0},
    },
    {3.0 / 40.0, 0.0, 875.0 / 2244.0, 23.0 / 72.0, 264.0 / 1955.0, 0.0, 125.0 / 11592.0, 43.0 / 616.0},
};

// The first N stages of a tableau, with new weights b: Fehlberg's embedded
// pairs share nodes and matrix between their two orders.
template <std::size_t N, std::size_t S>
constexpr explicit_rk_tableau<N> leading_stages(const explicit_rk_tableau<S>& t, const double (&b)[N]) {
    static_assert(N <= S);
    explicit_rk_tableau<N> out{};
    for (std::size_t j = 0; j < N; ++j) {
        out.c[j] = t.c[j];
        out.b[j] = b[j];
        for (std::size_t i = 0; i < N; ++i) out.a[j][i] = t.a[j][i];
    }
    return out;
}

// RK8: Fehlberg (1968), NASA TR R-287, Table X (RK7(8)): all 13 stages with
// the eighth-order weights (b1 = b11 = 0). Transcriptions of this table in
// circulation contain typos, e.g. a(13,10) = 19/41 instead of 12/41 and
// a(11,9) = 45/162 instead of 45/164; the values below are the ones that
// satisfy the row-sum and all 8th-order conditions (see the tests).
inline constexpr explicit_rk_tableau<13> rk8_tableau = {
    {0.0, 2.0 / 27.0, 1.0 / 9.0, 1.0 / 6.0, 5.0 / 12.0, 1.0 / 2.0, 5.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0, 1.0 / 3.0,
     1.0, 0.0, 1.0},
    {
        {},
        {2.0 / 27.0},
        {1.0 / 36.0, 1.0 / 12.0},
        {1.0 / 24.0, 0.0, 1.0 / 8.0},
        {5.0 / 12.0, 0.0, -25.0 / 16.0, 25.0 / 16.0},
        {1.0 / 20.0, 0.0, 0.0, 1.0 / 4.0, 1.0 / 5.0},
        {-25.0 / 108.0, 0.0, 0.0, 125.0 / 108.0, -65.0 / 27.0, 125.0 / 54.0},
        {31.0 / 300.0, 0.0, 0.0, 0.0, 61.0 / 225.0, -2.0 / 9.0, 13.0 / 900.0},
        {2.0, 0.0, 0.0, -53.0 / 6.0, 704.0 / 45.0, -107.0 / 9.0, 67.0 / 90.0, 3.0},
        {-91.0 / 108.0, 0.0, 0.0, 23.0 / 108.0, -976.0 / 135.0, 311.0 / 54.0, -19.0 / 60.0, 17.0 / 6.0,
         -1.0 / 12.0},
        {2383.0 / 4100.0, 0.0, 0.0, -341.0 / 164.0, 4496.0 / 1025.0, -301.0 / 82.0, 2133.0 / 4100.0,
         45.0 / 82.0, 45.0 / 164.0, 18.0 / 41.0},
        {3.0 / 205.0, 0.0, 0.0, 0.0, 0.0, -6.0 / 41.0, -3.0 / 205.0, -3.0 / 41.0, 3.0 / 41.0, 6.0 / 41.0,
         0.0},
        {-1777.0 / 4100.0, 0.0, 0.0, -341.0 / 164.0, 4496.0 / 1025.0, -289.0 / 82.0, 2193.0 / 4100.0,
         51.0 / 82.0, 33.0 / 164.0, 12.0 / 41.0, 0.0, 1.0},
    },
    {0.0, 0.0, 0.0, 0.0, 0.0, 34.0 / 105.0, 9.0 / 35.0, 9.0 / 35.0, 9.0 / 280.0, 9.0 / 280.0, 0.0,
     41.0 / 840.0, 41.0 / 840.0},
};

// RK7: Fehlberg (1968), "Classical fifth-, sixth-, seventh-, and eighth-order
// Runge-Kutta formulas with stepsize control", NASA TR R-287, Table X
// (RK7(8)): the first 11 stages with the seventh-order weights. Stages 12 and
// 13 exist only for the eighth-order formula, so the nodes and the matrix are
// taken from rk8_tableau above (one table, as Fehlberg prints it).
inline constexpr explicit_rk_tableau<11> rk7_tableau =
    leading_stages<11>(rk8_tableau, {41.0 / 840.0, 0.0, 0.0, 0.0, 0.0, 34.0 / 105.0, 9.0 / 35.0, 9.0 / 35.0,
                                     9.0 / 280.0, 9.0 / 280.0, 41.0 / 840.0});

}  // namespace swarmprop::schemes
