// The optional area-to-mass arrays of swarm_state (SPEC section 8): absent
// until a lane needs them, zero on pad lanes and lanes without a value,
// carried by copies, moves and resize, validated by set_area_mass.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "swarmprop/errors.hpp"
#include "swarmprop/state.hpp"

using namespace swarmprop;

namespace {

constexpr auto cd = area_mass_component::cd_area_mass;
constexpr auto cr = area_mass_component::cr_area_mass;

std::string error_of(swarm_state& s, std::size_t lane, double cd_value, double cr_value) {
    try {
        s.set_area_mass(lane, cd_value, cr_value);
    } catch (const input_error& e) {
        return e.what();
    }
    return {};
}

}  // namespace

TEST_CASE("a state without area-to-mass values holds no arrays and costs nothing", "[state][area_mass]") {
    swarm_state s(13);
    CHECK_FALSE(s.has_area_mass_arrays());
    const std::size_t plain = s.bytes();
    s.set_area_mass(4, 0.0, 0.0);  // zeros need no storage
    CHECK_FALSE(s.has_area_mass_arrays());
    CHECK(s.bytes() == plain);
    s.set_area_mass(4, 0.022, 0.013);
    REQUIRE(s.has_area_mass_arrays());
    CHECK(s.bytes() == plain + 16 * area_mass_component_count * sizeof(double));
    for (int c = 0; c < area_mass_component_count; ++c) {
        const auto comp = static_cast<area_mass_component>(c);
        CHECK(reinterpret_cast<std::uintptr_t>(s.data(comp)) % swarm_state::alignment_bytes == 0);
        CHECK(s.values(comp).size() == 13);
    }
    for (std::size_t i = 0; i < 16; ++i) {
        CHECK(s.data(cd)[i] == (i == 4 ? 0.022 : 0.0));
        CHECK(s.data(cr)[i] == (i == 4 ? 0.013 : 0.0));
    }
}

TEST_CASE("area-to-mass arrays survive copy, move and resize; pad lanes stay 0", "[state][area_mass]") {
    swarm_state s(3);
    for (std::size_t i = 0; i < 3; ++i) s.set_area_mass(i, 0.01 * double(i + 1), 1.3 * double(i));
    const swarm_state copy = s;
    REQUIRE(copy.has_area_mass_arrays());
    s.data(cd)[0] = 5.0;
    CHECK(copy.data(cd)[0] == 0.01);  // deep copy
    swarm_state moved = std::move(s);
    CHECK(moved.data(cd)[0] == 5.0);
    CHECK_FALSE(s.has_area_mass_arrays());  // NOLINT(bugprone-use-after-move): moved-from is empty

    moved.resize(10);
    REQUIRE(moved.has_area_mass_arrays());
    CHECK(moved.data(cd)[1] == 0.02);
    CHECK(moved.data(cr)[2] == 2.6);
    for (std::size_t i = 3; i < moved.padded_size(); ++i) {
        CHECK(moved.data(cd)[i] == 0.0);
        CHECK(moved.data(cr)[i] == 0.0);
    }
    moved.resize(2);  // the pad lane that was lane 2 is cleared
    CHECK(moved.data(cr)[2] == 0.0);
    CHECK(moved.data(cr)[1] == 1.3);

    swarm_state target(20);
    target = copy;
    CHECK(target.size() == 3);
    CHECK(target.data(cr)[2] == 2.6);
    swarm_state plain(5);
    target = plain;
    CHECK_FALSE(target.has_area_mass_arrays());
}

TEST_CASE("set_area_mass refuses negative and non-finite values, naming lane and value", "[state][area_mass]") {
    swarm_state s(4);
    const std::string negative = error_of(s, 2, -0.5, 0.0);
    CHECK(negative.find("lane 2") != std::string::npos);
    CHECK(negative.find("cd_area_mass") != std::string::npos);
    CHECK(negative.find("-0.5") != std::string::npos);
    const std::string nan = error_of(s, 1, 0.0, std::numeric_limits<double>::quiet_NaN());
    CHECK(nan.find("lane 1") != std::string::npos);
    CHECK(nan.find("cr_area_mass") != std::string::npos);
    CHECK(nan.find("not finite") != std::string::npos);
    CHECK_FALSE(error_of(s, 3, std::numeric_limits<double>::infinity(), 0.0).empty());
    CHECK_FALSE(error_of(s, 4, 0.1, 0.1).empty());  // out of range
    CHECK_FALSE(s.has_area_mass_arrays());            // nothing was stored
    CHECK(error_of(s, 3, 0.0, 12.5).empty());
    CHECK(s.data(cr)[3] == 12.5);
}

TEST_CASE("decayed is a status with its own name", "[state][area_mass]") {
    CHECK(std::string(lane_status_name(lane_status::decayed)) == "decayed");
    CHECK(static_cast<int>(lane_status::decayed) == 3);
}
