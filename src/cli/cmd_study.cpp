// `swarmprop study technote`: reproduces the accuracy study of the technote's
// Section 6 (SPEC section 7, Figures 1 and 2) on a population of orbits and
// writes accuracy.csv, population.csv and summary.md into a directory.
//
// Every option is checked, and the output directory too, before the run (which
// takes minutes); the files are written only at the end (see study_output.hpp).
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_error.hpp"
#include "cli/commands.hpp"
#include "cli/ephemeris_span.hpp"
#include "cli/options.hpp"
#include "cli/values.hpp"
#include "study/study_claims.hpp"
#include "study/study_output.hpp"
#include "study/study_run.hpp"
#include "study/study_tables.hpp"
#include "swarmprop/force_model.hpp"

namespace swarmprop::cli {

namespace {

constexpr option_spec study_options[] = {
    {"output", "DIR", "directory for accuracy.csv, population.csv, summary.md (created if missing)", true},
    {"population", "N", "orbits propagated at once, lane 0 the technote orbit (default 1024)"},
    {"steps", "LIST", "comma-separated step lengths in s (default: 26 steps from 2 to 1000 s)"},
    {"methods", "LIST", "comma-separated method names (default: all 16)"},
    {"days", "D", "duration in days, > 0 (default 10, the technote's)"},
    {"epoch", "ISO-8601", "TT epoch of the initial states (default J2000.0)"},
    {"threads", "N", "configurations run at once, one thread each (default: all cores)"},
};

// Divisors of 864,000 s (10 days), roughly log-spaced (ratio ~1.3): every run
// ends on the 10-day mark with whole steps.
const std::vector<double> default_steps = {2,   3,   4,   6,   8,   10,  12,  15,  20,  25,  30,  40,  50,
                                           60,  80,  100, 120, 150, 200, 250, 300, 400, 500, 600, 800, 1000};

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = text.find(',', begin);
        std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        const auto first = item.find_first_not_of(' ');
        const auto last = item.find_last_not_of(' ');
        items.push_back(first == std::string::npos ? "" : item.substr(first, last - first + 1));
        if (comma == std::string::npos) return items;
        begin = comma + 1;
    }
}

// The default duration as --days would give it, for messages.
std::string default_days_text() {
    char text[48];
    std::snprintf(text, sizeof text, "%g (the default)", study::study_settings{}.duration / 86400.0);
    return text;
}

study::study_settings parse_settings(const parsed_options& options) {
    study::study_settings s;
    if (const auto v = options.value("methods")) {
        for (const std::string& name : split_list(*v)) {
            const auto m = parse_method(name);
            if (!m) throw usage_error("--methods \"" + *v + "\": unknown method \"" + name + "\"; `swarmprop methods` lists them");
            s.methods.push_back(*m);
        }
    } else {
        for (const method_info& m : method_registry()) s.methods.push_back(m.id);
    }
    if (const auto v = options.value("steps")) {
        for (const std::string& item : split_list(*v)) s.steps.push_back(positive_number(item, "steps"));
    } else {
        s.steps = default_steps;
    }
    if (const auto v = options.value("population")) s.lanes = positive_integer(*v, "population");
    if (const auto v = options.value("days")) s.duration = positive_number(*v, "days") * 86400.0;
    if (const auto v = options.value("epoch")) set_epoch_iso(s.forces, *v);
    if (const auto v = options.value("threads")) s.threads = positive_integer(*v, "threads");
    check_ephemeris_span(s.forces, s.duration, options.value("epoch"),
                         options.value("days").value_or(default_days_text()), "--days", false);
    // The library's messages name the setting; the CLI adds which option it came from.
    try {
        study::validate(s);
    } catch (const input_error& e) {
        throw usage_error(std::string(e.what()) + " (from --methods/--steps/--days)");
    }
    return s;
}

}  // namespace

int run_study(arguments args) {
    constexpr const char* synopsis =
        "swarmprop study technote --output DIR [--population N] [--steps LIST] [--methods LIST]\n"
        "       [--days D] [--epoch ISO-8601] [--threads N]\n"
        "swarmprop study environment --output DIR [OPTIONS]   (swarmprop study environment --help)";
    if (args.empty()) throw usage_error("missing the study's name (valid: technote, environment)");
    if (args.front() == "-h" || args.front() == "--help") {
        std::fputs(format_help(synopsis,
                               "Studies: technote - the accuracy study of the technote's Section 6 (Figures 1, 2):\n"
                               "the test orbit (a = 6588.12 km, perigee 210.70 km, apogee 223.52 km above\n"
                               "6371.01 km) and a population of such orbits with spread inclination, node and\n"
                               "phase, propagated under Earth, Moon and Sun for every method and step; the\n"
                               "osculating elements are sampled at every step. Writes DIR/accuracy.csv (the\n"
                               "technote orbit), DIR/population.csv (the spread over the population) and\n"
                               "DIR/summary.md (the claims of SPEC section 7 with their numbers); plot with\n"
                               "/usr/bin/python3 scripts/plot_technote_study.py DIR. See docs/technote_study.md.\n"
                               "environment - what each force of the near-Earth environment does to a Walker\n"
                               "shell, breakup fragments and GEO debris in one day; see docs/environment_study.md.",
                               study_options)
                       .c_str(),
                   stdout);
        return exit_ok;
    }
    if (args.front() == "environment") return run_study_environment(args.subspan(1));
    if (args.front() != "technote")
        throw usage_error("unknown study '" + std::string(args.front()) + "' (valid: technote, environment)");
    const parsed_options options = parse_options(args.subspan(1), study_options);
    if (options.help_requested()) {
        const std::string_view help[] = {"--help"};
        return run_study(help);
    }
    const study::study_settings settings = parse_settings(options);
    const std::filesystem::path dir = *options.value("output");
    try {
        study::check_output_directory(dir);
    } catch (const input_error& e) {
        throw usage_error("--output: " + std::string(e.what()));
    }

    const study::study_runs runs =
        study::run_study(settings, [](const study::run_result& r, std::size_t done, std::size_t total) {
            std::fprintf(stderr, "[%zu/%zu] %s step %g s: %.2f s\n", done, total,
                         std::string(method(r.method).name).c_str(), r.step, r.total_seconds);
        });
    const std::vector<study::run_summary> summaries = study::summarise_all(runs);
    study::write_output_files(dir, {{"accuracy.csv", study::accuracy_csv(runs, summaries)},
                                    {"population.csv", study::population_csv(runs, summaries)},
                                    {"summary.md", study::summary_markdown(settings, runs, summaries)}});
    std::printf("study technote: %zu runs of %zu orbits over %g days in %.1f s (%u at once); wrote %s\n",
                runs.runs.size(), settings.lanes, settings.duration / 86400.0, runs.wall_seconds, runs.threads,
                (dir / "accuracy.csv").string().c_str());
    return exit_ok;
}

}  // namespace swarmprop::cli
