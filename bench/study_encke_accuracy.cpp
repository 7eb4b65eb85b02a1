// Accuracy of orbit stabilisation with Moon and Sun (issue 3): one LEO object
// (6878 km, e = 0.001, i = 0.9 rad), one day from 2024-03-01T00:00 TT, every
// method at steps of 60-600 s, stabilised (automatic mode) and Cowell,
// against RK8 at 5 s (Cowell). Also prints what a Kepler-only step (Orbiter's
// stabilised step: perturbations dropped) gets, the bar the stabilised result
// must clear 20 times. Prints a Markdown table (metres after one day).
//
//   build/bench/study_encke_accuracy
#include <cstdio>

#include "swarmprop/constants.hpp"
#include "swarmprop/force_model.hpp"
#include "swarmprop/kepler.hpp"
#include "swarmprop/methods.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;

int main() {
    const double mu = constants::mu_earth;
    const double day = 86400.0;
    const cartesian_state leo = to_cartesian({6878e3, 0.001, 0.9, 0.3, 0.5, 0.1}, mu);
    propagator_options base;
    base.threads = 1;
    set_epoch_iso(base.forces, "2024-03-01T00:00:00");
    auto run = [&](method_id m, stabilise_mode mode, double h) {
        propagator_options o = base;
        o.method = m;
        o.stabilise = mode;
        swarm_state s(1);
        s.set_lane(0, leo.r, leo.v);
        propagator(o).propagate(s, 0.0, day, h);
        return s.position(0);
    };
    const Eigen::Vector3d reference = run(method_id::rk8, stabilise_mode::off, 5.0);
    const double kepler_only = (kepler_propagate(leo, mu, day).r - reference).norm();
    std::printf("Reference: RK8, 5 s, Cowell. Kepler-only (perturbations dropped): %.3g m; 20x below: %.3g m.\n\n",
                kepler_only, kepler_only / 20.0);
    const double steps[] = {60.0, 120.0, 300.0, 600.0};
    std::printf("| method |");
    for (const double h : steps) std::printf(" %g s stabilised | %g s Cowell |", h, h);
    std::printf("\n|---|");
    for (std::size_t i = 0; i < 2 * std::size(steps); ++i) std::printf("---|");
    std::printf("\n");
    for (const method_info& m : method_registry()) {
        std::printf("| %s |", std::string(m.name).c_str());
        for (const double h : steps) {
            const double stabilised = (run(m.id, stabilise_mode::automatic, h) - reference).norm();
            const double cowell = (run(m.id, stabilise_mode::off, h) - reference).norm();
            std::printf(" %.3g%s | %.3g |", stabilised, stabilised * 20.0 < kepler_only ? "" : " (!)", cowell);
        }
        std::printf("\n");
    }
    std::printf("\n(!) = not 20x closer than the Kepler-only step.\n");
}
