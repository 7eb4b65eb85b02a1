// The driver: validates, computes what is common to all lanes once per stage
// (third-body positions and the indirect term), and runs the kernels over tiles
// of lanes with TBB. Lanes never interact, so results do not depend on the
// thread count, the tile size or the lane order.
#include "swarmprop/propagator.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "attitude_checks.hpp"
#include "body_ephemeris.hpp"
#include "domain_checks.hpp"
#include "environment/atmosphere_layers.hpp"
#include "environment/earth_orientation.hpp"
#include "environment/geopotential.hpp"
#include "environment/harris_priester.hpp"
#include "evaluation_times.hpp"
#include "kernel_dispatch.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop {

namespace {

// Steps per block: a tile keeps its lanes in registers for this many steps.
constexpr std::size_t steps_per_block = 64;

// The stage data of a chunk of blocks is computed before the tiles run, and
// each tile then runs every block of the chunk (one parallel region per chunk:
// waking TBB's workers costs ~1 ms here, so one region per 64-step block made
// 2 threads only 1.6x at 16,384 objects). A chunk's stage data stays below
// this many bytes (RK8 with Moon and Sun: 1,408 steps; RK4: 4,672).
constexpr std::size_t chunk_stage_bytes = std::size_t(2) << 20;

// Two-body runs read no stage data: a chunk is bounded only by its step
// lengths (8 bytes per step).
constexpr std::size_t max_chunk_steps = 64 * 1024;

std::string number_text(double x) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
}

// The span [t_first, t_last] (seconds after the epoch) must be where the force
// model is valid (ephemeris_covers: 1900-2100 TT with Moon or Sun). Throws
// input_error naming the times.
void check_time_span(const force_model& forces, double t_first, double t_last, const char* origin) {
    const double limit = 1e12;  // ~31,700 years: beyond, times are not resolved anyway
    if (std::abs(t_first) > limit || std::abs(t_last) > limit)
        throw input_error(std::string(origin) + ": times " + number_text(t_first) + " .. " +
                          number_text(t_last) + " s after the epoch are beyond +-1e12 s");
    if (ephemeris_covers(forces, t_first, t_last)) return;
    const double epoch = forces.epoch_jd_tt1 + forces.epoch_jd_tt2;
    const double jd_first = epoch + std::min(t_first, t_last) / constants::seconds_per_day;
    const double jd_last = epoch + std::max(t_first, t_last) / constants::seconds_per_day;
    throw input_error(std::string(origin) + ": the run spans JD " + number_text(jd_first) + " .. " +
                      number_text(jd_last) +
                      " (TT), outside 1900-2100 where ERFA's Sun and Moon ephemerides are valid");
}

// Every lane that will be stepped and has attitude must describe a rigid
// body; otherwise input_error naming the lane (the kernels only check
// finiteness, and read "I1 != 0" as "has attitude").
void check_attitude_lanes(const swarm_state& state, const char* origin) {
    if (!state.has_attitude_arrays()) return;
    std::array<double, attitude_component_count> v{};
    for (std::size_t i = 0; i < state.size(); ++i) {
        if (state.status(i) != lane_status::ok || !state.has_attitude(i)) continue;
        for (int c = 0; c < attitude_component_count; ++c) v[c] = state.data(static_cast<attitude_component>(c))[i];
        // Non-finite values are the kernels' to mark (status nonfinite), as for r and v.
        bool finite = true;
        for (const double x : v) finite = finite && std::isfinite(x);
        if (!finite) continue;
        if (const auto issue = detail::check_attitude(v))
            throw input_error(std::string(origin) + ": lane " + std::to_string(i) + ": " + issue->column + ": " +
                              issue->message);
    }
}

kernels::attitude_arrays attitude_views(swarm_state& state) {
    if (!state.has_attitude_arrays()) return {};
    using a = attitude_component;
    return {{state.data(a::qw), state.data(a::qx), state.data(a::qy), state.data(a::qz)},
            {state.data(a::wx), state.data(a::wy), state.data(a::wz)},
            {state.data(a::I1), state.data(a::I2), state.data(a::I3)},
            {state.data(a::tx), state.data(a::ty), state.data(a::tz)},
            state.data(a::damping)};
}

}  // namespace

static_assert(kernels::max_geopotential_degree == max_geopotential_degree);

// The kernels read the mode as plain data: the two enums must agree.
static_assert(int(stabilise_mode::off) == int(kernels::stabilise_mode_code::off) &&
              int(stabilise_mode::automatic) == int(kernels::stabilise_mode_code::automatic) &&
              int(stabilise_mode::always) == int(kernels::stabilise_mode_code::always));

stabilise_mode parse_stabilise_mode(const std::string& text, const std::string& origin) {
    if (text == "off") return stabilise_mode::off;
    if (text == "auto") return stabilise_mode::automatic;
    if (text == "always") return stabilise_mode::always;
    throw input_error(origin + ": unknown stabilisation mode '" + text + "' (expected off, auto or always)");
}

const char* stabilise_mode_name(stabilise_mode mode) noexcept {
    switch (mode) {
        case stabilise_mode::off: return "off";
        case stabilise_mode::automatic: return "auto";
        case stabilise_mode::always: return "always";
    }
    return "?";
}

struct propagator::impl {
    propagator_options options;
    isa chosen_isa;
    const kernels::kernel_table* table;
    std::span<const double> fractions;
    unsigned threads;
    std::size_t tile_lanes;
    std::unique_ptr<tbb::task_arena> arena;  // null for one thread: serial path
    std::unique_ptr<detail::body_ephemeris> ephemeris;
    // The geopotential (null when off, degree < 2): the field the kernels
    // read (pointing into `geopotential`) and the rotation's nodes.
    std::unique_ptr<detail::geopotential> geopotential;
    kernels::geopotential_field field{};
    std::unique_ptr<detail::earth_orientation_nodes> orientation;
    // Drag (null when the atmosphere is off), and the Sun's positions for
    // radiation pressure and Harris-Priester's bulge whatever the third bodies.
    std::unique_ptr<detail::atmosphere_layers> atmosphere;
    std::unique_ptr<detail::body_ephemeris> sun_ephemeris;

    // The third bodies, with the Sun among them when the run reads its
    // position anyway (radiation pressure on some lane, Harris-Priester's
    // bulge): for the ephemeris span check.
    force_model forces_with_sun_if_used(const swarm_state& state) const {
        force_model f = options.forces;
        bool sun = options.environment.atmosphere == atmosphere_model::harris_priester;
        if (!sun && state.has_area_mass_arrays())
            for (const double c : state.values(area_mass_component::cr_area_mass)) sun = sun || c > 0.0;
        f.sun = f.sun || sun;
        return f;
    }

    // Runs steps k = 0 .. count-1 of a grid: step k starts at t_of(k) and lasts h_of(k).
    template <class TimeOf, class StepOf>
    propagation_summary run(swarm_state& state, std::size_t count, TimeOf t_of, StepOf h_of) const;
};

propagator::propagator(const propagator_options& options) : m_impl(std::make_unique<impl>()) {
    auto& p = *m_impl;
    p.options = options;
    p.chosen_isa = options.kernel_isa ? *options.kernel_isa : default_isa();
    require_isa(p.chosen_isa, "propagator_options.kernel_isa");
    if (static_cast<int>(options.method) < 0 || static_cast<int>(options.method) >= method_count)
        throw input_error("propagator_options.method: not a method of the registry");
    p.table = &detail::kernels_for(p.chosen_isa);
    if (!(options.stabilise_threshold > 0.0) || !std::isfinite(options.stabilise_threshold))
        throw input_error("propagator_options.stabilise_threshold = " + number_text(options.stabilise_threshold) +
                          ": must be finite and > 0 (a fraction of an orbit per step)");
    if (static_cast<int>(options.stabilise) < 0 || static_cast<int>(options.stabilise) > 2)
        throw input_error("propagator_options.stabilise: not a stabilisation mode");
    p.fractions = detail::evaluation_times(options.method);
    if (options.threads > max_threads)
        throw input_error("propagator_options.threads = " + std::to_string(options.threads) +
                          ": more than " + std::to_string(max_threads) + " threads");
    p.threads = options.threads == 0 ? unsigned(tbb::info::default_concurrency()) : options.threads;
    const std::size_t w = swarm_state::lane_padding;
    p.tile_lanes = std::max<std::size_t>(w, (options.tile_lanes + w - 1) / w * w);
    if (p.threads > 1) p.arena = std::make_unique<tbb::task_arena>(int(p.threads));
    p.ephemeris = std::make_unique<detail::body_ephemeris>(options.forces);
    const int degree = options.environment.geopotential_degree;
    if (degree < 0)
        throw input_error("propagator_options.environment.geopotential_degree = " + std::to_string(degree) +
                          ": must be >= 0 (0: point-mass Earth)");
    if (degree > kernels::max_geopotential_degree)
        throw input_error("propagator_options.environment.geopotential_degree = " + std::to_string(degree) +
                          ": above the kernels' " + std::to_string(kernels::max_geopotential_degree));
    if (degree >= 2) {
        const std::string path = options.environment.gravity_model_path.empty()
                                     ? default_gravity_model_path()
                                     : options.environment.gravity_model_path;
        // Reads degrees <= N only (the reader checks the rest of the file's
        // lines for their numbers); throws input_error "path:line: ...".
        const detail::gravity_field field = detail::read_gravity_field(path, degree);
        p.geopotential = std::make_unique<detail::geopotential>(field, degree);
        p.field = p.geopotential->kernel_view();
    }
    const environment_options& env = options.environment;
    if (static_cast<int>(env.atmosphere) < 0 || static_cast<int>(env.atmosphere) > 3)
        throw input_error("propagator_options.environment.atmosphere: not an atmosphere model");
    if (env.atmosphere != atmosphere_model::off) {
        if (!std::isfinite(env.decay_altitude) || env.decay_altitude < 0.0)
            throw input_error("propagator_options.environment.decay_altitude = " + number_text(env.decay_altitude) +
                              ": must be finite and >= 0 (m)");
        p.atmosphere = std::make_unique<detail::atmosphere_layers>(env, "propagator_options.environment");
    }
    if (degree >= 2 || p.atmosphere)
        p.orientation =
            std::make_unique<detail::earth_orientation_nodes>(options.forces.epoch_jd_tt1, options.forces.epoch_jd_tt2);
    force_model sun_only = options.forces;
    sun_only.moon = false;
    sun_only.sun = true;
    p.sun_ephemeris = std::make_unique<detail::body_ephemeris>(sun_only);
}

void check_in_domain(const swarm_state& state, const std::string& origin) {
    const double* x = state.data(component::x);
    const double* y = state.data(component::y);
    const double* z = state.data(component::z);
    const double* vx = state.data(component::vx);
    const double* vy = state.data(component::vy);
    const double* vz = state.data(component::vz);
    const double r2_clear = 0.999999 * (max_distance * max_distance);
    const double v2_clear = 0.999999 * (max_speed * max_speed);
    for (std::size_t i = 0; i < state.size(); ++i) {
        // Well inside, nearly every lane: nothing more to look at (~1 ns).
        if (x[i] * x[i] + y[i] * y[i] + z[i] * z[i] <= r2_clear &&
            vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i] <= v2_clear)
            continue;
        if (state.status(i) != lane_status::ok) continue;
        const double values[] = {x[i], y[i], z[i], vx[i], vy[i], vz[i]};
        bool finite = true;
        for (const double value : values) finite = finite && std::isfinite(value);
        if (!finite) continue;  // the kernels mark it nonfinite
        if (const auto issue = detail::check_domain(x[i], y[i], z[i], vx[i], vy[i], vz[i]))
            throw input_error(origin + ": lane " + std::to_string(i) + ": " + issue->message);
    }
}

propagator::~propagator() = default;
propagator::propagator(propagator&&) noexcept = default;
propagator& propagator::operator=(propagator&&) noexcept = default;

const propagator_options& propagator::options() const noexcept { return m_impl->options; }
isa propagator::kernel_isa() const noexcept { return m_impl->chosen_isa; }
unsigned propagator::thread_count() const noexcept {
    // An arena of more threads than TBB allows the process runs with the
    // allowed number (TBB warns once and ignores the rest of the request).
    const std::size_t allowed =
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    return unsigned(std::min<std::size_t>(m_impl->threads, std::max<std::size_t>(allowed, 1)));
}

template <class TimeOf, class StepOf>
propagation_summary propagator::impl::run(swarm_state& state, std::size_t count, TimeOf t_of,
                                          StepOf h_of) const {
    // Lanes that arrive non-finite or inside the Earth are marked by the
    // kernel when it loads them (counted in lanes_failed like later failures).
    propagation_summary summary;
    const int nb = options.forces.third_body_count();
    const bool attitude = state.has_attitude_arrays();
    // Radiation pressure: some lane has cr_area_mass > 0 (its drag needs only
    // the atmosphere).
    bool radiation_pressure = false;
    if (state.has_area_mass_arrays()) {
        const double* cr = state.data(area_mass_component::cr_area_mass);
        for (std::size_t i = 0; i < state.size() && !radiation_pressure; ++i) radiation_pressure = cr[i] > 0.0;
    }
    const bool environment = geopotential || atmosphere || radiation_pressure;
    const kernels::block_kernel kernel = attitude || environment
                                             ? table->run_general[static_cast<int>(options.method)][nb]
                                             : table->run[static_cast<int>(options.method)][nb];
    const std::size_t evals = fractions.size();

    kernels::lane_arrays lanes{state.data(component::x),   state.data(component::y),
                               state.data(component::z),   state.data(component::vx),
                               state.data(component::vy),  state.data(component::vz),
                               state.data(component::ax0), state.data(component::ay0),
                               state.data(component::az0), state.data(component::stabilised_steps),
                               state.data(component::event_time), state.status_data(),            attitude_views(state)};
    if (state.has_area_mass_arrays()) {
        lanes.cd_area_mass = state.data(area_mass_component::cd_area_mass);
        lanes.cr_area_mass = state.data(area_mass_component::cr_area_mass);
    }
    const std::size_t padded = state.padded_size();
    const std::size_t tiles = (padded + tile_lanes - 1) / tile_lanes;

    // Steps per chunk: whole blocks within the stage budget (two-body
    // without geopotential: one block of unused stage data, whose
    // geopotential pointer is null, serves every block).
    const bool per_stage = nb > 0 || environment;
    const std::size_t step_bytes = evals * sizeof(kernels::stage_bodies);
    const std::size_t chunk_steps =
        !per_stage ? max_chunk_steps
                   : std::max<std::size_t>(1, chunk_stage_bytes / step_bytes / steps_per_block) * steps_per_block;
    const std::size_t chunk = std::min(count, chunk_steps);
    const std::size_t chunk_blocks = (chunk + steps_per_block - 1) / steps_per_block;

    // Reused across calls on this thread: no allocation per step, and none per
    // call once a call of this size has run.
    thread_local std::vector<kernels::stage_bodies> stages;
    thread_local std::vector<double> h;
    thread_local std::vector<double> t_start;
    thread_local std::vector<kernels::step_block> blocks;
    stages.resize((!per_stage ? steps_per_block : chunk_blocks * steps_per_block) * evals);
    // (The vector is the thread's: a previous call may have left a field there.)
    if (!per_stage)
        for (kernels::stage_bodies& st : stages) {
            st.geopotential = nullptr;
            st.atmosphere = nullptr;
            st.radiation_pressure = false;
        }
    h.resize(chunk);
    t_start.resize(chunk);
    blocks.resize(chunk_blocks);
    std::atomic<std::size_t> failed{0};

    for (std::size_t first = 0; first < count; first += chunk) {
        const std::size_t n = std::min(chunk, count - first);
        for (std::size_t k = 0; k < n; ++k) {
            h[k] = h_of(first + k);
            const double t = t_of(first + k);
            t_start[k] = t;
            if (!per_stage) continue;
            for (std::size_t e = 0; e < evals; ++e) {
                const double te = t + fractions[e] * h[k];
                kernels::stage_bodies& st = stages[k * evals + e];
                st = detail::stage_bodies_at(options.forces, *ephemeris, te);
                // Once per stage time for all lanes (SPEC section 8).
                if (geopotential) st.geopotential = &field;
                Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
                if (orientation) {
                    m = orientation->at(te).gcrs_to_itrs;
                    for (int i = 0; i < 3; ++i)
                        for (int j = 0; j < 3; ++j) st.rotation[i][j] = m(i, j);
                }
                if (!atmosphere && !radiation_pressure) continue;
                const auto sun_at = sun_ephemeris->at(te).sun;
                const Eigen::Vector3d sun(sun_at[0], sun_at[1], sun_at[2]);
                st.radiation_pressure = radiation_pressure;
                for (int c = 0; c < 3; ++c) st.sun[c] = sun[c];
                if (!atmosphere) continue;
                st.atmosphere = &atmosphere->field();
                // Harris-Priester's apex: the Sun's direction turned by the lag
                // about the pole (harris_priester.hpp), as a GCRS unit vector.
                const Eigen::Vector3d s_itrs = (m * sun).normalized();
                const double lag = detail::harris_priester_lag_deg * 3.14159265358979323846 / 180.0;
                const double cl = std::cos(lag), sl = std::sin(lag);
                const Eigen::Vector3d apex_itrs(cl * s_itrs.x() - sl * s_itrs.y(), sl * s_itrs.x() + cl * s_itrs.y(),
                                                s_itrs.z());
                const Eigen::Vector3d apex = m.transpose() * apex_itrs;
                for (int c = 0; c < 3; ++c) st.apex[c] = apex[c];
            }
        }
        const std::size_t n_blocks = (n + steps_per_block - 1) / steps_per_block;
        for (std::size_t b = 0; b < n_blocks; ++b) {
            const std::size_t k0 = b * steps_per_block;
            blocks[b] = kernels::step_block{stages.data() + (!per_stage ? 0 : k0 * evals), h.data() + k0,
                                            std::min(steps_per_block, n - k0), constants::mu_earth,
                                            constants::earth_mean_radius * constants::earth_mean_radius,
                                            static_cast<kernels::stabilise_mode_code>(options.stabilise),
                                            options.stabilise_threshold,
                                            options.gravity_gradient,
                                            t_start.data() + k0,
                                            constants::earth_mean_radius,
                                            atmosphere ? options.environment.decay_altitude
                                                       : -std::numeric_limits<double>::infinity()};
        }
        // Each tile runs all blocks of the chunk; its lanes stay in L2 between
        // blocks. (A pointer, not the thread_local: inside a lambda run by a
        // worker, the name would denote the worker's own, empty, vector.)
        const kernels::step_block* const chunk_blocks_of_caller = blocks.data();
        auto run_tiles = [&](const tbb::blocked_range<std::size_t>& range) {
            std::size_t local = 0;
            for (std::size_t tile = range.begin(); tile != range.end(); ++tile) {
                const std::size_t begin = tile * tile_lanes;
                const std::size_t end = std::min(padded, begin + tile_lanes);
                for (std::size_t b = 0; b < n_blocks; ++b)
                    local += kernel(lanes, begin, end, chunk_blocks_of_caller[b]);
            }
            failed += local;
        };
        if (arena)
            arena->execute([&] { tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles), run_tiles); });
        else
            run_tiles(tbb::blocked_range<std::size_t>(0, tiles));
    }
    summary.steps = count;
    summary.lanes_failed = failed.load();
    return summary;
}

propagation_summary propagator::step(swarm_state& state, double t, double h) const {
    if (!std::isfinite(t)) throw input_error("step: time t = " + number_text(t) + " is not finite");
    if (!std::isfinite(h) || h == 0.0)
        throw input_error("step: step h = " + number_text(h) + " must be finite and non-zero");
    check_time_span(m_impl->forces_with_sun_if_used(state), t, t + h, "step");
    check_attitude_lanes(state, "step");
    return m_impl->run(state, 1, [t](std::size_t) { return t; }, [h](std::size_t) { return h; });
}

std::size_t grid_steps(double duration, double step) {
    if (!std::isfinite(step) || step <= 0.0)
        throw input_error("propagate: step " + number_text(step) + " s must be finite and > 0");
    if (!std::isfinite(duration) || duration <= 0.0)
        throw input_error("propagate: duration " + number_text(duration) + " s must be finite and > 0");
    // Whole steps, plus a shortened last one when the duration is not a
    // multiple of the step. A remainder below 1e-9 steps is rounding noise of
    // duration/step, not a step of its own.
    const double ratio = duration / step;
    if (!(ratio <= max_steps))
        throw input_error("propagate: duration " + number_text(duration) + " s in steps of " +
                          number_text(step) + " s is more than 2^53 steps");
    std::size_t count = static_cast<std::size_t>(std::floor(ratio));
    // The remainder duration - count * step, exactly rounded (fma): a
    // shortened last step only when it is more than 1e-9 of a step.
    const double remainder = std::fma(-double(count), step, duration);
    if (remainder > 1e-9 * step) ++count;
    if (count == 0) count = 1;
    return count;
}

propagation_summary propagator::propagate(swarm_state& state, double t0, double duration,
                                          double step) const {
    if (!std::isfinite(t0)) throw input_error("propagate: start time " + number_text(t0) + " is not finite");
    return propagate_steps(state, t0, duration, step, 0, grid_steps(duration, step));
}

propagation_summary propagator::propagate_steps(swarm_state& state, double t0, double duration, double step,
                                                std::size_t first, std::size_t last) const {
    if (!std::isfinite(t0)) throw input_error("propagate: start time " + number_text(t0) + " is not finite");
    const std::size_t count = grid_steps(duration, step);
    if (first >= last || last > count)
        throw input_error("propagate_steps: steps " + std::to_string(first) + " .. " + std::to_string(last) +
                          " (exclusive) are not a non-empty part of the grid's " + std::to_string(count) +
                          " steps");
    // Every time from the grid's own start t0 (never from `first`), so that a
    // run taken in parts computes the very same step times, stage times and
    // ephemeris values as one call.
    const double t_end = t0 + duration;
    auto t_of = [=](std::size_t k) { return t0 + double(k) * step; };
    auto h_of = [=](std::size_t k) { return k + 1 == count ? t_end - t_of(k) : step; };
    check_time_span(m_impl->forces_with_sun_if_used(state), t_of(first), last == count ? t_end : t_of(last),
                    "propagate");
    check_attitude_lanes(state, "propagate");
    return m_impl->run(state, last - first, [=](std::size_t k) { return t_of(first + k); },
                       [=](std::size_t k) { return h_of(first + k); });
}

}  // namespace swarmprop
