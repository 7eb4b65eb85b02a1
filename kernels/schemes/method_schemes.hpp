// The one mapping from a method of the registry to its coefficient set. Both
// the kernels (which step to run) and the driver (at which times to place the
// bodies) read it, so the two cannot disagree.
#pragma once

#include <array>
#include <cstddef>

#include "schemes/rk_tableaux.hpp"
#include "schemes/yoshida.hpp"
#include "swarmprop/methods.hpp"

namespace swarmprop::schemes {

enum class scheme_kind { runge_kutta, linear, quadratic, composition };

template <method_id M>
struct scheme_of;

// (order: the tableau's classical order, as the registry states it and
// tests/test_rk_order_conditions.cpp proves; the rotational step truncates
// dexp^-1 by it, kernels/attitude_rk.hpp.)
#define SWARMPROP_RK_SCHEME(id, coefficients, p)                      \
    template <>                                                       \
    struct scheme_of<method_id::id> {                                 \
        static constexpr scheme_kind kind = scheme_kind::runge_kutta; \
        static constexpr const auto& data = coefficients;             \
        static constexpr int order = p;                               \
    }
#define SWARMPROP_SY_SCHEME(id, weights)                              \
    template <>                                                       \
    struct scheme_of<method_id::id> {                                 \
        static constexpr scheme_kind kind = scheme_kind::composition; \
        static constexpr const auto& data = weights;                  \
    }

SWARMPROP_RK_SCHEME(euler, euler_tableau, 1);
SWARMPROP_RK_SCHEME(rk2a, rk2a_tableau, 2);
SWARMPROP_RK_SCHEME(rk2b, rk2b_tableau, 2);
SWARMPROP_RK_SCHEME(rk3, rk3_tableau, 3);
SWARMPROP_RK_SCHEME(rk4, rk4_tableau, 4);
SWARMPROP_RK_SCHEME(rk5, rk5_tableau, 5);
SWARMPROP_RK_SCHEME(rk6, rk6_tableau, 6);
SWARMPROP_RK_SCHEME(rk7, rk7_tableau, 7);
SWARMPROP_RK_SCHEME(rk8, rk8_tableau, 8);
SWARMPROP_SY_SCHEME(sy2, sy2_composition);
SWARMPROP_SY_SCHEME(sy4, sy4_composition);
SWARMPROP_SY_SCHEME(sy6, sy6_composition);
SWARMPROP_SY_SCHEME(sy8, sy8_composition);
#undef SWARMPROP_RK_SCHEME
#undef SWARMPROP_SY_SCHEME

// L/s: a_n at t_n, a* at t_n+1. L/d: a** again at t_n+1. Q: t_n, t_n + h/2, t_n+1.
inline constexpr std::array<double, 2> ls_times = {0.0, 1.0};
inline constexpr std::array<double, 3> ld_times = {0.0, 1.0, 1.0};
inline constexpr std::array<double, 3> q_times = {0.0, 0.5, 1.0};

template <>
struct scheme_of<method_id::ls> {
    static constexpr scheme_kind kind = scheme_kind::linear;
    static constexpr int passes = 1;
    static constexpr const auto& times = ls_times;
};
template <>
struct scheme_of<method_id::ld> {
    static constexpr scheme_kind kind = scheme_kind::linear;
    static constexpr int passes = 2;
    static constexpr const auto& times = ld_times;
};
template <>
struct scheme_of<method_id::q> {
    static constexpr scheme_kind kind = scheme_kind::quadratic;
    static constexpr const auto& times = q_times;
};

// Times of a step's force evaluations as fractions of h, in the order the
// kernel makes them.
template <method_id M>
constexpr auto evaluation_fractions() {
    using S = scheme_of<M>;
    if constexpr (S::kind == scheme_kind::runge_kutta) {
        std::array<double, S::data.stages> t{};
        for (std::size_t j = 0; j < S::data.stages; ++j) t[j] = S::data.c[j];
        return t;
    } else if constexpr (S::kind == scheme_kind::composition) {
        // Kick k sits in the middle of substep k.
        std::array<double, S::data.substeps> t{};
        double elapsed = 0.0;
        for (std::size_t k = 0; k < S::data.substeps; ++k) {
            t[k] = elapsed + 0.5 * S::data.w[k];
            elapsed += S::data.w[k];
        }
        return t;
    } else {
        return S::times;
    }
}

// Calls f(std::integral_constant<method_id, M>{}) for every method.
template <class F>
constexpr void for_each_method(F&& f) {
    [&]<int... I>(std::integer_sequence<int, I...>) {
        (f(std::integral_constant<method_id, static_cast<method_id>(I)>{}), ...);
    }
    (std::make_integer_sequence<int, method_count>{});
}

}  // namespace swarmprop::schemes
