// `swarmprop study environment` (issue 20): the variants remove exactly one
// force each, the differences they report are physically ordered on a short
// run, and the CLI writes its table (or refuses, writing nothing).
#include <catch2/catch.hpp>

#include "scratch_files.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "study/environment_study.hpp"
#include "study/environment_tables.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/kepler.hpp"

using Catch::Matchers::Contains;
using namespace swarmprop;
using namespace swarmprop::study;

namespace {

namespace fs = std::filesystem;

environment_settings short_settings() {
    environment_settings s;
    s.full.method = method_id::rk8;
    s.full.threads = 1;
    s.full.environment.geopotential_degree = 4;
    s.full.environment.atmosphere = atmosphere_model::exponential;
    s.step = 20.0;
    s.duration = 1200.0;
    s.sample_every = 400.0;
    return s;
}

// Two circular LEO objects at 400 km: lane 0 with drag and radiation
// pressure (A/m 0.05 m^2/kg), lane 1 without either.
environment_population two_objects() {
    environment_population p;
    p.state = swarm_state(2);
    p.kinds = {"with-area", "without-area"};
    p.kind_of_lane = {0, 1};
    const double a = constants::earth_mean_radius + 400e3;
    for (std::size_t lane = 0; lane < 2; ++lane) {
        const cartesian_state s = to_cartesian({a, 0.0, 0.9, 0.3 * double(lane), 0.0, 1.0}, constants::mu_earth);
        p.state.set_lane(lane, s.r, s.v);
    }
    p.state.set_area_mass(0, 2.2 * 0.05, 1.3 * 0.05);
    p.state.set_area_mass(1, 0.0, 0.0);
    return p;
}

const difference_row& row_at(const std::vector<difference_row>& rows, const std::string& force,
                             const std::string& kind, double t) {
    for (const difference_row& r : rows)
        if (r.force == force && r.kind == kind && r.t == t) return r;
    FAIL("no row " << force << " " << kind << " " << t);
    return rows.front();
}

}  // namespace

TEST_CASE("environment study: each variant removes one force and nothing else", "[study]") {
    const environment_settings s = short_settings();
    const propagator_options geo = variant_options(s, environment_variant::no_geopotential);
    CHECK(geo.environment.geopotential_degree == 0);
    CHECK(geo.environment.atmosphere == atmosphere_model::exponential);
    CHECK((geo.forces.moon && geo.forces.sun));
    const propagator_options drag = variant_options(s, environment_variant::no_drag);
    CHECK(drag.environment.atmosphere == atmosphere_model::off);
    CHECK(drag.environment.geopotential_degree == 4);
    const propagator_options bodies = variant_options(s, environment_variant::no_third_bodies);
    CHECK_FALSE(bodies.forces.moon);
    CHECK_FALSE(bodies.forces.sun);
    CHECK(bodies.environment.atmosphere == atmosphere_model::exponential);

    const environment_population p = two_objects();
    const swarm_state no_srp = variant_state(p.state, environment_variant::no_radiation_pressure);
    CHECK(no_srp.values(area_mass_component::cr_area_mass)[0] == 0.0);
    CHECK(no_srp.values(area_mass_component::cd_area_mass)[0] == 2.2 * 0.05);
    const swarm_state same = variant_state(p.state, environment_variant::no_drag);
    CHECK(same.values(area_mass_component::cr_area_mass)[0] == 1.3 * 0.05);
}

TEST_CASE("environment study: settings without a force to remove are refused", "[study]") {
    environment_settings s = short_settings();
    s.sample_every = 410.0;
    CHECK_THROWS_WITH(validate(s), Contains("not a whole number of steps"));
    s = short_settings();
    s.sample_every = 800.0;
    CHECK_THROWS_WITH(validate(s), Contains("does not divide the duration"));
    s = short_settings();
    s.full.environment.geopotential_degree = 0;
    CHECK_THROWS_WITH(validate(s), Contains("no geopotential"));
    s = short_settings();
    s.full.environment.atmosphere = atmosphere_model::off;
    CHECK_THROWS_WITH(validate(s), Contains("no atmosphere"));
    s = short_settings();
    s.full.forces.moon = s.full.forces.sun = false;
    CHECK_THROWS_WITH(validate(s), Contains("neither Moon nor Sun"));
}

TEST_CASE("environment study: quantiles interpolate between order statistics", "[study]") {
    CHECK(quantile({4.0, 1.0, 3.0, 2.0}, 0.5) == Approx(2.5).epsilon(1e-15));
    CHECK(quantile({4.0, 1.0, 3.0, 2.0}, 0.9) == Approx(3.7).epsilon(1e-15));
    CHECK(quantile({7.0}, 0.9) == 7.0);
    CHECK(std::isnan(quantile({}, 0.5)));
}

TEST_CASE("environment study: on a short LEO run the geopotential dominates", "[study]") {
    const environment_settings s = short_settings();
    const environment_population p = two_objects();
    const environment_runs runs = run_environment_study(s, p);
    REQUIRE(runs.runs.size() == std::size_t(environment_variant_count));
    const auto rows = difference_rows(runs, p);
    // 5 variants x 2 kinds x 4 sample times (0, 400, 800, 1200 s).
    REQUIRE(rows.size() == 40);
    const double t = 1200.0;
    // J2's acceleration at 400 km is ~1e-2 m/s^2 against ~1e-6 for the rest:
    // kilometres in 20 minutes (0.5 a t^2 ~ 7 km, less the part along r).
    const double geopotential = row_at(rows, "geopotential", "with-area", t).median;
    CHECK(geopotential > 300.0);
    for (const char* force : {"drag", "srp", "third-bodies", "integrator"}) {
        CAPTURE(force);
        CHECK(row_at(rows, force, "with-area", t).median < 0.01 * geopotential);
    }
    // Drag on A/m 0.05 m^2/kg at 400 km (rho ~ 3e-12 kg/m^3): ~1e-5 m/s^2,
    // centimetres to metres in 20 minutes; more than radiation pressure
    // (~3e-7 m/s^2 in sunlight).
    CHECK(row_at(rows, "drag", "with-area", t).median > 0.01);
    // An object without area feels neither drag nor radiation pressure.
    CHECK(row_at(rows, "drag", "without-area", t).median < 1e-6);
    CHECK(row_at(rows, "srp", "without-area", t).median < 1e-6);
    // RK8 at 20 s over 20 minutes: the step error is far below the forces.
    CHECK(row_at(rows, "integrator", "with-area", t).median < 0.01 * row_at(rows, "drag", "with-area", t).median);
    // At t = 0 every run starts from the same state.
    CHECK(row_at(rows, "geopotential", "with-area", 0.0).max == 0.0);
}

namespace {

struct outcome {
    int exit_code;
    std::string err;
};

outcome run_cli(const fs::path& dir, const std::string& args) {
    const fs::path err = dir / "stderr.txt";
    const std::string line = std::string(SWARMPROP_CLI_PATH) + " study environment " + args + " > " +
                             (dir / "stdout.txt").string() + " 2> " + err.string();
    const int status = std::system(line.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, swarmprop::test::file_bytes(err)};
}

}  // namespace

TEST_CASE("study environment: a tiny run writes differences.csv and summary.md", "[study][cli]") {
    const fs::path dir = swarmprop::test::fresh_scratch_dir("test_environment_study_tmp", "tiny");
    const fs::path out = dir / "out";
    const outcome r = run_cli(dir, "--output " + out.string() +
                                     " --planes 2 --satellites-per-plane 2 --fragments 3 --geo-debris 2"
                                     " --method rk4 --step 60 --days 0.025 --sample-every 720 --geopotential 4"
                                     " --threads 1");
    REQUIRE(r.exit_code == 0);
    const auto [header, rows] = swarmprop::test::header_and_row_count(swarmprop::test::file_bytes(out / "differences.csv"));
    CHECK(header == "force,kind,t_s,objects,excluded,median_m,p90_m,max_m");
    // 5 forces x 3 kinds x 4 sample times (0, 720, 1440, 2160 s).
    CHECK(rows == 60);
    const std::string csv = swarmprop::test::file_bytes(out / "differences.csv");
    CHECK_THAT(csv, Contains("\ngeopotential,walker-shell,2160,4,0,"));
    CHECK_THAT(csv, Contains("\nsrp,geo-debris,720,2,0,"));
    CHECK_THAT(swarmprop::test::file_bytes(out / "summary.md"), Contains("| geopotential | fragments | 3 |"));
}

TEST_CASE("study environment: bad command lines are refused, nothing written", "[study][cli]") {
    const fs::path dir = swarmprop::test::fresh_scratch_dir("test_environment_study_tmp", "refusals");
    const std::string out = (dir / "out").string();
    const auto refused = [&](const std::string& args, const std::string& message) {
        const outcome r = run_cli(dir, args);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(message));
        CHECK_FALSE(fs::exists(dir / "out"));
    };
    refused("--planes 2", "missing required option --output");
    refused("--output " + out + " --geopotential 0", "--geopotential \"0\"");
    refused("--output " + out + " --atmosphere off", "--atmosphere \"off\"");
    refused("--output " + out + " --step 60 --sample-every 90", "not a whole number of steps");
    refused("--output " + out + " --planes 0 --fragments 0 --geo-debris 0", "no objects");
    refused("--output " + out + " --method nope", "--method \"nope\"");
}
