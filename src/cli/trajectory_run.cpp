#include "cli/trajectory_run.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "cli/cli_error.hpp"
#include "cli/trajectory_writer.hpp"
#include "swarmprop/atmosphere.hpp"
#include "swarmprop/environment.hpp"
#include "swarmprop/force_model.hpp"
#include "swarmprop/frames.hpp"
#include "swarmprop/methods.hpp"

namespace swarmprop::cli {

sampled_run run_sampled(const propagator& engine, object_table& table, const propagate_request& request,
                        std::size_t steps_total, progress_meter& meter) {
    const trajectory_request& tr = request.trajectory;
    swarm_state& state = table.state;
    if (tr.frame != output_frame::gcrs && state.has_attitude_arrays())
        throw usage_error(std::string("--frame ") + output_frame_name(tr.frame) + ": the input '" +
                          request.input.string() +
                          "' has attitude columns, which are written in GCRS only; use --frame gcrs");
    trajectory_metadata meta;
    meta.ids = table.ids;
    meta.epoch_text = request.epoch_text;
    meta.epoch_tt1 = request.options.forces.epoch_jd_tt1;
    meta.epoch_tt2 = request.options.forces.epoch_jd_tt2;
    meta.frame = tr.frame;
    meta.method = std::string(method(request.options.method).name);
    meta.step = request.step;
    meta.output_step = tr.output_step;
    meta.duration = request.duration;
    // The whole force model, as the summary names it.
    meta.force_model = bodies_name(request.options.forces) + "; earth gravity " +
                       gravity_model_name(request.options.environment) + "; atmosphere " +
                       atmosphere_name(request.options.environment);
    meta.names = table.names;
    meta.samples = sample_count(steps_total, tr.steps_per_sample);
    const std::unique_ptr<trajectory_writer> writer = make_trajectory_writer(tr.format, request.output, meta);

    // One sample's copy in the output frame: the only per-object memory.
    const std::size_t n = table.ids.size();
    std::vector<double> columns[6];
    for (auto& c : columns) c.resize(n);
    constexpr component parts[6] = {component::x,  component::y,  component::z,
                                    component::vx, component::vy, component::vz};
    sampled_run result;
    result.samples = meta.samples;
    const auto timed = [&](auto&& work) {
        const auto start = std::chrono::steady_clock::now();
        work();
        result.writing_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const auto emit = [&](std::size_t step_index) {
        // The grid's own times (propagate_steps: step k starts at k * step,
        // the last ends at the duration).
        const double t = step_index == steps_total ? request.duration : double(step_index) * request.step;
        for (int c = 0; c < 6; ++c) std::copy_n(state.data(parts[c]), n, columns[c].begin());
        convert_from_gcrs(tr.frame, meta.epoch_tt1, meta.epoch_tt2, t, columns[0], columns[1], columns[2],
                          columns[3], columns[4], columns[5]);
        writer->sample({t, columns[0], columns[1], columns[2], columns[3], columns[4], columns[5], &state});
    };

    timed([&] { emit(0); });
    std::size_t done = 0;
    for (std::size_t j = 1; j < meta.samples; ++j) {
        const std::size_t until = sample_step(j, steps_total, tr.steps_per_sample);
        result.lanes_failed +=
            propagate_with_progress(engine, state, request.duration, request.step, done, until, meter)
                .lanes_failed;
        done = until;
        timed([&] { emit(done); });
    }
    timed([&] { writer->commit(); });
    return result;
}

}  // namespace swarmprop::cli
