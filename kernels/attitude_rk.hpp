// The rotational part of an explicit Runge-Kutta step: Runge-Kutta-Munthe-Kaas
// (H. Munthe-Kaas, "Runge-Kutta methods on Lie groups", BIT 38 (1998) 92-111)
// on the unit quaternions, with the exact exponential map and the exact
// dexp^-1 of SU(2)/SO(3) (attitude_math.hpp; exact to rounding: power series
// for rotations up to 1 rad per stage, closed forms beyond,
// attitude_exp_series.hpp).
//
// The orientation is written q(t) = q_n exp(theta(t)) with theta in R^3; theta
// obeys an ordinary ODE, theta' = dexp^-1_{-theta}(omega), theta(t_n) = 0, to
// which the tableau is applied like to any other component:
//   theta_j = sum_{i<j} a_ji k_i,  omega_j = omega_n + sum_{i<j} a_ji l_i,
//   q_j = q_n exp(theta_j),
//   k_j = h dexp^-1_{-theta_j}(omega_j),  l_j = h E^-1[T(t_j, r_j, q_j, omega_j), omega_j],
//   q_n+1 = normalise(q_n exp(sum_j b_j k_j)),  omega_n+1 = omega_n + sum_j b_j l_j.
// So every "sum" of the technote (rho + kappa) is a rotation by a rotation
// vector, and the method keeps its classical order p for the orientation too
// (Munthe-Kaas 1998, Theorem: the order is that of the tableau whenever
// dexp^-1 is exact or truncated after p-1 terms). The plainer
// q_n exp(sum a_ji h omega_i) (no dexp^-1) is only second order in q.
// r_j is the absolute stage position of the translational stage j (the force
// functor's last_position), so the coupling works in Cowell and Encke mode.
#pragma once

#include "attitude_lanes.hpp"
#include "rk_step.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

template <const auto& T>
struct attitude_rk {
    template <class V>
    struct scratch {
        vec3<V> k[T.stages];  // h theta' at the stages
        vec3<V> l[T.stages];  // h omega' at the stages
    };

    template <std::size_t J, class V>
    static void stage(const vec3<V>& r_stage, const V& r5, const attitude_batch<V>& a, const V& h,
                      const torque_model& m, scratch<V>& s) noexcept {
        if constexpr (J == 0) {
            s.k[0] = h * a.omega;
            const auto q_n = [&]() -> const quat<V>& { return a.q; };
            s.l[0] = h * angular_acceleration(r_stage, r5, q_n, a.omega, a.body, m);
        } else {
            const vec3<V> theta = weighted_sum<J>(T.a[J], s.k);
            const vec3<V> omega = a.omega + weighted_sum<J>(T.a[J], s.l);
            const rotation_exp<V> ex = exp_map(theta);
            s.k[J] = h * dexp_inverse(theta, omega, ex.dexp_c);
            const auto q_j = [&] { return a.q * ex.e; };  // only the torque needs it
            s.l[J] = h * angular_acceleration(r_stage, r5, q_j, omega, a.body, m);
        }
    }

    template <class V>
    static void finish(const attitude_batch<V>& a, const V&, scratch<V>& s, quat<V>& q1,
                       vec3<V>& omega1) noexcept {
        q1 = normalised(rotated(a.q, weighted_sum<T.stages>(T.b, s.k)));
        omega1 = a.omega + weighted_sum<T.stages>(T.b, s.l);
    }
};

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
