// The step types of each method (SPEC sections 2-5): which kernels/*_step.hpp
// type integrates method M's orbit, which attitude_*.hpp type its rotational
// state, and the stage data both read from the scheme registry.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "attitude_polynomial.hpp"
#include "attitude_rk.hpp"
#include "attitude_symplectic.hpp"
#include "polynomial_step.hpp"
#include "rk_step.hpp"
#include "schemes/method_schemes.hpp"
#include "symplectic_step.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <method_id M>
constexpr auto step_type_for() {
    using S = schemes::scheme_of<M>;
    if constexpr (S::kind == schemes::scheme_kind::runge_kutta)
        return std::type_identity<rk_step<S::data>>{};
    else if constexpr (S::kind == schemes::scheme_kind::composition)
        return std::type_identity<composition_step<S::data>>{};
    else if constexpr (S::kind == schemes::scheme_kind::linear)
        return std::type_identity<linear_step<S::passes>>{};
    else
        return std::type_identity<quadratic_step>{};
}
template <method_id M>
using step_for = typename decltype(step_type_for<M>())::type;

// The stage times of method M as fractions of h (static storage: a template
// argument of the Encke reference).
template <method_id M>
inline constexpr auto stage_fractions = schemes::evaluation_fractions<M>();

// Per stage of method M: whether its step form from rest evaluates Encke's
// deviation where it is still exactly zero (the step's at_rest<J>(); none for
// steps without one). Static storage, like stage_fractions.
template <method_id M>
constexpr auto deviation_at_rest() {
    using Step = step_for<M>;
    std::array<bool, Step::evaluations> at_rest{};
    if constexpr (requires { Step::template at_rest<0>(); })
        [&]<std::size_t... J>(std::index_sequence<J...>) {
            ((at_rest[J] = Step::template at_rest<J>()), ...);
        }
    (std::make_index_sequence<Step::evaluations>{});
    return at_rest;
}
template <method_id M>
inline constexpr auto stage_at_rest = deviation_at_rest<M>();

// The rotational part of the same method (SPEC section 5).
template <method_id M>
constexpr auto attitude_step_type_for() {
    using S = schemes::scheme_of<M>;
    if constexpr (S::kind == schemes::scheme_kind::runge_kutta)
        return std::type_identity<attitude_rk<S::data, S::order>>{};
    else if constexpr (S::kind == schemes::scheme_kind::composition)
        return std::type_identity<attitude_composition<S::data>>{};
    else if constexpr (S::kind == schemes::scheme_kind::linear)
        return std::type_identity<attitude_linear<S::passes>>{};
    else
        return std::type_identity<attitude_quadratic>{};
}
template <method_id M>
using attitude_step_for = typename decltype(attitude_step_type_for<M>())::type;

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
