// `propagate --atmosphere / --decay-altitude / --harris-priester-exponent`,
// the area-to-mass columns through the CLI, `swarmprop models`' atmospheres
// and checkpoints of runs with an environment (issue 20): bad values are
// refused naming the option, file and line, exit status 2, no output; the
// columns are carried to the output; a snapshot records the environment.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "scratch_files.hpp"
#include "swarmprop/io.hpp"

using namespace swarmprop;
using namespace swarmprop::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string plain_objects =
    "id,x,y,z,vx,vy,vz\n"
    "sat-1,7000000,0,0,0,5000,5800\n"
    "deb-2,0,7100000,0,-7400,0,1200\n"
    "geo-3,42164000,0,0,0,3074.66,0\n";
// The same objects with area-to-mass columns (cr 0: no force that
// --atmosphere off leaves on).
const std::string drag_objects =
    "id,x,y,z,vx,vy,vz,cd_area_mass,cr_area_mass\n"
    "sat-1,7000000,0,0,0,5000,5800,0.022,0\n"
    "deb-2,0,7100000,0,-7400,0,1200,0.11,0\n"
    "geo-3,42164000,0,0,0,3074.66,0,,0\n";
const std::string srp_objects =
    "id,x,y,z,vx,vy,vz,cd_area_mass,cr_area_mass\n"
    "sat-1,7000000,0,0,0,5000,5800,0.022,0.018\n"
    "deb-2,0,7100000,0,-7400,0,1200,0.11,0.13\n"
    "geo-3,42164000,0,0,0,3074.66,0,0,7.5\n";
const std::string good_table = "h0_km,rho0_kg_m3,H_km\n0,1.225,7.249\n100,5.297e-7,5.877\n500,6.967e-13,63.822\n";

std::vector<std::string> args_with(std::vector<std::string> extra, const std::string& output = "out.csv") {
    std::vector<std::string> a = {"propagate", "--input", "in.csv", "--output", output,  "--method", "rk4",
                                  "--step",    "30",      "--duration", "600", "--threads", "1"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

struct bad_case {
    std::string name;
    std::string objects;
    std::vector<std::string> args;
    std::vector<std::string> expect;
};

void check_refused(const fs::path& dir, const bad_case& c) {
    INFO("case: " << c.name);
    fs::remove(dir / "out.csv");
    write_file_bytes(dir / "in.csv", c.objects);
    const run_result r = run_cli(dir, c.args);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    for (const std::string& text : c.expect) CHECK_THAT(r.err, Contains(text));
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(dir / "out.csv"));
}

}  // namespace

TEST_CASE("cli: bad --atmosphere, --decay-altitude and area-to-mass values are refused", "[environment_cli]") {
    const fs::path dir = fresh_scratch_dir("environment_cli", "bad");
    write_file_bytes(dir / "negative_h.csv", "h0_km,rho0_kg_m3,H_km\n0,1.225,7.249\n100,5.297e-7,-5.877\n");
    write_file_bytes(dir / "descending.csv", "h0_km,rho0_kg_m3,H_km\n100,5.297e-7,5.877\n0,1.225,7.249\n");
    write_file_bytes(dir / "header.csv", "h_km,rho,H\n0,1.225,7.249\n");
    const std::vector<bad_case> cases = {
        {"table with negative H", plain_objects, args_with({"--atmosphere", "negative_h.csv"}),
         {"negative_h.csv:3", "H_km"}},
        {"table not ascending", plain_objects, args_with({"--atmosphere", "descending.csv"}), {"descending.csv:3"}},
        {"table header", plain_objects, args_with({"--atmosphere", "header.csv"}),
         {"header.csv:1", "h0_km,rho0_kg_m3,H_km"}},
        {"unknown model", plain_objects, args_with({"--atmosphere", "jacchia"}),
         {"--atmosphere \"jacchia\"", "exponential", "harris-priester"}},
        {"empty model", plain_objects, args_with({"--atmosphere", ""}), {"--atmosphere ''"}},
        {"negative decay altitude", plain_objects, args_with({"--decay-altitude", "-1"}),
         {"--decay-altitude \"-1\"", "negative"}},
        {"non-finite decay altitude", plain_objects, args_with({"--decay-altitude", "inf"}),
         {"--decay-altitude \"inf\"", "finite"}},
        {"decay altitude not a number", plain_objects, args_with({"--decay-altitude", "100km"}),
         {"--decay-altitude \"100km\"", "not a number"}},
        {"exponent beyond 6", plain_objects, args_with({"--harris-priester-exponent", "8"}),
         {"--harris-priester-exponent \"8\"", "2, 4 or 6"}},
        {"negative cd_area_mass", "id,x,y,z,vx,vy,vz,cd_area_mass\nsat-1,7000000,0,0,0,5000,5800,0.02\n"
                                  "deb-2,0,7100000,0,-7400,0,1200,-0.5\n",
         args_with({}), {"in.csv:3", "'deb-2'", "column 'cd_area_mass'", "-0.5"}},
        {"unparsable cr_area_mass", "id,x,y,z,vx,vy,vz,cr_area_mass\nsat-1,7000000,0,0,0,5000,5800,1.2x\n",
         args_with({}), {"in.csv:2", "column 'cr_area_mass'", "\"1.2x\""}},
    };
    for (const bad_case& c : cases) check_refused(dir, c);
}

TEST_CASE("cli: area-to-mass columns are carried; with --atmosphere off the orbit is unchanged", "[environment_cli]") {
    const fs::path dir = fresh_scratch_dir("environment_cli", "carried");
    write_file_bytes(dir / "in.csv", plain_objects);
    const run_result plain = run_cli(dir, args_with({"--atmosphere", "off"}, "plain.csv"));
    INFO("plain: " << plain.err);
    REQUIRE(plain.exit_code == 0);
    CHECK(plain.out.find("area-to-mass:") == std::string::npos);
    write_file_bytes(dir / "in.csv", drag_objects);
    const run_result drag = run_cli(dir, args_with({"--atmosphere", "off"}, "drag.csv"));
    INFO("drag: " << drag.err);
    REQUIRE(drag.exit_code == 0);
    CHECK_THAT(drag.out, Contains("atmosphere:      off") && Contains("decay altitude:  none (no atmosphere)") &&
                             Contains("area-to-mass:    2 objects with drag, 0 with SRP"));

    const object_table a = read_objects_csv(dir / "plain.csv");
    const object_table b = read_objects_csv(dir / "drag.csv");
    REQUIRE(b.state.has_area_mass_arrays());
    REQUIRE(a.ids == b.ids);
    for (std::size_t i = 0; i < a.ids.size(); ++i) {
        for (const component c : {component::x, component::y, component::z, component::vx, component::vy, component::vz}) {
            INFO("object " << a.ids[i] << ", component " << int(c));
            CHECK(std::memcmp(a.state.data(c) + i, b.state.data(c) + i, sizeof(double)) == 0);
        }
    }
    const object_table input = parse_objects_csv(drag_objects, "in.csv");
    for (std::size_t i = 0; i < a.ids.size(); ++i) {
        CHECK(b.state.data(area_mass_component::cd_area_mass)[i] ==
              input.state.data(area_mass_component::cd_area_mass)[i]);
        CHECK(b.state.data(area_mass_component::cr_area_mass)[i] == 0.0);
    }

    write_file_bytes(dir / "in.csv", srp_objects);
    const run_result srp = run_cli(dir, args_with({}, "srp.csv"));
    INFO("srp: " << srp.err);
    REQUIRE(srp.exit_code == 0);
    CHECK_THAT(srp.out, Contains("area-to-mass:    2 objects with drag, 3 with SRP"));
    const object_table c = read_objects_csv(dir / "srp.csv");
    REQUIRE(c.state.has_area_mass_arrays());
    CHECK(c.state.data(area_mass_component::cr_area_mass)[2] == 7.5);
    CHECK(c.state.data(area_mass_component::cd_area_mass)[1] == 0.11);
}

TEST_CASE("cli: the atmospheres are named in the summary and listed by models", "[environment_cli]") {
    const fs::path dir = fresh_scratch_dir("environment_cli", "named");
    write_file_bytes(dir / "in.csv", plain_objects);
    write_file_bytes(dir / "table.csv", good_table);
    const run_result table = run_cli(dir, args_with({"--atmosphere", "table.csv", "--decay-altitude", "120000"}));
    INFO(table.err);
    REQUIRE(table.exit_code == 0);
    CHECK_THAT(table.out, Contains("atmosphere:      table table.csv") && Contains("decay altitude:  120000 m"));
    const run_result hp = run_cli(dir, args_with({"--atmosphere", "harris-priester", "--harris-priester-exponent", "2"}));
    INFO(hp.err);
    REQUIRE(hp.exit_code == 0);
    CHECK_THAT(hp.out, Contains("harris-priester (Montenbruck & Gill 2000, Table 3.8, n = 2)"));
    const run_result ex = run_cli(dir, args_with({"--atmosphere", "exponential"}));
    REQUIRE(ex.exit_code == 0);
    CHECK_THAT(ex.out, Contains("exponential (Vallado 2013, Table 8-4)"));

    const run_result listed = run_cli(dir, {"models"});
    REQUIRE(listed.exit_code == 0);
    CHECK_THAT(listed.out, Contains("EGM2008_90.gfc") && Contains("exponential") && Contains("Vallado (2013)") &&
                               Contains("harris-priester") && Contains("Montenbruck & Gill (2000)") &&
                               Contains("h0_km,rho0_kg_m3,H_km"));
}

TEST_CASE("cli: a snapshot carries area-to-mass and the environment; a resume must keep them", "[environment_cli]") {
    const fs::path dir = fresh_scratch_dir("environment_cli", "checkpoint");
    write_file_bytes(dir / "in.csv", srp_objects);
    write_file_bytes(dir / "table.csv", good_table);
    const std::vector<std::string> env = {"--geopotential", "4", "--atmosphere", "table.csv", "--decay-altitude", "90000"};
    std::vector<std::string> args = args_with(env, "full.csv");
    for (const char* a : {"--checkpoint", "ck.bin", "--checkpoint-every", "250"}) args.emplace_back(a);
    const run_result full = run_cli(dir, args);
    INFO(full.err);
    REQUIRE(full.exit_code == 0);
    REQUIRE(fs::exists(dir / "ck.bin"));
    const std::string expected = file_bytes(dir / "full.csv");
    CHECK_THAT(expected, Contains("cd_area_mass,cr_area_mass"));

    const std::vector<std::string> resume = {"propagate", "--resume", "ck.bin", "--output", "out.csv"};
    const run_result resumed = run_cli(dir, resume);
    INFO(resumed.err);
    REQUIRE(resumed.exit_code == 0);
    CHECK_THAT(resumed.out, Contains("geopotential 4x4") && Contains("atmosphere:      table table.csv") &&
                                Contains("decay altitude:  90000 m") &&
                                Contains("area-to-mass:    2 objects with drag, 3 with SRP"));
    CHECK(file_bytes(dir / "out.csv") == expected);

    const auto refused = [&](std::vector<std::string> extra, const std::vector<std::string>& expect) {
        fs::remove(dir / "out.csv");
        std::vector<std::string> a = resume;
        a.insert(a.end(), extra.begin(), extra.end());
        const run_result r = run_cli(dir, a);
        INFO(r.err);
        CHECK(r.exit_code == 2);
        for (const std::string& e : expect) CHECK_THAT(r.err, Contains(e));
        CHECK_FALSE(fs::exists(dir / "out.csv"));
    };
    refused({"--geopotential", "8"}, {"--geopotential 8", "was made with --geopotential 4"});
    refused({"--atmosphere", "exponential"}, {"--atmosphere exponential", "was made with --atmosphere table.csv"});
    refused({"--decay-altitude", "100000"}, {"--decay-altitude 100000", "was made with --decay-altitude 90000"});
    // The same options succeed.
    const run_result same = run_cli(dir, [&] {
        std::vector<std::string> a = resume;
        a.insert(a.end(), env.begin(), env.end());
        return a;
    }());
    INFO(same.err);
    CHECK(same.exit_code == 0);
    // The table changed since the run began: refused, naming it.
    write_file_bytes(dir / "table.csv", good_table + "900,5.245e-15,181.05\n");
    refused({}, {"snapshot 'ck.bin'", "atmosphere table 'table.csv'", "not the file the run began with"});
}
