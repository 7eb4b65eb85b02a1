// `swarmprop propagate`: read objects, propagate them, write their final states.
//
// Every option is checked before the input is read, and the input before any
// step is taken, so mistakes cost no run time; the output is written only at
// the end and atomically, so a failed run leaves no file (and no clobbered one).
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <thread>

#include "cli/cli_error.hpp"
#include "cli/commands.hpp"
#include "cli/ephemeris_span.hpp"
#include "cli/options.hpp"
#include "cli/output_check.hpp"
#include "cli/values.hpp"
#include "io/message_text.hpp"
#include "swarmprop/force_model.hpp"
#include "swarmprop/io.hpp"
#include "swarmprop/isa.hpp"
#include "swarmprop/methods.hpp"
#include "swarmprop/propagator.hpp"

namespace swarmprop::cli {

namespace {

constexpr option_spec propagate_options[] = {
    {"input", "IN.csv",
     "objects: columns id,x,y,z,vx,vy,vz [ax0,ay0,az0] in m, m/s, m/s^2; optional attitude "
     "qw,qx,qy,qz,wx,wy,wz,I1,I2,I3 [tx,ty,tz,damping]",
     true},
    {"output", "OUT.csv",
     "final states (id,x,y,z,vx,vy,vz[,attitude],stabilised_steps,status,t_event); replaced atomically",
     true},
    {"method", "NAME", "integration method; `swarmprop methods` lists them", true},
    {"step", "SECONDS", "step length, > 0", true},
    {"duration", "SECONDS", "time to propagate, > 0; a remainder shortens the last step", true},
    {"bodies", "LIST", "earth, earth,moon, earth,sun or earth,moon,sun (default earth,moon,sun)"},
    {"epoch", "ISO-8601", "TT epoch of the input states, e.g. 2024-03-01T00:00:00 (default J2000.0)"},
    {"threads", "N", "worker threads, 1 .. 4096; no more than TBB grants run (default: all cores)"},
    {"isa", "NAME", "kernel instruction set; `swarmprop isas` lists them (default: the best)"},
    {"stabilise", "MODE", "orbit stabilisation (Encke): auto, off or always (default auto)"},
    {"stabilise-threshold", "X", "auto: stabilise when a step covers more than X of an orbit (default 1e-3)"},
    {"gravity-gradient", "on|off",
     "gravity-gradient torque (with its damping) on objects with attitude (default on)"},
};

constexpr std::string_view default_epoch_text = "2000-01-01T12:00:00 TT (J2000.0)";

struct propagate_request {
    std::filesystem::path input;
    std::filesystem::path output;
    propagator_options options;
    double step = 0.0;
    double duration = 0.0;
    std::string epoch_text{default_epoch_text};
    unsigned threads_requested = 0;  // --threads; 0: all cores
};

std::string valid_method_names() {
    std::string list;
    for (const method_info& m : method_registry()) list += (list.empty() ? "" : ", ") + std::string(m.name);
    return list + " (rk2 = rk2b)";
}

std::string valid_isa_names() {
    std::string list;
    for (int i = 0; i < isa_count; ++i) list += (i ? ", " : "") + std::string(isa_name(static_cast<isa>(i)));
    return list;
}

propagate_request parse_request(const parsed_options& options) {
    propagate_request request;
    request.input = *options.value("input");
    request.output = *options.value("output");

    const std::string method_text = *options.value("method");
    const std::optional<method_id> method = parse_method(method_text);
    if (!method) {
        throw usage_error("--method \"" + method_text + "\": unknown method; valid: " + valid_method_names());
    }
    request.options.method = *method;
    request.step = positive_number(*options.value("step"), "step");
    request.duration = positive_number(*options.value("duration"), "duration");
    if (!(request.duration / request.step <= max_steps)) {
        throw usage_error("--duration " + options.value("duration").value() + " / --step " +
                          options.value("step").value() + " gives more than 2^53 steps");
    }

    // The library's messages for these two already name the option and text.
    if (const auto bodies = options.value("bodies")) {
        request.options.forces = parse_bodies(*bodies, request.options.forces);
    }
    if (const auto epoch = options.value("epoch")) {
        set_epoch_iso(request.options.forces, *epoch);
        // set_epoch_iso takes a trailing " TT" as well; show it once.
        std::string_view shown = *epoch;
        if (shown.ends_with(" TT")) shown.remove_suffix(3);
        request.epoch_text = std::string(shown) + " TT";
    }
    check_ephemeris_span(request.options.forces, request.duration, options.value("epoch"),
                         *options.value("duration"), "--duration", true);
    if (const auto threads = options.value("threads")) {
        request.threads_requested = positive_integer(*threads, "threads");
        if (request.threads_requested > max_threads) {
            throw usage_error("--threads \"" + *threads + "\": at most " + std::to_string(max_threads));
        }
        // No more than TBB grants: the rest would not run, and asking for it
        // makes TBB print a warning of its own.
        const std::size_t allowed =
            tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
        request.options.threads =
            unsigned(std::min<std::size_t>(request.threads_requested, std::max<std::size_t>(allowed, 1)));
    }
    if (const auto isa_text = options.value("isa")) {
        const std::optional<isa> which = parse_isa(*isa_text);
        if (!which)
            throw usage_error("--isa \"" + *isa_text + "\": unknown ISA; valid: " + valid_isa_names());
        require_isa(*which, "--isa");
        request.options.kernel_isa = *which;
    }
    if (const auto mode = options.value("stabilise")) {
        request.options.stabilise = parse_stabilise_mode(*mode, "--stabilise");
    }
    if (const auto threshold = options.value("stabilise-threshold")) {
        request.options.stabilise_threshold = positive_number(*threshold, "stabilise-threshold");
    }
    if (const auto gg = options.value("gravity-gradient")) {
        if (*gg == "on")
            request.options.gravity_gradient = true;
        else if (*gg == "off")
            request.options.gravity_gradient = false;
        else
            throw usage_error("--gravity-gradient \"" + *gg + "\": expected on or off");
    }
    check_output_path(request.output, "output");
    // The result replaces its target atomically, so writing over the input
    // would lose it (the run cannot be repeated) with no warning.
    std::error_code ec;
    if (std::filesystem::equivalent(request.input, request.output, ec)) {
        throw usage_error("--output '" + request.output.string() + "': is the input file (--input '" +
                          request.input.string() + "'); give another path, the input would be replaced");
    }
    return request;
}

// The threads that ran, and the request when it was more than TBB granted.
std::string threads_text(unsigned requested, unsigned used) {
    if (requested == 0) return std::to_string(used) + " (all cores)";
    if (requested != used) return std::to_string(used) + " (" + std::to_string(requested) + " requested)";
    return std::to_string(used);
}

// One "label: value" line of the summary, values aligned for the eye and
// "label:" easy to grep for scripts.
void summary_line(std::string_view label, const std::string& value) {
    const std::string key = std::string(label) + ":";
    std::printf("%-16s %s\n", key.c_str(), value.c_str());
}

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

void print_summary(const propagate_request& request, const object_table& table, const propagator& engine,
                   const propagation_summary& summary, double wall_seconds) {
    const method_info& m = method(request.options.method);
    const double object_steps = double(table.ids.size()) * double(summary.steps);
    summary_line("input", request.input.string());
    if (!table.ignored_columns.empty()) {
        std::string names;
        for (const std::string& n : table.ignored_columns)
            names += (names.empty() ? "" : ", ") + detail::named(n);
        summary_line("ignored columns", names);
    }
    summary_line("objects", std::to_string(table.ids.size()));
    summary_line("method", std::string(m.name) + " (" + std::string(family_name(m.family)) + ", order " +
                               std::to_string(m.order) + ", " + std::to_string(m.evaluations_per_step) +
                               " force evaluations per step)");
    summary_line("bodies", bodies_name(request.options.forces));
    std::size_t rotating = 0;
    for (std::size_t i = 0; i < table.ids.size(); ++i) rotating += table.state.has_attitude(i) ? 1 : 0;
    if (table.state.has_attitude_arrays()) {
        summary_line("attitude", std::to_string(rotating) + " objects (gravity-gradient torque " +
                                     (request.options.gravity_gradient ? "on" : "off") + ")");
    }
    summary_line("epoch", request.epoch_text);
    summary_line("isa", std::string(isa_name(engine.kernel_isa())));
    summary_line("threads", threads_text(request.threads_requested, engine.thread_count()));
    summary_line("steps", std::to_string(summary.steps) + " (step " + format("%.17g", request.step) +
                              " s, duration " + format("%.17g", request.duration) + " s)");
    std::string stabilisation = stabilise_mode_name(request.options.stabilise);
    if (request.options.stabilise == stabilise_mode::automatic)
        stabilisation +=
            " (threshold " + format("%.6g", request.options.stabilise_threshold) + " of an orbit)";
    summary_line("stabilisation", stabilisation);
    const auto counts = table.state.values(component::stabilised_steps);
    std::size_t stabilised_objects = 0;
    double stabilised_steps = 0.0;
    for (const double c : counts) {
        stabilised_objects += c > 0.0;
        stabilised_steps += c;
    }
    summary_line("stabilised",
                 std::to_string(stabilised_objects) + " objects, " +
                     format("%.4g", object_steps > 0.0 ? 100.0 * stabilised_steps / object_steps : 0.0) +
                     "% of object-steps");
    summary_line("wall time", format("%.3f", wall_seconds) + " s");
    summary_line("object-steps/s", wall_seconds > 0.0 ? format("%.4g", object_steps / wall_seconds) : "-");

    std::size_t failed = 0;
    std::string examples;
    constexpr std::size_t max_examples = 10;
    for (std::size_t i = 0; i < table.ids.size(); ++i) {
        const lane_status s = table.state.status(i);
        if (s == lane_status::ok) continue;
        if (++failed <= max_examples) {
            examples += "  " + detail::abridged(table.ids[i]) + " (input line " +
                        std::to_string(table.source_lines[i]) + "): " + lane_status_name(s);
            const double event = table.state.data(component::event_time)[i];
            if (std::isfinite(event)) examples += format(" at t = %.6g s", event);
            examples += "\n";
        }
    }
    summary_line("failed objects", std::to_string(failed));
    std::fputs(examples.c_str(), stdout);
    if (failed > max_examples) std::printf("  ... and %zu more\n", failed - max_examples);
    if (failed != summary.lanes_failed) {
        // Both count lanes that left `ok`; a difference means the library's
        // bookkeeping and the statuses disagree, worth a visible note.
        std::fprintf(
            stderr,
            "swarmprop propagate: note: the propagator reported %zu failed lanes, %zu have a non-ok status\n",
            summary.lanes_failed, failed);
    }
    summary_line("output", request.output.string());
}

}  // namespace

int run_propagate(arguments args) {
    const parsed_options options = parse_options(args, propagate_options);
    if (options.help_requested()) {
        std::fputs(
            format_help(
                "swarmprop propagate --input IN.csv --output OUT.csv --method NAME --step S "
                "--duration D\n       [--bodies LIST] [--epoch ISO-8601] [--threads N] [--isa NAME]\n"
                "       [--stabilise auto|off|always] [--stabilise-threshold X] [--gravity-gradient on|off]",
                "Propagates every object of IN.csv from the epoch over D seconds in steps of S\n"
                "seconds and writes the final states to OUT.csv in input order. Objects with\n"
                "attitude columns have their orientation and angular velocity advanced with the\n"
                "orbit by the same method (SPEC section 5). Objects that fail\n"
                "(impact, non-finite state) are frozen at their last good state and written with\n"
                "their status. Exit status: 0 on success (also with failed objects), 2 for a bad\n"
                "command line or input file, 1 when writing fails; on any error OUT.csv is not\n"
                "created and an existing one is left as it was.",
                propagate_options)
                .c_str(),
            stdout);
        return exit_ok;
    }
    const propagate_request request = parse_request(options);
    // Before reading: a bad SWARMPROP_FORCE_ISA is reported without parsing a
    // large file first.
    const propagator engine(request.options);
    object_table table = read_objects_csv(request.input);
    // 1e200 m would propagate to `ok`: nonsense, refused before any step.
    check_objects_in_domain(table, request.input.string());

    const auto start = std::chrono::steady_clock::now();
    const propagation_summary summary = engine.propagate(table.state, 0.0, request.duration, request.step);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;

    write_objects_csv(request.output, table.ids, table.state);
    print_summary(request, table, engine, summary, wall.count());
    return exit_ok;
}

}  // namespace swarmprop::cli
