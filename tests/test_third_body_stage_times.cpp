// Every method evaluates the Moon and the Sun at its own stage times: the
// kernels agree with a plain reference that places the bodies at the textbook
// times (RK c_j; L/s, L/d at t_n, t_n+1; Q at t_n, t_n + h/2, t_n+1; SY kicks
// in the middle of each substep), over 10 days at 600 s ending with a
// shortened step, on orbits where the third bodies matter.
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <cmath>

#include "body_ephemeris.hpp"
#include "schemes/rk_tableaux.hpp"
#include "schemes/yoshida.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

namespace {

using vec = Eigen::Vector3d;

struct reference {
    detail::body_ephemeris ephemeris{force_model{}};
    double time_shift = 0.0;  // bodies at t + shift * h: proves the test can tell

    vec acceleration(double t, const vec& r) const {
        const auto p = ephemeris.at(t);
        vec a = -constants::mu_earth / std::pow(r.norm(), 3) * r;
        const vec bodies[2] = {vec(p.moon[0], p.moon[1], p.moon[2]), vec(p.sun[0], p.sun[1], p.sun[2])};
        const double mu[2] = {constants::mu_moon, constants::mu_sun};
        for (int b = 0; b < 2; ++b) {
            const vec d = bodies[b] - r;
            a += mu[b] * (d / std::pow(d.norm(), 3) - bodies[b] / std::pow(bodies[b].norm(), 3));
        }
        return a;
    }

    template <class T>
    void rk(const T& tab, vec& r, vec& v, double t, double h) const {
        constexpr std::size_t n = T::stages;
        vec kr[n], kv[n];
        for (std::size_t j = 0; j < n; ++j) {
            vec sr = vec::Zero(), sv = vec::Zero();
            for (std::size_t i = 0; i < j; ++i) {
                sr += tab.a[j][i] * kr[i];
                sv += tab.a[j][i] * kv[i];
            }
            kr[j] = h * (v + sv);
            kv[j] = h * acceleration(t + (tab.c[j] + time_shift) * h, r + sr);
        }
        for (std::size_t j = 0; j < n; ++j) {
            r += tab.b[j] * kr[j];
            v += tab.b[j] * kv[j];
        }
    }

    void linear(vec& r, vec& v, double t, double h, int passes) const {
        const double s = time_shift * h;
        const vec an = acceleration(t + s, r);
        vec a_end = acceleration(t + h + s, r + h * v + h * h / 2 * an);
        vec dv, dr;
        for (int p = 1;; ++p) {
            dv = h * (an + a_end) / 2;
            dr = h * v + h * dv / 2;
            if (p == passes) break;
            a_end = acceleration(t + h + s, r + dr);
        }
        r += dr;
        v += dv;
    }

    void quadratic(vec& r, vec& v, double t, double h) const {
        const double s = time_shift * h;
        const vec an = acceleration(t + s, r);
        const vec ah = acceleration(t + h / 2 + s, r + h / 2 * v + h * h / 8 * an);
        const vec a_end = acceleration(t + h + s, r + h * v + h * h / 2 * ah);
        r += h * v + h * h * (an + 2 * ah) / 6;
        v += h * (an + 4 * ah + a_end) / 6;
    }

    template <class C>
    void composition(const C& c, vec& r, vec& v, double t, double h) const {
        for (std::size_t k = 0; k < C::substeps; ++k) {
            const double tau = c.w[k] * h;
            r += tau / 2 * v;
            t += tau / 2;
            v += tau * acceleration(t + time_shift * h, r);
            r += tau / 2 * v;
            t += tau / 2;
        }
    }

    void step(method_id m, vec& r, vec& v, double t, double h) const {
        namespace sc = schemes;
        switch (m) {
            case method_id::euler: return rk(sc::euler_tableau, r, v, t, h);
            case method_id::rk2a: return rk(sc::rk2a_tableau, r, v, t, h);
            case method_id::rk2b: return rk(sc::rk2b_tableau, r, v, t, h);
            case method_id::rk3: return rk(sc::rk3_tableau, r, v, t, h);
            case method_id::rk4: return rk(sc::rk4_tableau, r, v, t, h);
            case method_id::rk5: return rk(sc::rk5_tableau, r, v, t, h);
            case method_id::rk6: return rk(sc::rk6_tableau, r, v, t, h);
            case method_id::rk7: return rk(sc::rk7_tableau, r, v, t, h);
            case method_id::rk8: return rk(sc::rk8_tableau, r, v, t, h);
            case method_id::ls: return linear(r, v, t, h, 1);
            case method_id::ld: return linear(r, v, t, h, 2);
            case method_id::q: return quadratic(r, v, t, h);
            case method_id::sy2: return composition(sc::sy2_composition, r, v, t, h);
            case method_id::sy4: return composition(sc::sy4_composition, r, v, t, h);
            case method_id::sy6: return composition(sc::sy6_composition, r, v, t, h);
            case method_id::sy8: return composition(sc::sy8_composition, r, v, t, h);
        }
    }
};

constexpr double step_s = 600.0;
constexpr double duration_s = 10.0 * 86400.0 + 250.0;  // the last step is 250 s

// Largest position difference between the library and the reference.
double worst_difference(method_id m, const reference& ref) {
    const kepler_elements orbits[] = {{42164e3, 0.01, 0.1, 1.0, 2.0, 3.0}, {100000e3, 0.3, 0.5, 1.0, 2.0, 0.2}};
    double worst = 0.0;
    for (const auto& el : orbits) {
        const cartesian_state c = to_cartesian(el, constants::mu_earth);
        swarm_state state(1);
        state.set_lane(0, c.r, c.v);
        propagator_options options;
        options.method = m;
        options.threads = 1;
        options.stabilise = stabilise_mode::off;  // the Cowell stage times are under test
        propagator(options).propagate(state, 0.0, duration_s, step_s);
        vec r = c.r, v = c.v;
        const auto whole = std::size_t(std::floor(duration_s / step_s));
        for (std::size_t k = 0; k < whole; ++k) ref.step(m, r, v, double(k) * step_s, step_s);
        ref.step(m, r, v, double(whole) * step_s, duration_s - double(whole) * step_s);
        worst = std::max(worst, (state.position(0) - r).norm());
    }
    return worst;
}

}  // namespace

TEST_CASE("third bodies are evaluated at every method's stage times", "[third-body][slow]") {
    const reference ref;
    for (const method_info& m : method_registry()) {
        DYNAMIC_SECTION(m.name) {
            const double d = worst_difference(m.id, ref);
            INFO(m.name << ": library vs reference " << d << " m after 10 days");
            CHECK(d < 1e-3);
        }
    }
}

TEST_CASE("the stage-time check notices bodies placed 1% of a step off", "[third-body]") {
    reference shifted;
    shifted.time_shift = 0.01;
    const double d = worst_difference(method_id::rk4, shifted);
    INFO("shifted reference differs by " << d << " m");
    CHECK(d > 1.0);
}
