// `swarmprop study environment`: what each force of SPEC section 8 does to a
// Walker shell, a breakup's fragments and high area-to-mass GEO debris in one
// day (issue 20; study/environment_study.hpp). Every option and the output
// directory are checked before the run; the files are written at the end,
// all or none (study_output.hpp).
#include <cstdio>
#include <string>

#include "cli/cli_error.hpp"
#include "cli/commands.hpp"
#include "cli/environment_population.hpp"
#include "cli/ephemeris_span.hpp"
#include "cli/options.hpp"
#include "cli/values.hpp"
#include "study/environment_study.hpp"
#include "study/environment_tables.hpp"
#include "study/study_output.hpp"
#include "swarmprop/atmosphere.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::cli {

namespace {

constexpr option_spec environment_options[] = {
    {"output", "DIR", "directory for differences.csv and summary.md (created if missing)", true},
    {"planes", "N", "planes of the Walker shell, 0 = none (default 12)"},
    {"satellites-per-plane", "N", "satellites per plane (default 12)"},
    {"fragments", "N", "fragments of the 800 km breakup, 0 = none (default 500)"},
    {"geo-debris", "N", "high area-to-mass GEO debris objects, 0 = none (default 48)"},
    {"seed", "N", "seed of the fragments' and GEO debris' draws (default 20240601, the default scenario's)"},
    {"method", "NAME", "integration method (default rk8)"},
    {"step", "S", "step in s (default 30; the integrator row uses half of it)"},
    {"days", "D", "duration in days (default 1)"},
    {"sample-every", "S", "sample interval in s, a whole number of steps dividing the duration (default 900)"},
    {"geopotential", "N", "degree and order of the full model's geopotential, >= 2 (default 8)"},
    {"atmosphere", "MODEL", "exponential or harris-priester (default exponential)"},
    {"epoch", "ISO-8601", "TT epoch of the initial states (default J2000.0)"},
    {"threads", "N", "worker threads of each run (default: all cores)"},
};

int count_option(const parsed_options& options, const char* name, int fallback) {
    const auto v = options.value(name);
    if (!v) return fallback;
    const std::uint64_t n = unsigned_integer(*v, name);
    if (n > 1000000) throw usage_error("--" + std::string(name) + " \"" + *v + "\": at most 1000000");
    return int(n);
}

}  // namespace

int run_study_environment(arguments args) {
    constexpr const char* synopsis =
        "swarmprop study environment --output DIR [--planes N] [--satellites-per-plane N] [--fragments N]\n"
        "       [--geo-debris N] [--seed N] [--method NAME] [--step S] [--days D] [--sample-every S]\n"
        "       [--geopotential N] [--atmosphere MODEL] [--epoch ISO-8601] [--threads N]";
    const parsed_options options = parse_options(args, environment_options);
    if (options.help_requested()) {
        std::fputs(format_help(synopsis,
                               "The effect of each force of the near-Earth environment (SPEC section 8) in one day:\n"
                               "a Walker shell (53 deg, 550 km), the fragments of an 800 km sun-synchronous breakup\n"
                               "(the default scenario's, A/m 0.015 and 0.02..0.1 m^2/kg) and high-A/m GEO debris\n"
                               "(1..10 m^2/kg) are propagated with the full model (geopotential, drag, solar\n"
                               "radiation pressure, Moon and Sun), then with each force removed in turn, then with\n"
                               "the full model at half the step (the integrator's error). Writes DIR/differences.csv\n"
                               "(position difference to the full model: median, 90th percentile and max per force,\n"
                               "object kind and sample time) and DIR/summary.md; plot with /usr/bin/python3\n"
                               "scripts/plot_environment_study.py DIR. See docs/environment_study.md.",
                               environment_options)
                       .c_str(),
                   stdout);
        return exit_ok;
    }

    environment_population_parameters pp;
    pp.planes = count_option(options, "planes", pp.planes);
    pp.satellites_per_plane = count_option(options, "satellites-per-plane", pp.satellites_per_plane);
    pp.fragments = count_option(options, "fragments", pp.fragments);
    pp.geo_debris = count_option(options, "geo-debris", pp.geo_debris);
    if (const auto v = options.value("seed")) pp.seed = unsigned_integer(*v, "seed");

    study::environment_settings s;
    s.full.method = method_id::rk8;
    s.full.environment.geopotential_degree = 8;
    s.full.environment.atmosphere = atmosphere_model::exponential;
    if (const auto v = options.value("method")) {
        const auto m = parse_method(*v);
        if (!m) throw usage_error("--method \"" + *v + "\": unknown method; `swarmprop methods` lists them");
        s.full.method = *m;
    }
    if (const auto v = options.value("step")) s.step = positive_number(*v, "step");
    if (const auto v = options.value("days")) s.duration = positive_number(*v, "days") * 86400.0;
    if (const auto v = options.value("sample-every")) s.sample_every = positive_number(*v, "sample-every");
    if (const auto v = options.value("geopotential")) {
        const std::uint64_t n = unsigned_integer(*v, "geopotential");
        if (n < 2 || n > std::uint64_t(max_geopotential_degree))
            throw usage_error("--geopotential \"" + *v + "\": must be 2.." + std::to_string(max_geopotential_degree) +
                              " (the study removes it)");
        s.full.environment.geopotential_degree = int(n);
    }
    if (const auto v = options.value("atmosphere")) {
        const auto model = parse_atmosphere_model(*v);
        if (!model || *model == atmosphere_model::off || *model == atmosphere_model::table)
            throw usage_error("--atmosphere \"" + *v + "\": expected exponential or harris-priester");
        s.full.environment.atmosphere = *model;
    }
    if (const auto v = options.value("epoch")) set_epoch_iso(s.full.forces, *v);
    if (const auto v = options.value("threads")) s.full.threads = positive_integer(*v, "threads");
    check_ephemeris_span(s.full.forces, s.duration, options.value("epoch"), options.value("days").value_or("1"),
                         "--days", false);
    try {
        study::validate(s);
    } catch (const input_error& e) {
        throw usage_error(std::string(e.what()) + " (from --step/--days/--sample-every)");
    }
    if (s.duration / s.step > 1e7) throw usage_error("--days/--step: more than 10^7 steps");

    study::environment_population population;
    try {
        population = environment_population(pp);
    } catch (const input_error& e) {
        throw usage_error(std::string(e.what()) + " (from --planes/--satellites-per-plane/--fragments/--geo-debris)");
    }
    const std::filesystem::path dir = *options.value("output");
    try {
        study::check_output_directory(dir);
    } catch (const input_error& e) {
        throw usage_error("--output: " + std::string(e.what()));
    }

    const study::environment_runs runs =
        study::run_environment_study(s, population, [](const study::environment_run& r) {
            std::fprintf(stderr, "%s: %.1f s\n", study::environment_variant_name(r.variant), r.seconds);
        });
    const auto rows = study::difference_rows(runs, population);
    study::write_output_files(dir, {{"differences.csv", study::difference_csv(rows)},
                                    {"summary.md", study::environment_summary(s, population, runs, rows)}});
    std::printf("study environment: %zu objects, %d runs over %g days; wrote %s\n", population.state.size(),
                study::environment_variant_count, s.duration / 86400.0, (dir / "differences.csv").string().c_str());
    return exit_ok;
}

}  // namespace swarmprop::cli
