// Encke's method, "orbit stabilisation" of SPEC section 6, per lane.
//
// A stabilised lane integrates, over one step, only its deviation d = r - rho
// from the osculating two-body orbit rho(t) of the step start (kepler_lanes.hpp):
//   d'' = -(mu/rho^3) [d - f(q) rho] ... in Battin's form, written here with
//   q = d.(d + 2 rho)/rho^2, so that |r|^2 = rho^2 (1 + q), and
//   p = (1 + q)^(3/2):   -mu r/r^3 + mu rho/rho^3
//                       = -(mu/rho^3) [(1 + p) d - q (3 + 3q + q^2) rho] / (p (1 + p))
// (Battin 1999, sec. 8.3, f(q) = q (3 + 3q + q^2)/(1 + (1 + q)^(3/2))), plus
// every other acceleration (a0, third bodies) at the true position rho + d.
// Nothing in it subtracts the two large central accelerations: for d -> 0 it
// is exactly zero and otherwise the gravity-gradient of d, to full precision.
// The deviation starts at zero (the reference osculates at the step start),
// is integrated with the selected method, and the step ends with
// r = rho(h) + d(h), v = rho'(h) + d'(h): the next step re-osculates
// (rectification every step).
//
// The reference is needed at every distinct stage time c_j h of the method;
// the solve at h comes first (from the default guess), the others start from
// a cubic Hermite guess for chi(t) (chi' = sqrt(mu)/r) and typically take one
// or two iterations.
#pragma once

#include <array>

#include "gravity.hpp"
#include "kepler_lanes.hpp"

namespace swarmprop::kernels::SWARMPROP_KERNEL_NS {

// For each stage, the first stage with the same time: the reference orbit is
// solved once per distinct time.
template <std::size_t E>
constexpr std::array<std::size_t, E> first_same_time(const std::array<double, E>& c) {
    std::array<std::size_t, E> first{};
    for (std::size_t j = 0; j < E; ++j) {
        first[j] = j;
        for (std::size_t i = 0; i < j; ++i)
            if (c[i] == c[j]) {
                first[j] = i;
                break;
            }
    }
    return first;
}

// The reference orbit of one batch at the stage times of one step.
template <class V, std::size_t E>
struct encke_reference {
    vec3<V> rho[E];
    V mu_over_rho3[E];
    V inv_rho2[E];
    vec3<V> r_end, v_end;  // rho(h), rho'(h)
};

// The default first guess of chi: exact for circular orbits (chi = sqrt(mu) alpha dt
// with alpha = 1/a); for non-elliptic lanes the straight-line value sqrt(mu) dt / r0.
template <class V>
inline V default_chi_guess(const kepler_start<V>& k, const V& dt) noexcept {
    using L = lane_ops<V>;
    const V revolutions = L::select(k.period > V(0.0), L::nearbyint(dt / k.period), V(0.0));
    const V reduced = L::fma(-revolutions, k.period, dt);
    return L::select(k.alpha > V(0.0), V(k.sqrt_mu) * k.alpha * reduced, V(k.sqrt_mu) * dt / k.r0_norm);
}

template <std::size_t E, const std::array<double, E>& C, class V>
inline void make_encke_reference(const kepler_start<V>& k, const V& h, const typename lane_ops<V>::mask& active,
                                 encke_reference<V, E>& ref, double mu) noexcept {
    using L = lane_ops<V>;
    constexpr auto first = first_same_time(C);
    const kepler_state<V> end = kepler_solve<true>(k, h, default_chi_guess(k, h), active);
    ref.r_end = end.r;
    ref.v_end = end.v;
    // Hermite data for chi(t) on [0, h]; valid when no revolution was dropped
    // (|h| < half a period, or non-elliptic), else the default guess.
    const auto whole_arc = (k.period == V(0.0)) || (V(2.0) * L::abs(h) < k.period);
    const V slope0 = h * (V(k.sqrt_mu) / k.r0_norm);
    const V slope1 = h * (V(k.sqrt_mu) / end.r_norm);
    static_for<E>([&](auto j_index) {
        constexpr std::size_t j = decltype(j_index)::value;
        if constexpr (first[j] == j) {
            constexpr double c = C[j];
            vec3<V> rho;
            if constexpr (c == 0.0) {
                rho = k.r0;
            } else if constexpr (c == 1.0) {
                rho = end.r;
            } else {
                // Cubic Hermite basis at c: chi(c h) ~ h10 slope0 + h01 chi(h) + h11 slope1.
                constexpr double h10 = c * (1.0 - c) * (1.0 - c);
                constexpr double h01 = c * c * (3.0 - 2.0 * c);
                constexpr double h11 = c * c * (c - 1.0);
                const V hermite = L::fma(V(h10), slope0, L::fma(V(h01), end.chi, V(h11) * slope1));
                const V dt = V(c) * h;
                const V guess = L::select(whole_arc, hermite, default_chi_guess(k, dt));
                rho = kepler_solve<false>(k, dt, guess, active).r;
            }
            const V rho2 = norm2(rho);
            ref.rho[j] = rho;
            ref.inv_rho2[j] = V(1.0) / rho2;
            ref.mu_over_rho3[j] = V(mu) / (rho2 * L::sqrt(rho2));
        }
    });
}

// The deviation's acceleration (see the top of this file).
template <int NB, class V, std::size_t E, const std::array<double, E>& C>
struct encke_force {
    vec3<V> a0;
    const stage_bodies* stages;
    const encke_reference<V, E>* ref;
    vec3<V> last_position{};

    template <std::size_t J>
    vec3<V> operator()(stage_index<J>, const vec3<V>& d) noexcept {
        using L = lane_ops<V>;
        constexpr std::size_t s = first_same_time(C)[J];
        const vec3<V>& rho = ref->rho[s];
        const vec3<V> r = rho + d;
        last_position = r;
        const V q = dot(d, fma3(V(2.0), rho, d)) * ref->inv_rho2[s];
        const V one_q = V(1.0) + q;
        const V p = one_q * L::sqrt(one_q);
        const V one_p = V(1.0) + p;
        const V q_poly = q * L::fma(q, q + V(3.0), V(3.0));  // q (3 + 3q + q^2)
        const V k = -ref->mu_over_rho3[s] / (p * one_p);
        const vec3<V> bracket = fma3(one_p, d, -q_poly * rho);
        return fma3(k, bracket, perturbing_acceleration<NB>(r, a0, stages[J]));
    }
};

// Which lanes of a batch take this step stabilised (SPEC section 6): the step
// covers more than `threshold` of an orbit, measured with the lane's own
// mean motion n = sqrt(mu alpha^3) (alpha = 1/a); for parabolic and hyperbolic
// lanes, which have no orbit to cover, n is the larger of the hyperbolic mean
// motion sqrt(mu |alpha|^3) and the local rate sqrt(mu/r^3), so a fly-by is
// judged by how fast it turns near perigee. And the central body dominates:
// the other accelerations (a0 + tidal terms, at the step's first stage) are
// at most a tenth of mu/r^2 - beyond that the two-body reference is no
// better a model than none.
inline constexpr double central_dominance = 0.1;

template <int NB, class V>
inline typename lane_ops<V>::mask stabilised_lanes(const vec3<V>& r, const vec3<V>& v, const vec3<V>& a0,
                                                    const typename lane_ops<V>::mask& alive, const V& h,
                                                    const stage_bodies& first_stage, const step_block& block) noexcept {
    using L = lane_ops<V>;
    if (block.stabilise == stabilise_mode_code::off) return alive && (h != h);  // none
    if (block.stabilise == stabilise_mode_code::always) return alive;
    const double mu = block.mu_central;
    const V r2 = norm2(r);
    const V rn = L::sqrt(r2);
    const V alpha = V(2.0) / rn - norm2(v) / V(mu);
    const V abs_alpha = L::abs(alpha);
    const V mean_motion = V(std::sqrt(mu)) * (abs_alpha * L::sqrt(abs_alpha));
    const V local_rate = V(std::sqrt(mu)) / (rn * L::sqrt(rn));
    const V n = L::select(alpha > V(0.0), mean_motion, L::max(mean_motion, local_rate));
    auto m = alive && (L::abs(h) * n > V(block.stabilise_threshold * 2.0 * 3.14159265358979323846));
    if (L::any(m)) {
        const vec3<V> other = perturbing_acceleration<NB>(r, a0, first_stage);
        // |other| <= 0.1 mu / r^2, squared: |other|^2 r^4 <= 0.01 mu^2.
        m = m && (norm2(other) * (r2 * r2) <= V(central_dominance * central_dominance * mu * mu));
    }
    return m;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
