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

// The reference orbit of one batch at the stage times of one step: rho,
// mu/rho^3 and 1/rho^2 at each distinct stage time 0 < c_j h < h (index: the
// first stage at that time), and the end point.
template <class V, std::size_t E>
struct encke_reference {
    vec3<V> rho[E];
    V mu_over_rho3[E];
    V inv_rho2[E];
    vec3<V> r_end, v_end;  // rho(h), rho'(h); mu_over_rho3 and inv_rho2 of c_j = 1 are at its index
};

// First guess of chi(dt). Short arcs (dt below a tenth of the local
// Keplerian time sqrt(r0^3/mu)): the Taylor series of chi to third order, from
// chi' = sqrt(mu)/r, r r' = r.v and r'' = (v^2 - mu/r - r'^2)/r, relative error
// ~ e (n dt)^3 / 24 (chi is linear in t on a circle), so one cubically
// convergent update (Halley's, kepler_lanes.hpp) reaches full precision for a
// near-circular lane and two for an eccentric one. Otherwise: exact for circular orbits (chi =
// sqrt(mu) alpha dt, alpha = 1/a, revolutions dropped), or the straight-line
// sqrt(mu) dt / r0 for non-elliptic lanes. A short arc has no revolution to
// drop (alpha <= 2/r0, so n |dt| <= sqrt(8 mu / r0^3) |dt| < 0.3 < pi): a batch
// whose lanes of interest (care) all have short arcs forms neither the far
// guess nor the reduced dt (its other lanes' results are not used).
template <class V>
struct chi_start {
    V dt;   // with whole revolutions dropped (without_revolutions), for the lanes cared for
    V chi;
    typename lane_ops<V>::mask close;  // the short-arc series
};

template <class V>
inline chi_start<V> chi_guess(const kepler_start<V>& k, const V& dt, double mu,
                              const typename lane_ops<V>::mask& care) noexcept {
    using L = lane_ops<V>;
    const V inv_r0 = k.inv_r0;
    const V rate = V(k.sqrt_mu) * inv_r0;          // chi'(0)
    const V r_dot = k.sigma0 * rate;                // r'(0) = r0.v0 / r0
    const V r_ddot = (k.v0_sq - V(mu) * inv_r0 - r_dot * r_dot) * inv_r0;
    const V chi2 = -rate * r_dot * inv_r0;          // chi''(0) = -sqrt(mu) r'/r^2
    const V chi3 = rate * inv_r0 * L::fma(V(2.0) * r_dot, r_dot * inv_r0, -r_ddot);  // sqrt(mu) (2 r'^2/r^3 - r''/r^2)
    const V taylor = dt * L::fma(dt, L::fma(dt, V(1.0 / 6.0) * chi3, V(0.5) * chi2), rate);
    // |dt| sqrt(mu / r0^3) < 0.1, squared.
    const auto short_arc = (dt * dt) * (rate * rate * inv_r0) < V(0.01);
    if (L::all(short_arc || !care)) return {dt, taylor, short_arc};
    const V reduced = without_revolutions(k, dt);
    const V far = L::select(k.alpha > V(0.0), V(k.sqrt_mu) * k.alpha * reduced, V(k.sqrt_mu) * dt * inv_r0);
    return {reduced, L::select(short_arc, taylor, far), short_arc};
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
// overlap. any[t]: batch t has a stabilised lane; active[t]: which;
// end_only[t]: only the end point is needed (no deviation to integrate).
// AtRest[j]: stage j evaluates the deviation where it is still exactly zero
// (the step's from_rest form: the central term vanishes), so it needs rho_j
// alone; an interior time whose stages all are so skips mu/rho^3 and 1/rho^2
// (a root and a division: the midpoint of RK2b, RK3 and SY2, the second
// stage time of RK5-RK8, the first kick of SY4-SY8).
// Out of line: one copy per method and tile size, where inlined there was one
// in each of the six stabilising kernels of a method (third-body counts x
// attitude), a sixth of their compile time; a call per tile and step, whose
// loops over the batches take hundreds of cycles, costs nothing measurable.
template <std::size_t E, const std::array<double, E>& C, const std::array<bool, E>& AtRest, class V,
          std::size_t T>
[[gnu::noinline]] SWARMPROP_KERNEL_FLATTEN void make_encke_references(
    const kepler_start<V> (&k)[T], const typename lane_ops<V>::mask (&active)[T], const bool (&any)[T],
    const bool (&end_only)[T], std::size_t batches, const V& h, double mu,
    encke_reference<V, E> (&ref)[T]) noexcept {
    using L = lane_ops<V>;
    constexpr auto first = first_same_time(C);
    // Whether some stage at the time of index j needs the central term there.
    constexpr auto central_needed = [] {
        constexpr auto same = first_same_time(C);
        std::array<bool, E> needed{};
        for (std::size_t i = 0; i < E; ++i) needed[same[i]] = needed[same[i]] || !AtRest[i];
        return needed;
    }();
    kepler_search<V> search[T];
    bool running[T];
    for (std::size_t t = 0; t < batches; ++t) {
        running[t] = any[t];
        if (any[t]) {
            const chi_start<V> guess = chi_guess(k[t], h, mu, active[t]);
            kepler_begin(search[t], k[t], guess.dt, guess.chi, active[t], guess.close);
        }
    }
    bool more = false;
    for (std::size_t t = 0; t < batches; ++t) {
        if (!running[t]) continue;
        running[t] = kepler_iterate<true>(k[t], search[t]);
        more = more || running[t];
    }
    for (int it = 1; more && it < kepler_max_iterations; ++it) {
        more = false;
        for (std::size_t t = 0; t < batches; ++t) {
            if (!running[t]) continue;
            running[t] = kepler_iterate<false>(k[t], search[t]);
            more = more || running[t];
        }
    }
    for (std::size_t t = 0; t < batches; ++t) {
        if (!any[t]) continue;
        const kepler_end<V> end = kepler_finish<true>(k[t], search[t], ref[t].r_end, ref[t].v_end);
        if (end_only[t]) continue;
        const V inv_r0_3 = k[t].inv_r0 * k[t].inv_r0 * k[t].inv_r0;
        const V inv_r1_3 = end.inv_r * end.inv_r * end.inv_r;
        const V h_sq = h * h;
        const V minus_mu_h_sq = -V(mu) * h_sq;
        const V fastest = L::max(inv_r0_3, inv_r1_3);
        // |h| sqrt(mu / r^3) < limit at the faster end, squared.
        const auto long_arc = active[t] && !(h_sq * (V(mu) * fastest) < V(hermite_arc_limit * hermite_arc_limit));
        const bool any_long = L::any(long_arc);
        const V slope0 = h * (V(k[t].sqrt_mu) * k[t].inv_r0);
        static_for<E>([&](auto j_index) {
            constexpr std::size_t j = decltype(j_index)::value;
            // (Stages at the step start need no reference: see encke_force.)
            if constexpr (first[j] == j && C[j] != 0.0) {
                constexpr double c = C[j];
                vec3<V> rho;
                V inv_rho(0.0);  // (not formed where no stage at this time needs it)
                if constexpr (c == 1.0) {
                    rho = ref[t].r_end;
                    inv_rho = end.inv_r;
                } else {
                    // The end accelerations -mu r/r^3 are along r0 and r1, so the
                    // interpolant is a combination of r0, v0, r1, v1 alone.
                    constexpr quintic_hermite_weights w = quintic_hermite(c);
                    const V w_r0 = L::fma(V(w.h2) * minus_mu_h_sq, inv_r0_3, V(w.h0));
                    const V w_r1 = L::fma(V(w.h5) * minus_mu_h_sq, inv_r1_3, V(w.h3));
                    rho = fma3(w_r0, k[t].r0(),
                               fma3(V(w.h1) * h, k[t].v0(), fma3(w_r1, ref[t].r_end, (V(w.h4) * h) * ref[t].v_end)));
                    if (any_long) {
                        // Cubic Hermite guess for chi(c h) (chi' = sqrt(mu)/r) when no
                        // revolution was dropped, else the default guess.
                        constexpr double g10 = c * (1.0 - c) * (1.0 - c);
                        constexpr double g01 = c * c * (3.0 - 2.0 * c);
                        constexpr double g11 = c * c * (c - 1.0);
                        const V slope1 = h * (V(k[t].sqrt_mu) * end.inv_r);
                        // No revolution dropped.
                        const auto whole_arc = !beyond_half_revolution(k[t], h);
                        const V hermite_chi = L::fma(V(g10), slope0, L::fma(V(g01), end.chi, V(g11) * slope1));
                        const V dt = V(c) * h;
                        const V guess = L::select(whole_arc, hermite_chi, chi_guess(k[t], dt, mu, long_arc).chi);
                        rho = select3(long_arc, kepler_solve<false>(k[t], dt, guess, long_arc).r, rho);
                    }
                    if constexpr (central_needed[j]) inv_rho = V(1.0) / L::sqrt(norm2(rho));
                }
                if constexpr (c != 1.0) ref[t].rho[j] = rho;
                if constexpr (central_needed[j] || c == 1.0) {
                    ref[t].inv_rho2[j] = inv_rho * inv_rho;
                    ref[t].mu_over_rho3[j] = V(mu) * (inv_rho * inv_rho * inv_rho);
                }
            }
        });
    }
}

// Battin's q-series. With g(q) = 1 - (1 + q)^(-3/2) = f(q) / (1 + q)^(3/2),
// the deviation's central term is -(mu/rho^3) (d - g(q) r), r = rho + d, and
//   g(q) = q (3/2 - 15/8 q + 35/16 q^2 - 315/128 q^3 + 693/256 q^4 - ...)
// (the binomial series of (1 + q)^(-3/2); Battin 1999, sec. 8.3, gives the
// same expansion of f(q) for small q). For |q| <= 1e-4 the first omitted term
// is below 2e-20 of g: the polynomial is the closed form to rounding, without
// its square root and division. Within one step q ~ 2|d|/rho stays far below
// that bound (1e-7 for a LEO lane with Moon and Sun at 600 s steps); lanes
// beyond it take the closed form, each lane by its own q.
inline constexpr double battin_series_limit = 1e-4;

template <class V>
inline V battin_g_series(const V& q) noexcept {
    using L = lane_ops<V>;
    const V poly = L::fma(L::fma(L::fma(L::fma(q, V(693.0 / 256.0), V(-315.0 / 128.0)), q, V(35.0 / 16.0)), q,
                                 V(-15.0 / 8.0)),
                          q, V(3.0 / 2.0));
    return q * poly;
}

// g(q) in closed form: f(q) / p with p = (1 + q)^(3/2) and
// f(q) = q (3 + 3q + q^2) / (1 + p) (no cancellation for any q > -1).
template <class V>
inline V battin_g_closed(const V& q) noexcept {
    using L = lane_ops<V>;
    const V one_q = V(1.0) + q;
    const V p = one_q * L::sqrt(one_q);
    const V q_poly = q * L::fma(q, q + V(3.0), V(3.0));  // q (3 + 3q + q^2)
    return q_poly / (p * (V(1.0) + p));
}

// Whether a stage has any of the environment's position-dependent forces
// (the general kernels; drag is not among them for stabilised lanes).
inline bool has_environment(const stage_bodies& st) noexcept {
    return st.geopotential != nullptr || st.radiation_pressure || st.atmosphere != nullptr;
}

// The deviation's acceleration (see the top of this file). The steps ask for
// h times it (scaled, the Runge-Kutta increments) or for it alone; both are
//   c (g rho + (g - 1) d) + h (a0 + tidal terms at r),  c = h mu / rho^3,
// i.e. h [-(mu/rho^3)(d - g r) + ...], with h folded into c and into h a0.
template <int NB, class V, std::size_t E, const std::array<double, E>& C, bool Env = false>
struct encke_force {
    const vec3<V>& start;  // the lanes' position at the step start, rho(0)
    const vec3<V>& a0;
    const stage_bodies* stages;
    const encke_reference<V, E>* ref;
    typename lane_ops<V>::mask active;  // the batch's stabilised lanes (the others' reference is not solved)
    const vec3<V>& h_a0;                // h a0 of this step
    // The other accelerations at the step start, where the mode decision
    // already evaluated them (stabilised_lanes), else null: the same function
    // of the same state, so taking them changes no bit.
    const vec3<V>* start_other;
    // Env: the lanes' area-to-mass coefficients (radiation pressure; no
    // stabilised lane has drag, see stabilised_lanes).
    const area_mass<V>* am = nullptr;
    vec3<V> last_position{};
    V last_r5{};

    template <std::size_t J>
    vec3<V> scaled(stage_index<J>, const vec3<V>& d, const V& h) noexcept {
        return evaluate<J>(d, h, h * ref->mu_over_rho3[first_same_time(C)[J]], h_a0);
    }

    // h times the acceleration at d = 0 (see rk_step's from_rest): the central
    // term is exactly zero there (q = g = 0), only the others remain.
    template <std::size_t J>
    vec3<V> scaled_at_rest(stage_index<J>, const V& h) noexcept {
        record(reference_position<J>());
        if constexpr (NB == 0) {
            if (!Env || !has_environment(stages[J])) return h_a0;
        }
        return h * other_at<J>(last_position);
    }

    // The acceleration itself at d = 0 (see composition_step's from_rest):
    // what operator() returns there, bit for bit (q = g = 0 leave `other`;
    // the recorded position, the torque's, is rho itself, not rho + 0, which
    // differ only in the sign of a zero coordinate).
    template <std::size_t J>
    vec3<V> at_rest(stage_index<J>) noexcept {
        record(reference_position<J>());
        if constexpr (NB == 0) {
            if (!Env || !has_environment(stages[J])) return a0;
        }
        return other_at<J>(last_position);
    }

    template <std::size_t J>
    vec3<V> operator()(stage_index<J>, const vec3<V>& d) noexcept {
        return evaluate<J>(d, V(1.0), ref->mu_over_rho3[first_same_time(C)[J]], a0);
    }

  private:
    // The absolute position and its |r|^5 for the torque (dead code, and so
    // not computed, in kernels without attitude).
    void record(const vec3<V>& r) noexcept {
        using L = lane_ops<V>;
        last_position = r;
        const V r2 = norm2(r);
        last_r5 = r2 * (r2 * L::sqrt(r2));
    }

    // a0 and the tidal terms at r (the stage's absolute position); at the
    // step start (r = start: d is zero there) the decision's value if it has one.
    template <std::size_t J>
    vec3<V> other_at(const vec3<V>& r) const noexcept {
        if constexpr (J == 0 && C[0] == 0.0) {
            if (start_other) return *start_other;
        }
        return perturbing_acceleration<NB, Env>(r, a0, stages[J], am);
    }

    template <std::size_t J>
    const vec3<V>& reference_position() const noexcept {
        if constexpr (C[J] == 0.0)
            return start;
        else if constexpr (C[J] == 1.0)
            return ref->r_end;
        else
            return ref->rho[first_same_time(C)[J]];
    }

    template <std::size_t J>
    vec3<V> evaluate(const vec3<V>& d, const V& h, const V& c, const vec3<V>& h_a0_or_a0) noexcept {
        using L = lane_ops<V>;
        constexpr std::size_t s = first_same_time(C)[J];
        if constexpr (C[J] == 0.0) {
            // At the step start every method evaluates at d = 0, where the
            // central term is exactly zero (q = g = 0 below): only the others.
            const vec3<V> r = start + d;
            record(r);
            if constexpr (NB == 0) {
                if (!Env || !has_environment(stages[J])) return h_a0_or_a0;
            }
            return h * other_at<J>(r);
        }
        const vec3<V>& rho = reference_position<J>();
        const vec3<V> r = rho + d;
        record(r);
        // |r|^2 = rho^2 (1 + q).
        const V q = dot(d, fma3(V(2.0), rho, d)) * ref->inv_rho2[s];
        const auto small = L::abs(q) <= V(battin_series_limit);
        V g = battin_g_series(q);
        if (!L::all(small || !active)) g = L::select(small, g, battin_g_closed(q));
        const V cg = c * g;
        vec3<V> other;
        if (NB == 0 && (!Env || !has_environment(stages[J])))
            other = h_a0_or_a0;
        else
            other = h * perturbing_acceleration<NB, Env>(r, a0, stages[J], am);
        return fma3(cg, rho, fma3(cg - c, d, other));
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

// Lanes whose central body dominates by a bound on the other accelerations
// that takes no root or division, for a decision whose caller has no use for
// their exact value. The bound covers a0 and the third bodies only: with the
// geopotential on it clears no lane, and every lane takes the exact test
// (whose `other` includes the geopotential). By the mean-value theorem on x/|x|^3 (whose Jacobian has
// norm 2/|x|^3), body b's tidal term at r obeys
//   |tidal_b| <= 2 mu_b |r| / (|r_b| - |r|)^3   for |r| < |r_b|.
// A lane with |a0| and every body's bound within a share 1/(NB + 1) of half
// the limit passes the exact test as well (by a factor 2, far beyond the
// rounding of either), so a lane this clears is decided as the exact test
// decides it. LEO to GEO lanes with Moon and Sun are cleared by 2-3 orders of
// magnitude; lanes near the Moon are not, and take the exact test.
template <int NB, bool Env, class V>
inline typename lane_ops<V>::mask clearly_dominant(const kepler_start<V>& k, const vec3<V>& a0,
                                                   const stage_bodies& st, double mu) noexcept {
    const V share = V(0.5 * central_dominance * mu / double(NB + 1)) * (k.inv_r0 * k.inv_r0);
    auto m = norm2(a0) <= share * share;
    if constexpr (Env) {
        if (has_environment(st)) return m && (share != share);  // none
    }
    static_for<NB>([&](auto b_index) {
        constexpr std::size_t b = decltype(b_index)::value;
        const V gap = V(st.distance[b]) - k.r0_norm;  // <= |r_b - r| (false below for gap <= 0)
        m = m && (V(2.0 * st.mu[b]) * k.r0_norm <= share * (gap * gap * gap));
    });
    return m;
}

// What the caller of stabilised_lanes knows and wants.
struct mode_decision_options {
    // The batch feels nothing but the central body (two-body kernel, a0 = 0),
    // which then dominates trivially (other = 0 passes the test).
    bool central_only;
    // The caller takes the other accelerations at the step start (`other`)
    // when they are formed; otherwise a lane the bound of clearly_dominant
    // clears needs no exact test.
    bool exact_wanted;
};

// other_known: whether `other` was set to the other accelerations at the
// step start (not needed, so not formed, when no lane passes the threshold or
// the mode is not automatic, or - exact_wanted false - when the bound of
// clearly_dominant clears every lane that passes it).
// Lanes with drag are never stabilised (neither `auto` nor `always`): the
// drag needs the velocity at every stage, and the deviation's stages carry
// only the deviation's (the reference orbit's velocity at interior stage
// times is not formed). They integrate in Cowell form.
template <int NB, bool Env, class V>
inline typename lane_ops<V>::mask stabilised_lanes(const kepler_start<V>& k, const vec3<V>& a0,
                                                   const typename lane_ops<V>::mask& alive_lanes, const V& h,
                                                   const stage_bodies& first_stage, const step_block& block,
                                                   const mode_decision_options& options, vec3<V>& other,
                                                   bool& other_known, const area_mass<V>* am = nullptr) noexcept {
    using L = lane_ops<V>;
    other_known = false;
    if (block.stabilise == stabilise_mode_code::off) return alive_lanes && (h != h);  // none
    auto alive = alive_lanes;
    if constexpr (Env) {
        if (first_stage.atmosphere) alive = alive && !(am->cd > V(0.0));
    }
    if (block.stabilise == stabilise_mode_code::always) return alive;
    const double mu = block.mu_central;
    const V inv_r = k.inv_r0;
    const V alpha = k.alpha;
    // Squared rates, no roots: n^2 = mu |alpha|^3, local rate^2 = mu / r^3.
    const V mean_motion_sq = V(mu) * (alpha * alpha * L::abs(alpha));
    const V local_rate_sq = V(mu) * (inv_r * inv_r * inv_r);
    const V n_sq = L::select(alpha > V(0.0), mean_motion_sq, L::max(mean_motion_sq, local_rate_sq));
    const double limit = block.stabilise_threshold * 2.0 * 3.14159265358979323846;
    auto m = alive && ((h * h) * n_sq > V(limit * limit));
    if (!options.central_only && L::any(m)) {
        if (!options.exact_wanted && L::all(clearly_dominant<NB, Env>(k, a0, first_stage, mu) || !m)) return m;
        other = perturbing_acceleration<NB, Env>(k.r0(), a0, first_stage, am);
        other_known = true;
        // |other| <= 0.1 mu / r^2, squared: |other|^2 <= 0.01 mu^2 / r^4.
        const V inv_r2 = inv_r * inv_r;
        m = m && (norm2(other) <= V(central_dominance * central_dominance * mu * mu) * (inv_r2 * inv_r2));
    }
    return m;
}

}  // namespace swarmprop::kernels::SWARMPROP_KERNEL_NS
