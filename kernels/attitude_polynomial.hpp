// The rotational part of the technote's predictor-corrector methods (L/s, L/d,
// Q; polynomial_step.hpp is the translational part). The orientation plays the
// role of the position, omega that of the velocity and the angular
// acceleration alpha = omega' that of the acceleration: alpha(t) is fitted
// through the evaluations like a(t), and the orientation increments are
// rotation vectors theta in q = q_n exp(theta) (attitude_math.hpp), which obey
//   theta(h) = h omega_n + h^2 alpha_n/2 + h^3 (alpha_n' + omega_n x alpha_n / 2)/6 + O(h^4)
// (differentiate theta' = omega + theta x omega/2 + O(theta^2) twice at theta = 0).
// Unlike a(r), alpha depends on omega (the gyroscopic term and the damping),
// so the omega predictors are those of a Runge-Kutta method with the same
// nodes (below).
//
// Orders for the rotation (tests/test_attitude_order.cpp measures them):
// L/s and L/d 2 like their translational part; Q 3, not the 4 of its
// translational part: with 3 evaluations no explicit scheme for a first-order
// system with omega-dependent alpha exceeds 3 (the 4 of Q rests on a = a(r)).
#pragma once

#include "attitude_lanes.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// L/s, L/d: predict theta* = h omega_n + h^2 alpha_n/2, omega* = omega_n + h alpha_n,
// evaluate alpha* there; then (technote eq. 2 with theta, omega, alpha)
//   d_omega = h (alpha_n + alpha*)/2,  theta = h omega_n + h d_omega/2.
// L/d evaluates alpha** at (q_n exp(theta), omega_n + d_omega) and repeats.
// Second order: the trapezoid in omega (Heun's method) and theta to O(h^2).
template <int Passes>
struct attitude_linear {
    template <class V>
    struct scratch {
        vec3<V> alpha_n, theta, d_omega;
    };

    template <std::size_t J, class V>
    static void stage(const vec3<V>& r_stage, const V& r5, const attitude_batch<V>& a, const V& h,
                      const torque_model& m, scratch<V>& s) noexcept {
        const V half_h = V(0.5) * h;
        if constexpr (J == 0) {
            s.alpha_n = angular_acceleration(
                r_stage, r5, [&]() -> const quat<V>& { return a.q; }, a.omega, a.body, m);
            s.theta = h * fma3(half_h, s.alpha_n, a.omega);
            s.d_omega = h * s.alpha_n;
        } else {
            const vec3<V> omega = a.omega + s.d_omega;
            const vec3<V> alpha = angular_acceleration(
                r_stage, r5, [&] { return rotated(a.q, s.theta); }, omega, a.body, m);
            s.d_omega = half_h * (s.alpha_n + alpha);
            s.theta = h * fma3(V(0.5), s.d_omega, a.omega);
        }
    }

    template <class V>
    static void finish(const attitude_batch<V>& a, const V&, scratch<V>& s, quat<V>& q1,
                       vec3<V>& omega1) noexcept {
        q1 = normalised(rotated(a.q, s.theta));
        omega1 = a.omega + s.d_omega;
    }
};

// Q: the nodes 0, 1/2, 1 and the Simpson weights of the translational Q are
// Kutta's third-order method (Hairer, Norsett & Wanner, Solving ODEs I,
// Table II.1.1), whose predictors are used for omega:
//   stage 1: theta_h = (h/2) omega_n + (h/2)^2 alpha_n/2,   omega_h = omega_n + (h/2) alpha_n
//   stage 2: theta*  = h omega_n + h^2 alpha_h/2,            omega*  = omega_n + h (2 alpha_h - alpha_n)
//   d_omega = h (alpha_n + 4 alpha_h + alpha*)/6
//   theta   = h omega_n + h^2 (alpha_n + 2 alpha_h)/6 + (h^3/12) omega_n x alpha_n
// The last term is the omega x alpha part of theta'''/6 (see the top); the
// fitted alpha supplies alpha_n'. Local errors O(h^4): third order.
struct attitude_quadratic {
    template <class V>
    struct scratch {
        vec3<V> alpha_n, alpha_h, alpha_end;
    };

    template <std::size_t J, class V>
    static void stage(const vec3<V>& r_stage, const V& r5, const attitude_batch<V>& a, const V& h,
                      const torque_model& m, scratch<V>& s) noexcept {
        const V half_h = V(0.5) * h;
        if constexpr (J == 0) {
            s.alpha_n = angular_acceleration(
                r_stage, r5, [&]() -> const quat<V>& { return a.q; }, a.omega, a.body, m);
        } else if constexpr (J == 1) {
            const vec3<V> theta = half_h * fma3(V(0.5) * half_h, s.alpha_n, a.omega);
            const vec3<V> omega = fma3(half_h, s.alpha_n, a.omega);
            s.alpha_h = angular_acceleration(
                r_stage, r5, [&] { return rotated(a.q, theta); }, omega, a.body, m);
        } else {
            const vec3<V> theta = h * fma3(half_h, s.alpha_h, a.omega);
            const vec3<V> omega = fma3(h, fma3(V(2.0), s.alpha_h, V(-1.0) * s.alpha_n), a.omega);
            s.alpha_end = angular_acceleration(
                r_stage, r5, [&] { return rotated(a.q, theta); }, omega, a.body, m);
        }
    }

    template <class V>
    static void finish(const attitude_batch<V>& a, const V& h, scratch<V>& s, quat<V>& q1,
                       vec3<V>& omega1) noexcept {
        const V sixth_h = h * V(1.0 / 6.0);
        const vec3<V> d_omega = sixth_h * fma3(V(4.0), s.alpha_h, s.alpha_n + s.alpha_end);
        const vec3<V> commutator = (h * h * h * V(1.0 / 12.0)) * cross(a.omega, s.alpha_n);
        const vec3<V> theta = fma3(h, fma3(sixth_h, fma3(V(2.0), s.alpha_h, s.alpha_n), a.omega), commutator);
        q1 = normalised(rotated(a.q, theta));
        omega1 = a.omega + d_omega;
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
