// The environment study of issue 20 (`swarmprop study environment`): what each
// force of SPEC section 8 does to a population in one day. The full model
// (geopotential, drag, solar radiation pressure, Moon and Sun) is propagated
// once, then again with each force removed in turn, and once more at half the
// step (the integrator's own error, the floor under every difference). The
// positions of every run are sampled at fixed times; the differences to the
// full model are summarised per object kind (environment_tables.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "swarmprop/propagator.hpp"
#include "swarmprop/state.hpp"

namespace swarmprop::study {

// The runs, in output order: the full model first, then one force removed
// each, then the full model at half the step.
enum class environment_variant : int { full, no_geopotential, no_drag, no_radiation_pressure, no_third_bodies, half_step };
inline constexpr int environment_variant_count = 6;
// "full", "geopotential", "drag", "srp", "third-bodies", "integrator": the
// name of what the difference to the full model measures.
const char* environment_variant_name(environment_variant v) noexcept;

struct environment_settings {
    // The full model: its method, forces (Moon, Sun, epoch), environment
    // (geopotential degree, atmosphere) and threads; the variants derive from it.
    propagator_options full;
    double step = 30.0;           // s
    double duration = 86400.0;    // s
    double sample_every = 900.0;  // s; a whole number of steps, dividing the duration
};

// Throws input_error naming the setting: step, duration or sample interval
// not finite and > 0, a sample interval that is not a whole number of steps
// or does not divide the duration, a full model without the geopotential
// (degree < 2), drag, or the Moon and Sun (there would be nothing to remove).
void validate(const environment_settings& settings);

// The objects and what kind each is (an index into kinds).
struct environment_population {
    swarm_state state;
    std::vector<std::string> kinds;        // e.g. "walker-shell", "fragments"
    std::vector<std::size_t> kind_of_lane;  // state.size() entries
};

struct environment_run {
    environment_variant variant;
    // Sample times (s after the epoch; 0 included) and the positions at each:
    // x[s][lane] ... (m). A lane that left status ok is marked in `lost`
    // from the sample at which it was first seen not ok.
    std::vector<double> times;
    std::vector<std::vector<double>> x, y, z;
    std::vector<std::vector<unsigned char>> lost;
    double seconds = 0.0;  // wall time of the propagation
};

struct environment_runs {
    std::vector<environment_run> runs;  // environment_variant order
};

using environment_progress = std::function<void(const environment_run&)>;

// Validates, then runs every variant on a copy of population.state.
environment_runs run_environment_study(const environment_settings& settings, const environment_population& population,
                                       const environment_progress& progress = {});

// The options and initial state of one variant (exposed for the tests).
propagator_options variant_options(const environment_settings& settings, environment_variant v);
swarm_state variant_state(const swarm_state& initial, environment_variant v);

}  // namespace swarmprop::study
