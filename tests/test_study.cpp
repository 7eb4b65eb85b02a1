// The technote study's pieces (src/study/): osculating elements, the running
// statistics over time and over lanes, the step criteria, a tiny complete
// study (thread count must not matter) and its all-or-nothing output.
#include <catch2/catch.hpp>

#include "scratch_files.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "study/osculating_statistics.hpp"
#include "study/population_statistics.hpp"
#include "study/study_claims.hpp"
#include "study/study_output.hpp"
#include "study/study_run.hpp"
#include "study/study_tables.hpp"
#include "study/technote_orbit.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/kepler.hpp"

using namespace swarmprop;
using namespace swarmprop::study;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::fresh_scratch_dir("test_study_tmp", name); }
std::string read_text(const fs::path& p) { return test::file_bytes(p); }

cartesian_state state_of(double a, double e, double nu) {
    return to_cartesian({a, e, 0.9, 0.3, 1.1, nu}, constants::mu_earth);
}

// A tiny study: 9 lanes (one SIMD pad group plus one), 6 hours, two methods.
study_settings tiny_settings() {
    study_settings s;
    s.methods = {method_id::rk4, method_id::sy4};
    s.steps = {300.0, 60.0};
    s.lanes = 9;
    s.duration = 6.0 * 3600.0;
    s.threads = 1;
    return s;
}

}  // namespace

TEST_CASE("osculating elements of a Keplerian state", "[study]") {
    const double a = 7000e3, e = 0.01;
    for (double nu : {0.0, 1.0, 2.5, 4.0}) {
        const cartesian_state c = state_of(a, e, nu);
        const osculating_values o = osculating(c.r.x(), c.r.y(), c.r.z(), c.v.x(), c.v.y(), c.v.z());
        CHECK(o.elliptic);
        CHECK(o.value[0] == Approx(a).epsilon(1e-13));
        CHECK(o.value[1] == Approx(a * (1 - e)).epsilon(1e-13));
        CHECK(o.value[2] == Approx(a * (1 + e)).epsilon(1e-13));
    }
    // Escape speed and beyond: no ellipse, and NaN is not one either.
    const double r = 7000e3, v = std::sqrt(2.0 * constants::mu_earth / r) * 1.01;
    CHECK_FALSE(osculating(r, 0, 0, 0, v, 0).elliptic);
    CHECK_FALSE(osculating(std::nan(""), 0, 0, 0, 7000, 0).elliptic);
}

TEST_CASE("the technote orbit is the technote's", "[study]") {
    const swarm_state pop = technote_population(5);
    const kepler_elements el = to_elements({pop.position(0), pop.velocity(0)}, constants::mu_earth);
    CHECK(el.a == Approx(6588.12e3).epsilon(1e-12));
    CHECK(el.a * (1 - el.e) - 6371.01e3 == Approx(210.70e3).epsilon(1e-9));
    CHECK(el.a * (1 + el.e) - 6371.01e3 == Approx(223.52e3).epsilon(1e-9));
    CHECK(el.i == Approx(51.6 * std::numbers::pi / 180));
    // The others share size and shape but not the orientation.
    for (std::size_t k = 1; k < 5; ++k) {
        const kepler_elements o = to_elements({pop.position(k), pop.velocity(k)}, constants::mu_earth);
        CHECK(o.a == Approx(el.a).epsilon(1e-12));
        CHECK(o.e == Approx(el.e).epsilon(1e-9));
        CHECK(std::abs(o.i - el.i) + std::abs(o.raan - el.raan) > 1e-3);
    }
    CHECK_THROWS_AS(technote_population(0), input_error);
}

TEST_CASE("running statistics equal the two-pass mean and deviation", "[study]") {
    // Lane 0 walks through semi-major axes a_k at perigee; lane 1 stays put.
    const std::vector<double> sma = {6600e3, 6600.004e3, 6599.998e3, 6600.0031e3, 6600.0007e3, 6599.9991e3};
    osculating_statistics stats(2);
    swarm_state s(2);
    const cartesian_state fixed = state_of(7000e3, 0.001, 0.5);
    std::vector<double> perigee;
    for (double a : sma) {
        const cartesian_state c = state_of(a, 0.002, 0.0);
        s.set_lane(0, c.r, c.v);
        s.set_lane(1, fixed.r, fixed.v);
        stats.add(s);
        perigee.push_back(osculating(c.r.x(), c.r.y(), c.r.z(), c.v.x(), c.v.y(), c.v.z()).value[1]);
    }
    const spread exact = spread_of(sma);
    CHECK(stats.samples() == sma.size());
    CHECK(stats.mean(element::sma, 0) == Approx(exact.mean).epsilon(1e-13));
    // Metre-level deviations of a 6.6e6 m value: the shifted update keeps them to ~1e-9 relative.
    CHECK(stats.stddev(element::sma, 0) == Approx(exact.stddev).epsilon(1e-6));
    CHECK(stats.stddev(element::perigee, 0) == Approx(spread_of(perigee).stddev).epsilon(1e-6));
    CHECK(stats.stddev(element::sma, 1) < 1e-8);
    CHECK(stats.always_elliptic(0));
    swarm_state wrong(3);
    CHECK_THROWS_AS(stats.add(wrong), input_error);
}

TEST_CASE("spread over lanes", "[study]") {
    const spread s = spread_of({4.0, 1.0, 3.0, 2.0});
    CHECK(s.mean == 2.5);
    CHECK(s.stddev == Approx(std::sqrt(1.25)));
    CHECK(s.median == 2.5);
    CHECK(s.max == 4.0);
    CHECK(spread_of({5.0, 1.0, 3.0}).median == 3.0);
    CHECK(std::isnan(spread_of({}).mean));
}

TEST_CASE("the largest step keeping a criterion stops at the first failure", "[study]") {
    std::vector<run_result> runs(4);
    std::vector<run_summary> summaries(4);
    const double steps[] = {40, 10, 20, 30};  // deliberately unsorted
    const double stds[] = {0.5, 0.1, 0.2, 2.0};
    study_runs all;
    for (int k = 0; k < 4; ++k) {
        runs[k].method = method_id::rk4;
        runs[k].step = steps[k];
        summaries[k].single_std[0] = stds[k];
    }
    all.runs = runs;
    const method_series s = series_of(method_id::rk4, all, summaries);
    REQUIRE(s.runs.size() == 4);
    CHECK(s.runs.front()->step == 10);
    const auto below = [](double limit) { return [limit](const run_summary& r) { return r.single_std[0] < limit; }; };
    // 40 s would pass 1.0 again, but 30 s failed first.
    CHECK(largest_step_keeping(s, below(1.0)) == 20.0);
    CHECK(largest_step_keeping(s, below(3.0)) == 40.0);
    CHECK_FALSE(largest_step_keeping(s, below(0.05)).has_value());
}

TEST_CASE("a tiny study: degradation with the step, thread count irrelevant", "[study]") {
    study_settings settings = tiny_settings();
    const study_runs one = run_study(settings);
    settings.threads = 2;
    const study_runs two = run_study(settings);
    REQUIRE(one.runs.size() == 4);
    // Method-major in settings order; the reference (rk8, 10 s) was run separately.
    CHECK(one.runs[0].method == method_id::rk4);
    CHECK(one.runs[0].step == 300.0);
    CHECK(one.reference.method == method_id::rk8);
    CHECK(one.reference.step == 10.0);
    for (std::size_t k = 0; k < one.runs.size(); ++k) {
        CHECK(one.runs[k].propagate_cpu_seconds > 0.0);
        CHECK(one.runs[k].mean[0] == two.runs[k].mean[0]);
        CHECK(one.runs[k].stddev[1] == two.runs[k].stddev[1]);
        CHECK(one.runs[k].final_x == two.runs[k].final_x);
    }
    const std::vector<run_summary> s = summarise_all(one);
    // rk4 at 60 s stays close to the reference; at 300 s (18 steps per orbit) it does not.
    const run_summary& rk4_300 = s[0];
    const run_summary& rk4_60 = s[1];
    CHECK(rk4_60.lanes_lost == 0);
    CHECK(std::abs(rk4_60.single_sma_drift) < 0.1e3);
    CHECK(rk4_300.std_over_lanes[0].mean > 10.0 * rk4_60.std_over_lanes[0].mean);
    CHECK(rk4_300.position_error.median > 10.0 * rk4_60.position_error.median);
    // The technote orbit's mean altitude is ~217 km.
    CHECK((rk4_60.single_mean[0] - technote_earth_radius) / 1e3 == Approx(217.11).margin(0.05));

    const std::string csv = accuracy_csv(one, s);
    CHECK(csv.rfind(test::technote_accuracy_header + "\nrk4,300,", 0) == 0);
    CHECK_THAT(csv, Contains("\nsy4,60,"));
    CHECK_THAT(summary_markdown(settings, one, s), Contains("## sy4 against rk4"));
}

TEST_CASE("the reference run is reused from the sweep when it is in it", "[study]") {
    study_settings settings = tiny_settings();
    settings.methods = {method_id::rk8};
    settings.steps = {10.0};
    settings.lanes = 2;
    settings.duration = 3600.0;
    const study_runs r = run_study(settings);
    REQUIRE(r.runs.size() == 1);
    CHECK(r.reference.final_x == r.runs[0].final_x);
    const run_summary s = summarise(r.runs[0], r.reference);
    CHECK(s.single_sma_drift == 0.0);
    CHECK(s.position_error.max == 0.0);
}

TEST_CASE("study settings are validated before any run", "[study]") {
    const auto bad = [](auto change) {
        study_settings s = tiny_settings();
        change(s);
        return s;
    };
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.steps = {60, 0}; })), Contains("finite and > 0"));
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.steps = {60, 60}; })), Contains("listed twice"));
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.steps = {1e6}; })), Contains("longer than"));
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.methods = {}; })), Contains("empty"));
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.methods = {method_id::q, method_id::q}; })),
                      Contains("q is listed twice"));
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.lanes = 0; })), Contains("at least one lane"));
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.lanes = 2000000; })), Contains("at most 1048576"));
    CHECK_THROWS_WITH(validate(bad([](study_settings& s) { s.duration = -1; })), Contains("duration"));
    CHECK_NOTHROW(validate(tiny_settings()));
}

TEST_CASE("study output: all files or none", "[study]") {
    const fs::path dir = scratch("output") / "new";
    write_output_files(dir, {{"a.csv", "one\n"}, {"b.md", "two\n"}});
    CHECK(read_text(dir / "a.csv") == "one\n");
    CHECK(read_text(dir / "b.md") == "two\n");
    // A bad name anywhere in the list: nothing is replaced.
    CHECK_THROWS_AS(write_output_files(dir, {{"a.csv", "changed\n"}, {"../b.md", "x"}}), input_error);
    CHECK(read_text(dir / "a.csv") == "one\n");
    // No temporaries left behind.
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
    CHECK(files == 2);
    // A regular file where the directory should be.
    const fs::path file = scratch("output_file") / "plain";
    std::ofstream(file) << "keep";
    CHECK_THROWS_WITH(check_output_directory(file), Contains("is not a directory"));
    CHECK_THROWS_WITH(check_output_directory(scratch("missing") / "a" / "b"), Contains("is not a directory"));
    CHECK(read_text(file) == "keep");
}

TEST_CASE("the committed study results are complete and the page shows them", "[study]") {
    const fs::path docs = fs::path(SWARMPROP_SOURCE_DIR) / "docs";
    const auto [header, rows] = test::header_and_row_count(read_text(docs / "technote_study" / "accuracy.csv"));
    CHECK(header == test::technote_accuracy_header);
    CHECK(rows == method_count * 26);
    // Every image and file the page links to exists.
    const std::string page = read_text(docs / "technote_study.md");
    std::size_t links = 0;
    for (std::size_t at = page.find("](technote_study/"); at != std::string::npos;
         at = page.find("](technote_study/", at + 1)) {
        const std::size_t begin = at + 2, end = page.find(')', begin);
        CHECK(fs::exists(docs / page.substr(begin, end - begin)));
        ++links;
    }
    CHECK(links >= 7);  // three data files, four plots
}
