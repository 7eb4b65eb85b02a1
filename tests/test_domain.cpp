// The domain the model serves (README, "Domain"; max_distance, max_speed):
// check_objects_in_domain (the CLI's rule for its input) and check_in_domain
// (the same for a state) refuse what lies beyond it, naming where, and accept
// everything up to the bounds, the shipped scenario included.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "population.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/io.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

std::string domain_error(const std::string& rows) {
    const object_table table = parse_objects_csv("id,x,y,z,vx,vy,vz\n" + rows, "objects.csv");
    try {
        check_objects_in_domain(table, "objects.csv");
    } catch (const input_error& e) {
        return e.what();
    }
    return "<accepted>";
}

}  // namespace

TEST_CASE("domain: objects beyond it are refused with file, line, id and columns", "[domain]") {
    CHECK(domain_error("a,7000000,0,0,0,7546,0\nfar,1e200,0,0,0,7546,0\n") ==
          "objects.csv:3: object 'far': columns x,y,z: |r| = 1e+200 m is beyond the model's domain, "
          "|r| <= 3e9 m (twice the Earth's Hill radius)");
    CHECK(domain_error("fast,7000000,0,0,0,1e150,0\n") ==
          "objects.csv:2: object 'fast': columns vx,vy,vz: |v| = 1e+150 m/s is beyond the model's domain, "
          "|v| <= 1e5 m/s");
    // Just beyond: the value printed is not the bound itself.
    CHECK_THAT(domain_error("edge,0,0,3000000000.0000005,0,100,0\n"), Contains("|r| = 3000000000.0000005 m"));
    CHECK_THAT(domain_error("edge,7000000,0,0,0,0,-100000.00000000001\n"),
               Contains("|v| = 100000.00000000001"));
    // Overflowing squares (1e200^2) are no way round it, nor are the
    // components each within the bound.
    CHECK_THAT(domain_error("diag,2e9,2e9,2e9,0,100,0\n"), Contains("|r| = 3464101615.1377544 m"));
    // Up to the bounds: inside.
    CHECK(domain_error("at,3e9,0,0,0,1e5,0\nmoon,0,3.844e8,0,1000,0,0\n") == "<accepted>");
}

TEST_CASE("domain: the state check names the lane and leaves non-finite and failed lanes alone", "[domain]") {
    swarm_state s = test::mixed_population(20);
    CHECK_NOTHROW(check_in_domain(s, "test"));
    s.set_lane(7, {1e200, 0.0, 0.0}, {0.0, 1.0, 0.0});
    CHECK_THROWS_WITH(check_in_domain(s, "test"),
                      "test: lane 7: |r| = 1e+200 m is beyond the model's domain, "
                      "|r| <= 3e9 m (twice the Earth's Hill radius)");
    s.set_status(7, lane_status::impact);  // not stepped: not checked
    CHECK_NOTHROW(check_in_domain(s, "test"));
    // Non-finite values are the kernels' to mark nonfinite, not a domain error.
    s.set_lane(3, {std::numeric_limits<double>::infinity(), 0.0, 0.0}, {0.0, 7546.0, 0.0});
    s.set_lane(4, {7e6, 0.0, 0.0}, {std::nan(""), 7546.0, 0.0});
    CHECK_NOTHROW(check_in_domain(s, "test"));
    s.set_lane(11, {7e6, 0.0, 0.0}, {0.0, -2e5, 0.0});
    CHECK_THROWS_WITH(check_in_domain(s, "test"), Contains("lane 11: |v| = 200000 m/s"));
}

TEST_CASE("domain: the shipped scenario lies inside", "[domain]") {
    const std::filesystem::path shipped =
        std::filesystem::path(SWARMPROP_SOURCE_DIR) / "data" / "default_scenario.csv";
    const object_table table = read_objects_csv(shipped);
    CHECK_NOTHROW(check_objects_in_domain(table, shipped.string()));
    CHECK_NOTHROW(check_in_domain(table.state, "default scenario"));
}
