#include "study/environment_study.hpp"

#include <chrono>
#include <cmath>
#include <string>

#include "swarmprop/errors.hpp"

namespace swarmprop::study {

namespace {

std::string number(double value) {
    char text[48];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

bool positive_finite(double value) { return std::isfinite(value) && value > 0.0; }

// k for value = k * unit with k a whole number >= 1, or 0 when it is not one
// (within 1e-9 of a unit, the grid's own tolerance: grid_steps).
std::size_t whole_multiple(double value, double unit) {
    const double k = std::round(value / unit);
    if (k < 1.0 || std::abs(value - k * unit) > 1e-9 * unit) return 0;
    return static_cast<std::size_t>(k);
}

}  // namespace

const char* environment_variant_name(environment_variant v) noexcept {
    switch (v) {
        case environment_variant::full: return "full";
        case environment_variant::no_geopotential: return "geopotential";
        case environment_variant::no_drag: return "drag";
        case environment_variant::no_radiation_pressure: return "srp";
        case environment_variant::no_third_bodies: return "third-bodies";
        case environment_variant::half_step: return "integrator";
    }
    return "?";
}

void validate(const environment_settings& s) {
    if (!positive_finite(s.step)) throw input_error("step = " + number(s.step) + " s: must be finite and > 0");
    if (!positive_finite(s.duration))
        throw input_error("duration = " + number(s.duration) + " s: must be finite and > 0");
    if (!positive_finite(s.sample_every))
        throw input_error("sample interval = " + number(s.sample_every) + " s: must be finite and > 0");
    if (whole_multiple(s.sample_every, s.step) == 0)
        throw input_error("sample interval = " + number(s.sample_every) + " s: not a whole number of steps of " +
                          number(s.step) + " s");
    if (whole_multiple(s.duration, s.sample_every) == 0)
        throw input_error("sample interval = " + number(s.sample_every) + " s: does not divide the duration of " +
                          number(s.duration) + " s");
    if (s.full.environment.geopotential_degree < 2)
        throw input_error("the full model has no geopotential (degree " +
                          std::to_string(s.full.environment.geopotential_degree) + "): nothing to remove");
    if (s.full.environment.atmosphere == atmosphere_model::off)
        throw input_error("the full model has no atmosphere: nothing to remove");
    if (!s.full.forces.moon && !s.full.forces.sun)
        throw input_error("the full model has neither Moon nor Sun: nothing to remove");
}

propagator_options variant_options(const environment_settings& settings, environment_variant v) {
    propagator_options o = settings.full;
    switch (v) {
        case environment_variant::no_geopotential: o.environment.geopotential_degree = 0; break;
        // No atmosphere also means no decay (it is the atmosphere's event).
        case environment_variant::no_drag: o.environment.atmosphere = atmosphere_model::off; break;
        case environment_variant::no_third_bodies: o.forces.moon = o.forces.sun = false; break;
        default: break;  // SRP is lane data (variant_state); the half step is the grid's
    }
    return o;
}

swarm_state variant_state(const swarm_state& initial, environment_variant v) {
    swarm_state s = initial;
    // The propagator applies radiation pressure to lanes with C_R A/m > 0:
    // zeros remove it and nothing else.
    if (v == environment_variant::no_radiation_pressure && s.has_area_mass_arrays())
        for (double& c : s.values(area_mass_component::cr_area_mass)) c = 0.0;
    return s;
}

namespace {

void sample(const swarm_state& s, double t, environment_run& run) {
    run.times.push_back(t);
    const std::size_t n = s.size();
    const auto xs = s.values(component::x), ys = s.values(component::y), zs = s.values(component::z);
    run.x.emplace_back(xs.begin(), xs.end());
    run.y.emplace_back(ys.begin(), ys.end());
    run.z.emplace_back(zs.begin(), zs.end());
    std::vector<unsigned char> lost(n);
    for (std::size_t i = 0; i < n; ++i) lost[i] = s.status(i) != lane_status::ok;
    run.lost.push_back(std::move(lost));
}

environment_run run_variant(const environment_settings& settings, const environment_population& population,
                            environment_variant v) {
    const double step = v == environment_variant::half_step ? 0.5 * settings.step : settings.step;
    const propagator prop(variant_options(settings, v));
    swarm_state state = variant_state(population.state, v);
    environment_run run{v, {}, {}, {}, {}, {}, 0.0};
    const std::size_t per_sample = whole_multiple(settings.sample_every, step);
    const std::size_t samples = whole_multiple(settings.duration, settings.sample_every);
    const auto start = std::chrono::steady_clock::now();
    sample(state, 0.0, run);
    // The parts of one grid: the same bits as a single propagate() call.
    for (std::size_t k = 0; k < samples; ++k) {
        prop.propagate_steps(state, 0.0, settings.duration, step, k * per_sample, (k + 1) * per_sample);
        sample(state, double(k + 1) * settings.sample_every, run);
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

}  // namespace

environment_runs run_environment_study(const environment_settings& settings, const environment_population& population,
                                       const environment_progress& progress) {
    validate(settings);
    if (population.kind_of_lane.size() != population.state.size())
        throw input_error("environment study: " + std::to_string(population.kind_of_lane.size()) +
                          " kinds for " + std::to_string(population.state.size()) + " objects");
    for (const std::size_t k : population.kind_of_lane)
        if (k >= population.kinds.size()) throw input_error("environment study: kind index out of range");
    environment_runs out;
    for (int v = 0; v < environment_variant_count; ++v) {
        out.runs.push_back(run_variant(settings, population, static_cast<environment_variant>(v)));
        if (progress) progress(out.runs.back());
    }
    return out;
}

}  // namespace swarmprop::study
