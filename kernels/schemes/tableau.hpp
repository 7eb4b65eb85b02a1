// The shape of a coefficient set, shared by the registry (src/) and the
// kernels (kernels/). Pure constexpr data: no ISA-dependent code here.
#pragma once

#include <cstddef>

namespace swarmprop::schemes {

// Explicit Runge-Kutta tableau with S stages (Butcher notation):
//   k_j = h f(t + c_j h, y + sum_{i<j} a_ji k_i),  y_{n+1} = y_n + sum_j b_j k_j.
// The technote's alpha_j, beta_ji, gamma_j are c_{j+1}, a_{j+1,i}, b_j.
template <std::size_t S>
struct explicit_rk_tableau {
    static constexpr std::size_t stages = S;
    double c[S];
    double a[S][S];  // strictly lower triangular; a[j][i] for i < j
    double b[S];
};

// A symmetric composition of the second-order drift-kick-drift leapfrog
// (Yoshida 1990): substep k has length w[k] h. M substeps, M force evaluations.
template <std::size_t M>
struct leapfrog_composition {
    static constexpr std::size_t substeps = M;
    double w[M];
};

}  // namespace swarmprop::schemes
