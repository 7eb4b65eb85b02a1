// `propagate --geopotential N --gravity-model FILE` and `swarmprop models`:
// bad values are refused naming the option, file and line, exit status 2,
// no output; a good run prints the force model.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "scratch_files.hpp"

using namespace swarmprop::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string objects = "id,x,y,z,vx,vy,vz\nsat-1,7000000,0,0,0,5000,5800\n";

std::vector<std::string> args_with(std::vector<std::string> extra) {
    std::vector<std::string> a = {"propagate", "--input", "in.csv", "--output", "out.csv", "--method",
                                  "rk4",       "--step",  "30",     "--duration", "600", "--threads", "1"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

}  // namespace

TEST_CASE("cli: bad --geopotential and --gravity-model are refused", "[cli][geopotential]") {
    const fs::path models = fresh_scratch_dir("geopotential_cli", "models");
    write_file_bytes(models / "bad_number.gfc",
                     "begin_of_head\nearth_gravity_constant 3.986004415E+14\nradius 6378136.3\nmax_degree 2\n"
                     "end_of_head\ngfc 2 0 -4.8e-4 0\ngfc 2 1 x.y 0\n");
    write_file_bytes(models / "no_head.gfc", "gfc 2 0 -4.8e-4 0\n");
    const std::string bad_number = (models / "bad_number.gfc").string();
    struct bad_case {
        std::string name;
        std::vector<std::string> args;
        std::vector<std::string> expect;
    };
    const std::vector<bad_case> cases = {
        {"negative", args_with({"--geopotential", "-1"}), {"--geopotential", "\"-1\""}},
        {"not an integer", args_with({"--geopotential", "2.5"}), {"--geopotential", "\"2.5\""}},
        {"not a number", args_with({"--geopotential", "many"}), {"--geopotential", "\"many\""}},
        {"above the kernels' limit", args_with({"--geopotential", "500"}), {"--geopotential", "at most 120"}},
        {"beyond the file", args_with({"--geopotential", "95"}),
         {"--geopotential 95", "EGM2008_90.gfc", "max_degree is 90"}},
        {"missing file", args_with({"--geopotential", "4", "--gravity-model", "/nonexistent/g.gfc"}),
         {"--gravity-model", "/nonexistent/g.gfc"}},
        {"malformed line", args_with({"--geopotential", "2", "--gravity-model", bad_number}),
         {"--gravity-model", bad_number + ":7", "x.y"}},
        {"no header", args_with({"--geopotential", "2", "--gravity-model", (models / "no_head.gfc").string()}),
         {"no_head.gfc", "end_of_head"}},
        {"empty path", args_with({"--geopotential", "2", "--gravity-model", ""}), {"--gravity-model ''"}},
    };
    const fs::path dir = fresh_scratch_dir("geopotential_cli", "bad");
    for (const bad_case& c : cases) {
        INFO("case: " << c.name);
        fs::remove_all(dir);
        fs::create_directories(dir);
        write_file_bytes(dir / "in.csv", objects);
        const run_result r = run_cli(dir, c.args);
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 2);
        for (const std::string& text : c.expect) CHECK_THAT(r.err, Contains(text));
        CHECK(r.out.empty());
        CHECK(!fs::exists(dir / "out.csv"));
    }
}

TEST_CASE("cli: a geopotential run names its force model and models lists the shipped one", "[cli][geopotential]") {
    const fs::path dir = fresh_scratch_dir("geopotential_cli", "good");
    write_file_bytes(dir / "in.csv", objects);
    const run_result point = run_cli(dir, args_with({}));
    CHECK(point.exit_code == 0);
    CHECK_THAT(point.out, Contains("point mass"));
    const run_result geo = run_cli(dir, args_with({"--geopotential", "8"}));
    INFO("stderr: " << geo.err);
    CHECK(geo.exit_code == 0);
    CHECK_THAT(geo.out, Contains("geopotential 8x8") && Contains("EGM2008_90.gfc"));
    const run_result listed = run_cli(dir, {"models"});
    CHECK(listed.exit_code == 0);
    CHECK_THAT(listed.out, Contains("EGM2008_90.gfc") && Contains("90") && Contains("6378136.3"));
}
