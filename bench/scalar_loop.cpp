#include "scalar_loop.hpp"

#include <cmath>
#include <stdexcept>

#include "evaluation_times.hpp"
#include "schemes/method_schemes.hpp"
#include "swarmprop/constants.hpp"

namespace swarmprop::bench {

namespace {

constexpr std::size_t max_evaluations = 16;  // SY8 makes 15

vec operator+(const vec& a, const vec& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
vec operator-(const vec& a, const vec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
vec operator*(double s, const vec& a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(const vec& a, const vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
vec at(const double (&p)[3]) { return {p[0], p[1], p[2]}; }

// A(t, r) = -mu_c r/|r|^3 + a0 + sum_b mu_b [(r_b - r)/|r_b - r|^3 - r_b/|r_b|^3].
vec acceleration(const vec& r, const vec& a0, const kernels::stage_bodies& st, int bodies) {
    vec small = a0;
    for (int b = 0; b < bodies; ++b) {
        const vec d = at(st.position[b]) - r;
        const double d2 = dot(d, d);
        small = small + ((st.mu[b] / (d2 * std::sqrt(d2))) * d - at(st.indirect[b]));
    }
    const double r2 = dot(r, r);
    return (-constants::mu_earth / (r2 * std::sqrt(r2))) * r + small;
}

// Explicit Runge-Kutta with a Butcher tableau (zero coefficients skipped).
template <const auto& T>
void rk(vessel& s, double h, const kernels::stage_bodies* st, int bodies) {
    constexpr std::size_t S = T.stages;
    vec kr[S], kv[S];
    for (std::size_t j = 0; j < S; ++j) {
        vec yr = s.r, yv = s.v;
        for (std::size_t i = 0; i < j; ++i) {
            if (T.a[j][i] == 0.0) continue;
            yr = yr + T.a[j][i] * kr[i];
            yv = yv + T.a[j][i] * kv[i];
        }
        kr[j] = h * yv;
        kv[j] = h * acceleration(yr, s.a0, st[j], bodies);
    }
    for (std::size_t j = 0; j < S; ++j) {
        if (T.b[j] == 0.0) continue;
        s.r = s.r + T.b[j] * kr[j];
        s.v = s.v + T.b[j] * kv[j];
    }
}

// L/s (passes 1) and L/d (passes 2), technote section 2.1-2.2.
template <int Passes>
void linear(vessel& s, double h, const kernels::stage_bodies* st, int bodies) {
    const vec an = acceleration(s.r, s.a0, st[0], bodies);
    vec a_end = acceleration(s.r + h * s.v + (0.5 * h * h) * an, s.a0, st[1], bodies);
    vec dv{}, dr{};
    for (int pass = 1;; ++pass) {
        dv = (0.5 * h) * (an + a_end);
        dr = h * s.v + (0.5 * h) * dv;
        if (pass == Passes) break;
        a_end = acceleration(s.r + dr, s.a0, st[1 + pass], bodies);
    }
    s.r = s.r + dr;
    s.v = s.v + dv;
}

// Q, technote section 2.3 (the quadratic through a_n, a_h, a* integrated).
void quadratic(vessel& s, double h, const kernels::stage_bodies* st, int bodies) {
    const vec an = acceleration(s.r, s.a0, st[0], bodies);
    const double hh = 0.5 * h;
    const vec ah = acceleration(s.r + hh * s.v + (0.5 * hh * hh) * an, s.a0, st[1], bodies);
    const vec a_end = acceleration(s.r + h * s.v + (0.5 * h * h) * ah, s.a0, st[2], bodies);
    s.r = s.r + h * s.v + (h * h / 6.0) * (an + 2.0 * ah);
    s.v = s.v + (h / 6.0) * (an + 4.0 * ah + a_end);
}

// Yoshida composition of drift-kick-drift leapfrogs (SPEC section 4).
template <const auto& C>
void composition(vessel& s, double h, const kernels::stage_bodies* st, int bodies) {
    for (std::size_t k = 0; k < C.substeps; ++k) {
        const double tau = C.w[k] * h;
        s.r = s.r + (0.5 * tau) * s.v;
        s.v = s.v + tau * acceleration(s.r, s.a0, st[k], bodies);
        s.r = s.r + (0.5 * tau) * s.v;
    }
}

template <method_id M>
constexpr auto step_of() {
    using S = schemes::scheme_of<M>;
    if constexpr (S::kind == schemes::scheme_kind::runge_kutta) return &rk<S::data>;
    else if constexpr (S::kind == schemes::scheme_kind::composition) return &composition<S::data>;
    else if constexpr (S::kind == schemes::scheme_kind::linear) return &linear<S::passes>;
    else return &quadratic;
}

bool healthy(const vessel& s) {
    const double sum = s.r.x + s.r.y + s.r.z + s.v.x + s.v.y + s.v.z;
    return std::isfinite(sum) && dot(s.r, s.r) >= constants::earth_mean_radius * constants::earth_mean_radius;
}

}  // namespace

std::vector<vessel> vessels_of(const swarm_state& state) {
    std::vector<vessel> out(state.size());
    for (std::size_t i = 0; i < state.size(); ++i) {
        const auto r = state.position(i), v = state.velocity(i), a0 = state.extra_acceleration(i);
        out[i] = {{r.x(), r.y(), r.z()}, {v.x(), v.y(), v.z()}, {a0.x(), a0.y(), a0.z()}, true};
    }
    return out;
}

scalar_loop::scalar_loop(method_id method, const force_model& forces)
    : m_method(method), m_forces(forces), m_ephemeris(forces), m_step(nullptr) {
    if (detail::evaluation_times(method).size() > max_evaluations)
        throw std::logic_error("scalar_loop: more evaluations per step than max_evaluations");
    schemes::for_each_method([&](auto m) {
        if (decltype(m)::value == method) m_step = step_of<decltype(m)::value>();
    });
}

std::size_t scalar_loop::propagate(std::vector<vessel>& vessels, double t0, std::size_t steps, double h) const {
    const auto fractions = detail::evaluation_times(m_method);
    const int bodies = m_forces.third_body_count();
    kernels::stage_bodies stages[max_evaluations];
    std::size_t stopped = 0;
    for (std::size_t n = 0; n < steps; ++n) {
        const double t = t0 + double(n) * h;
        for (std::size_t e = 0; e < fractions.size(); ++e)
            stages[e] = detail::stage_bodies_at(m_forces, m_ephemeris, t + fractions[e] * h);
        for (vessel& s : vessels) {
            if (!s.ok) continue;
            vessel next = s;
            m_step(next, h, stages, bodies);
            if (healthy(next)) {
                s = next;
            } else {
                s.ok = false;
                ++stopped;
            }
        }
    }
    return stopped;
}

}  // namespace swarmprop::bench
