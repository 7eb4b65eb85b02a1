// The attitude columns of the CSV object format: round trip, objects with and
// without attitude in one file, and the refusals with their messages.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "attitude_cases.hpp"
#include "population.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/io.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

const std::string header = "id,x,y,z,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,I1,I2,I3";
const std::string orbit = "7000000,0,0,0,7546,0";

std::string parse_error(const std::string& text) {
    try {
        parse_objects_csv(text, "att.csv");
    } catch (const input_error& e) {
        return e.what();
    }
    return "<no error>";
}

}  // namespace

TEST_CASE("csv: attitude columns read back bit-identical, plain objects stay plain", "[io][attitude]") {
    swarm_state s = test::mixed_population(10);
    test::add_bodies(s);
    propagator_options opt;
    opt.method = method_id::rk4;
    opt.threads = 1;
    propagator(opt).propagate(s, 0.0, 600.0, 10.0);  // non-trivial bits everywhere
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < s.size(); ++i) ids.push_back("o" + std::to_string(i));
    const std::string text = format_objects_csv(ids, s);
    CHECK(text.starts_with("id,x,y,z,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,I1,I2,I3,tx,ty,tz,damping,stabilised_steps,status,t_event\n"));
    const object_table back = parse_objects_csv(text, "round.csv");
    REQUIRE(back.state.has_attitude_arrays());
    CHECK(back.ignored_columns == std::vector<std::string>{"stabilised_steps", "status", "t_event"});
    for (std::size_t i = 0; i < s.size(); ++i) {
        REQUIRE(back.state.has_attitude(i) == s.has_attitude(i));
        if (!s.has_attitude(i)) continue;
        for (int c = 0; c < attitude_component_count; ++c) {
            const auto comp = static_cast<attitude_component>(c);
            // The quaternion is renormalised on reading: equal to the last bit
            // or two (it was normalised already), the rest exactly equal.
            if (c < 4)
                CHECK(std::abs(back.state.data(comp)[i] - s.data(comp)[i]) <= 4e-16);
            else
                CHECK(std::memcmp(back.state.data(comp) + i, s.data(comp) + i, sizeof(double)) == 0);
        }
    }
}

TEST_CASE("csv: optional torque columns, empty attitude fields and normalisation", "[io][attitude]") {
    const object_table t = parse_objects_csv(header + ",tx,damping\n" + "a," + orbit + ",1.0000004,0,0,0,0.1,0,0,1,2,2.5,0.5,0.25\n" +
                                                 "b," + orbit + ",,,,,,,,,,,,\n",
                                             "att.csv");
    REQUIRE(t.state.has_attitude(0));
    CHECK_FALSE(t.state.has_attitude(1));
    const rigid_body_state a = t.state.attitude(0);
    CHECK(a.orientation.w() == 1.0);  // normalised
    CHECK(a.torque == Eigen::Vector3d(0.5, 0.0, 0.0));
    CHECK(a.damping == 0.25);
    CHECK(a.inertia == Eigen::Vector3d(1.0, 2.0, 2.5));
    // A file without attitude columns has no attitude arrays.
    CHECK_FALSE(parse_objects_csv("id,x,y,z,vx,vy,vz\na," + orbit + "\n", "plain.csv").state.has_attitude_arrays());
}

TEST_CASE("csv: bad attitude input names file, line, object, column and value", "[io][attitude]") {
    const std::string row = "a," + orbit + ",";
    CHECK_THAT(parse_error("id,x,y,z,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,I1,I2\na," + orbit + ",1,0,0,0,0,0,0,1,2\n"),
               Contains("att.csv:1:") && Contains("'qw' needs all of the attitude columns") &&
                   Contains("'I3' is missing"));
    CHECK_THAT(parse_error("id,x,y,z,vx,vy,vz,tx\na," + orbit + ",1\n"),
               Contains("'tx' needs all of the attitude columns") && Contains("'qw' is missing"));
    CHECK_THAT(parse_error(header + "\n" + row + "1.1,0,0,0,0,0,0,1,2,2.5\n"),
               Contains("att.csv:2: object 'a': column 'qw,qx,qy,qz'") && Contains("norm 1.1") &&
                   Contains("more than 1e-6 from 1"));
    CHECK_THAT(parse_error(header + "\n" + row + "1,0,0,0,0,0,0,1,0,2.5\n"),
               Contains("att.csv:2: object 'a': column 'I2'") && Contains("not positive"));
    CHECK_THAT(parse_error(header + "\n" + row + "1,0,0,0,0,0,0,1,2,3.5\n"),
               Contains("column 'I3'") && Contains("exceeds the sum 3") && Contains("triangle inequality"));
    CHECK_THAT(parse_error(header + "\n" + row + "1,0,0,0,nan,0,0,1,2,2.5\n"),
               Contains("att.csv:2: column 'wx': \"nan\" is not finite"));
    CHECK_THAT(parse_error(header + "\n" + row + "1,0,0,0,0,0,0,1,2,2.5x\n"),
               Contains("att.csv:2: column 'I3': \"2.5x\" is not a number"));
    CHECK_THAT(parse_error(header + "\n" + row + "1,0,0,0,0,0,0,1,,2.5\n"),
               Contains("object 'a': column 'I2' is empty while 'qw' is set"));
    CHECK_THAT(parse_error(header + ",damping\n" + row + "1,0,0,0,0,0,0,1,2,2.5,-3\n"),
               Contains("column 'damping'") && Contains("negative"));
}
