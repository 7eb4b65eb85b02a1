// The area-to-mass columns of the CSV object format (SPEC section 8):
// cd_area_mass and cr_area_mass read into the state's optional arrays and
// written back bit-identical; refusals name file, line, column and value.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "swarmprop/errors.hpp"
#include "swarmprop/io.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

constexpr auto cd = area_mass_component::cd_area_mass;
constexpr auto cr = area_mass_component::cr_area_mass;

std::string parse_error(const std::string& text) {
    try {
        parse_objects_csv(text, "am.csv");
    } catch (const input_error& e) {
        return e.what();
    }
    return "<no error>";
}

}  // namespace

TEST_CASE("csv: area-to-mass columns are read, empty fields are 0, zeros cost no arrays", "[io][area_mass]") {
    const object_table t = parse_objects_csv("id,x,y,z,vx,vy,vz,cr_area_mass,cd_area_mass\n"
                                             "a,7000000,0,0,0,7546,0,1.3,0.022\n"
                                             "b,7000000,1,0,0,7546,0,,0.1\n"
                                             "c,7000000,2,0,0,7546,0, 0 ,\n",
                                             "am.csv");
    REQUIRE(t.state.has_area_mass_arrays());
    CHECK(t.ignored_columns.empty());
    CHECK(t.state.data(cd)[0] == 0.022);
    CHECK(t.state.data(cr)[0] == 1.3);
    CHECK(t.state.data(cd)[1] == 0.1);
    CHECK(t.state.data(cr)[1] == 0.0);
    CHECK(t.state.data(cd)[2] == 0.0);
    CHECK(t.state.data(cr)[2] == 0.0);

    const object_table only_cd = parse_objects_csv("id,x,y,z,vx,vy,vz,cd_area_mass\na,7000000,0,0,0,7546,0,0.5\n",
                                                   "am.csv");
    REQUIRE(only_cd.state.has_area_mass_arrays());
    CHECK(only_cd.state.data(cd)[0] == 0.5);
    CHECK(only_cd.state.data(cr)[0] == 0.0);

    const object_table zeros = parse_objects_csv(
        "id,x,y,z,vx,vy,vz,cd_area_mass,cr_area_mass\na,7000000,0,0,0,7546,0,0,0\nb,7000000,1,0,0,7546,0,,\n",
        "am.csv");
    CHECK_FALSE(zeros.state.has_area_mass_arrays());
}

TEST_CASE("csv: area-to-mass columns are written after attitude and read back bit-identical", "[io][area_mass]") {
    swarm_state s(3);
    for (std::size_t i = 0; i < 3; ++i) s.set_lane(i, {7.0e6 + 1000.0 * double(i), 0.0, 0.0}, {0.0, 7546.0, 0.0});
    s.set_area_mass(0, 0.1 / 3.0, 1.0 / 7.0);  // numbers with all 53 bits in use
    s.set_area_mass(2, 4.2, 0.0);
    const std::vector<std::string> ids = {"x1", "x2", "x3"};
    const std::vector<double> extra = {1.0, 2.0, 3.0};
    const named_column extra_columns[] = {{"extra", extra}};
    const std::string text = format_objects_csv(ids, s, extra_columns);
    CHECK(text.starts_with("id,x,y,z,vx,vy,vz,cd_area_mass,cr_area_mass,extra,stabilised_steps,status,t_event\n"));
    const object_table back = parse_objects_csv(text, "round.csv");
    REQUIRE(back.state.has_area_mass_arrays());
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(std::memcmp(back.state.data(cd) + i, s.data(cd) + i, sizeof(double)) == 0);
        CHECK(std::memcmp(back.state.data(cr) + i, s.data(cr) + i, sizeof(double)) == 0);
    }
    // A state without the arrays writes no such columns.
    const swarm_state plain(3);
    CHECK(format_objects_csv(ids, plain).find("area_mass") == std::string::npos);
    // An extra column may not take their names.
    const named_column clash[] = {{"cd_area_mass", extra}};
    CHECK_THROWS_AS(format_objects_csv(ids, s, clash), input_error);
}

TEST_CASE("csv: bad area-to-mass values are refused naming line, column and value", "[io][area_mass]") {
    const std::string head = "id,x,y,z,vx,vy,vz,cd_area_mass,cr_area_mass\nok,7000000,0,0,0,7546,0,0.01,1.2\n";
    const std::string negative = parse_error(head + "deb,7000000,5,0,0,7546,0,-0.02,1.2\n");
    CHECK_THAT(negative, Contains("am.csv:3") && Contains("'deb'") && Contains("column 'cd_area_mass'") &&
                             Contains("-0.02") && Contains("negative"));
    const std::string text = parse_error(head + "deb,7000000,5,0,0,7546,0,0.01,big\n");
    CHECK_THAT(text, Contains("am.csv:3") && Contains("column 'cr_area_mass'") && Contains("\"big\"") &&
                         Contains("not a number"));
    const std::string infinite = parse_error(head + "deb,7000000,5,0,0,7546,0,inf,1\n");
    CHECK_THAT(infinite, Contains("am.csv:3") && Contains("column 'cd_area_mass'") && Contains("not finite"));
    const std::string twice = parse_error("id,x,y,z,vx,vy,vz,cd_area_mass,cd_area_mass\n");
    CHECK_THAT(twice, Contains("appears twice"));
}
