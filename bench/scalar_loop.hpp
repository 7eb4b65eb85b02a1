// The baseline the batch propagator is measured against: what a user writes
// around a scalar integrator, and how a classic simulator (Orbiter included)
// steps its vessels - one vessel at a time, array of structures, plain double
// arithmetic with the same formulas (SPEC sections 1-4): Earth point mass plus
// optional Moon and Sun with the indirect term. Compiled for the baseline ISA
// (x86-64 SSE2, no FMA), like a distribution's build of such a simulator.
//
// Per step ("frame") the third-body positions at the stage times are computed
// once for all vessels; then every vessel makes its step. Only the
// coefficient data (kernels/schemes/) is shared with the library.
#pragma once

#include <cstddef>
#include <vector>

#include "body_ephemeris.hpp"
#include "swarmprop/force_model.hpp"
#include "swarmprop/methods.hpp"
#include "swarmprop/state.hpp"

namespace swarmprop::bench {

struct vec {
    double x, y, z;
};

struct vessel {
    vec r, v, a0;
    bool ok;  // false: stopped (impact or non-finite), frozen like a library lane
};

// The vessels of a swarm_state, as a classic simulator holds them.
std::vector<vessel> vessels_of(const swarm_state& state);

class scalar_loop {
public:
    scalar_loop(method_id method, const force_model& forces);

    // `steps` steps of h from t0; returns how many vessels stopped.
    std::size_t propagate(std::vector<vessel>& vessels, double t0, std::size_t steps, double h) const;

private:
    using step_function = void (*)(vessel&, double h, const kernels::stage_bodies* stages, int bodies);
    method_id m_method;
    force_model m_forces;
    detail::body_ephemeris m_ephemeris;
    step_function m_step;
};

}  // namespace swarmprop::bench
