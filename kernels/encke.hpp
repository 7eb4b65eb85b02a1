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
// The reference is needed at every distinct stage time c_j h of the method:
// exactly at h (the step's result), and at interior times as described at
// make_encke_references.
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

// First guess of chi(dt). Short arcs (dt below a tenth of the local
// Keplerian time sqrt(r0^3/mu)): the Taylor series of chi to third order, from
// chi' = sqrt(mu)/r, r r' = r.v and r'' = (v^2 - mu/r - r'^2)/r, relative error
// ~ (n dt)^4, so one Laguerre update reaches full precision. Otherwise: exact
// for circular orbits (chi = sqrt(mu) alpha dt, alpha = 1/a, revolutions
// dropped), or the straight-line sqrt(mu) dt / r0 for non-elliptic lanes.
template <class V>
inline V chi_guess(const kepler_start<V>& k, const V& dt, double mu) noexcept {
    using L = lane_ops<V>;
    const V inv_r0 = k.inv_r0;
    const V reduced = without_revolutions(k, dt);
    const V far = L::select(k.alpha > V(0.0), V(k.sqrt_mu) * k.alpha * reduced, V(k.sqrt_mu) * dt * inv_r0);
    const V rate = V(k.sqrt_mu) * inv_r0;          // chi'(0)
    const V r_dot = k.sigma0 * rate;                // r'(0) = r0.v0 / r0
    const V r_ddot = (k.v0_sq - V(mu) * inv_r0 - r_dot * r_dot) * inv_r0;
    const V chi2 = -rate * r_dot * inv_r0;          // chi''(0) = -sqrt(mu) r'/r^2
    const V chi3 = rate * inv_r0 * L::fma(V(2.0) * r_dot, r_dot * inv_r0, -r_ddot);  // sqrt(mu) (2 r'^2/r^3 - r''/r^2)
    const V taylor = dt * L::fma(dt, L::fma(dt, V(1.0 / 6.0) * chi3, V(0.5) * chi2), rate);
    // |dt| sqrt(mu / r0^3) < 0.1, squared.
    const auto short_arc = (dt * dt) * (rate * rate * inv_r0) < V(0.01);
    return L::select(short_arc, taylor, far);
}

// Interior stage times of short arcs (the step turns the lane by less than
// half a radian at its faster end) take the reference from the quintic
// Hermite interpolant of the exact two-body end points (position, velocity,
// acceleration at 0 and h): relative error below ~(0.5)^6/46080 = 3e-7. That is
// enough because the deviation's acceleration is a difference: an error e in
// rho_j changes it by O(mu e |d| / rho^4) plus the perturbations' gradient
// times e, i.e. ~1e-12 m/s^2 for a LEO lane at 600 s steps; at d = 0 (no
// perturbation) it is exactly zero whatever rho_j is, so two-body lanes stay
// exact. Longer arcs get exact Kepler solves at those times.
inline constexpr double hermite_arc_limit = 0.5;  // radians of local Keplerian motion

// Quintic Hermite basis at s in [0, 1]: p(s) = H0 p0 + H1 h v0 + H2 h^2 a0 + H3 p1 + H4 h v1 + H5 h^2 a1.
struct quintic_hermite_weights {
    double h0, h1, h2, h3, h4, h5;
};
constexpr quintic_hermite_weights quintic_hermite(double s) {
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    return {1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5, s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5,
            0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5),  10.0 * s3 - 15.0 * s4 + 6.0 * s5,
            -4.0 * s3 + 7.0 * s4 - 3.0 * s5,        0.5 * (s3 - 2.0 * s4 + s5)};
}

// The references of a tile's batches for one step. The end solves of all
// batches are iterated in lockstep (batch-inner), so their latency chains
// overlap. any[t]: batch t has a stabilised lane; active[t]: which.
template <std::size_t E, const std::array<double, E>& C, class V, std::size_t T>
inline void make_encke_references(const kepler_start<V> (&k)[T], const typename lane_ops<V>::mask (&active)[T],
                                  const bool (&any)[T], std::size_t batches, const V& h, double mu,
                                  encke_reference<V, E> (&ref)[T]) noexcept {
    using L = lane_ops<V>;
    constexpr auto first = first_same_time(C);
    kepler_search<V> search[T];
    bool running[T];
    for (std::size_t t = 0; t < batches; ++t) {
        running[t] = any[t];
        if (any[t]) search[t] = kepler_begin(k[t], h, chi_guess(k[t], h, mu), active[t]);
    }
    for (int it = 0; it < kepler_max_iterations; ++it) {
        bool more = false;
        for (std::size_t t = 0; t < batches; ++t) {
            if (!running[t]) continue;
            running[t] = kepler_iterate(k[t], search[t]);
            more = more || running[t];
        }
        if (!more) break;
    }
    for (std::size_t t = 0; t < batches; ++t) {
        if (!any[t]) continue;
        const kepler_state<V> end = kepler_finish<true>(k[t], search[t]);
        ref[t].r_end = end.r;
        ref[t].v_end = end.v;
        const V inv_r0_3 = k[t].inv_r0 * k[t].inv_r0 * k[t].inv_r0;
        const V inv_r1_3 = end.inv_r * end.inv_r * end.inv_r;
        const V h_sq = h * h;
        const vec3<V> h_v0 = h * k[t].v0, h_v1 = h * end.v;
        const vec3<V> h2_a0 = (-V(mu) * h_sq * inv_r0_3) * k[t].r0;
        const vec3<V> h2_a1 = (-V(mu) * h_sq * inv_r1_3) * end.r;
        const V fastest = L::max(inv_r0_3, inv_r1_3);
        // |h| sqrt(mu / r^3) < limit at the faster end, squared.
        const auto long_arc = active[t] && !(h_sq * (V(mu) * fastest) < V(hermite_arc_limit * hermite_arc_limit));
        const bool any_long = L::any(long_arc);
        const V slope0 = h * (V(k[t].sqrt_mu) * k[t].inv_r0);
        static_for<E>([&](auto j_index) {
            constexpr std::size_t j = decltype(j_index)::value;
            if constexpr (first[j] == j) {
                constexpr double c = C[j];
                vec3<V> rho;
                V inv_rho;
                if constexpr (c == 0.0) {
                    rho = k[t].r0;
                    inv_rho = k[t].inv_r0;
                } else if constexpr (c == 1.0) {
                    rho = end.r;
                    inv_rho = end.inv_r;
                } else {
                    constexpr quintic_hermite_weights w = quintic_hermite(c);
                    rho = fma3(V(w.h0), k[t].r0,
                               fma3(V(w.h1), h_v0,
                                    fma3(V(w.h2), h2_a0,
                                         fma3(V(w.h3), end.r, fma3(V(w.h4), h_v1, V(w.h5) * h2_a1)))));
                    if (any_long) {
                        // Cubic Hermite guess for chi(c h) (chi' = sqrt(mu)/r) when no
                        // revolution was dropped, else the default guess.
                        constexpr double g10 = c * (1.0 - c) * (1.0 - c);
                        constexpr double g01 = c * c * (3.0 - 2.0 * c);
                        constexpr double g11 = c * c * (c - 1.0);
                        const V slope1 = h * (V(k[t].sqrt_mu) * end.inv_r);
                        // No revolution dropped: |h| n / (2 pi) < 1/2.
                        const auto whole_arc = L::abs(h) * k[t].revolutions_per_second < V(0.5);
                        const V hermite_chi = L::fma(V(g10), slope0, L::fma(V(g01), end.chi, V(g11) * slope1));
                        const V dt = V(c) * h;
                        const V guess = L::select(whole_arc, hermite_chi, chi_guess(k[t], dt, mu));
                        rho = select3(long_arc, kepler_solve<false>(k[t], dt, guess, long_arc).r, rho);
                    }
                    inv_rho = V(1.0) / L::sqrt(norm2(rho));
                }
                ref[t].rho[j] = rho;
                ref[t].inv_rho2[j] = inv_rho * inv_rho;
                ref[t].mu_over_rho3[j] = V(mu) * (inv_rho * inv_rho * inv_rho);
            }
        });
    }
}

// The deviation's acceleration (see the top of this file).
template <int NB, class V, std::size_t E, const std::array<double, E>& C>
struct encke_force {
    vec3<V> a0;
    const stage_bodies* stages;
    const encke_reference<V, E>* ref;
    vec3<V> last_position{};
    V last_r5{};

    template <std::size_t J>
    vec3<V> operator()(stage_index<J>, const vec3<V>& d) noexcept {
        using L = lane_ops<V>;
        constexpr std::size_t s = first_same_time(C)[J];
        const vec3<V>& rho = ref->rho[s];
        const vec3<V> r = rho + d;
        last_position = r;
        const V r2 = norm2(r);
        last_r5 = r2 * (r2 * L::sqrt(r2));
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
    const V inv_r = V(1.0) / L::sqrt(r2);
    const V alpha = L::fma(V(2.0), inv_r, -norm2(v) * V(1.0 / mu));
    // Squared rates, no roots: n^2 = mu |alpha|^3, local rate^2 = mu / r^3.
    const V mean_motion_sq = V(mu) * (alpha * alpha * L::abs(alpha));
    const V local_rate_sq = V(mu) * (inv_r * inv_r * inv_r);
    const V n_sq = L::select(alpha > V(0.0), mean_motion_sq, L::max(mean_motion_sq, local_rate_sq));
    const double limit = block.stabilise_threshold * 2.0 * 3.14159265358979323846;
    auto m = alive && ((h * h) * n_sq > V(limit * limit));
    if (L::any(m)) {
        const vec3<V> other = perturbing_acceleration<NB>(r, a0, first_stage);
        // |other| <= 0.1 mu / r^2, squared: |other|^2 r^4 <= 0.01 mu^2.
        m = m && (norm2(other) * (r2 * r2) <= V(central_dominance * central_dominance * mu * mu));
    }
    return m;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
