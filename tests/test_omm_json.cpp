// OMM JSON: CelesTrak's form (numbers) and Space-Track's (strings) give the
// same element set as the CSV form; bad objects are named by line and array
// index without losing the others; text that is not JSON is one error.
#include <catch2/catch.hpp>

#include <string>

#include "elsets/omm_csv.hpp"
#include "elsets/omm_json.hpp"
#include "elsets/sgp4.hpp"
#include "python_sgp4_data.hpp"

using namespace swarmprop::detail;
using Catch::Matchers::Contains;

namespace {

// Vanguard 1 as python3-sgp4's sample_omm.csv holds it, in JSON.
std::string vanguard(const std::string& bstar = "-0.22483E-4", const std::string& extra = "") {
    return "{\"OBJECT_NAME\": \"VANGUARD 1\", \"OBJECT_ID\": \"1958-002B\", \"EPOCH\": "
           "\"2020-10-13T04:52:48.472320\",\n \"MEAN_MOTION\": 10.84869164, \"ECCENTRICITY\": 0.1845686,\n"
           " \"INCLINATION\": 34.2443, \"RA_OF_ASC_NODE\": 225.5254, \"ARG_OF_PERICENTER\": 162.2516,\n"
           " \"MEAN_ANOMALY\": 205.2356, \"EPHEMERIS_TYPE\": 0, \"CLASSIFICATION_TYPE\": \"U\",\n"
           " \"NORAD_CAT_ID\": 5, \"ELEMENT_SET_NO\": 999, \"REV_AT_EPOCH\": 21814,\n"
           " \"BSTAR\": " + bstar + ", \"MEAN_MOTION_DOT\": -1.6E-7, \"MEAN_MOTION_DDOT\": 0" + extra + "}";
}

}  // namespace

TEST_CASE("omm json: numbers or strings, the same set as the CSV form", "[omm]") {
    const std::string csv = read_python_sgp4_file("sample_omm.csv");
    INFO("python3-sgp4 must be installed (cmake/setup.sh installs it): " << python_sgp4_dir);
    REQUIRE(!csv.empty());
    const tle_read_result reference = parse_omm_csv(csv, "sample_omm.csv");
    REQUIRE(reference.elsets.size() == 1);

    const tle_read_result one = parse_omm_json(vanguard(), "one.json");
    REQUIRE(one.errors.empty());
    REQUIRE(one.elsets.size() == 1);
    CHECK(one.elsets[0].name == "VANGUARD 1");
    CHECK(one.elsets[0].catalog_number == 5);
    CHECK(one.elsets[0].line == 1);
    CHECK(sgp4_propagate(one.elsets[0], 600.0).r == sgp4_propagate(reference.elsets[0], 600.0).r);

    // Space-Track quotes every value; null is an absent (optional) keyword.
    std::string quoted = vanguard("\"-.22483E-4\"", ", \"DECAY_DATE\": null");
    for (const char* key : {"10.84869164", "0.1845686", "34.2443", "225.5254", "162.2516", "205.2356"}) {
        const std::size_t at = quoted.find(key);
        quoted.replace(at, std::string(key).size(), "\"" + std::string(key) + "\"");
    }
    const tle_read_result strings = parse_omm_json("[" + quoted + ",\n" + vanguard() + "]", "two.json");
    REQUIRE(strings.errors.empty());
    REQUIRE(strings.elsets.size() == 2);
    CHECK(strings.elsets[1].line == 7);
    CHECK(sgp4_propagate(strings.elsets[0], 600.0).r == sgp4_propagate(reference.elsets[0], 600.0).r);
}

TEST_CASE("omm json: bad objects are named; the others are read", "[omm]") {
    std::string no_bstar = vanguard();
    no_bstar.replace(no_bstar.find("\"BSTAR\""), 7, "\"BSTAX\"");
    const tle_read_result r =
        parse_omm_json("[" + vanguard() + ",\n" + no_bstar + ",\n" + vanguard("true") + ", 7,\n" +
                           vanguard("{\"a\": 1}") + "]",
                       "cat.json");
    CHECK(r.elsets.size() == 1);
    REQUIRE(r.errors.size() == 4);
    CHECK(r.errors[0].message == "cat.json:7: array element [1]: BSTAR is missing; SGP4 needs it in every OMM");
    CHECK(r.errors[1].message == "cat.json:18: array element [2]: BSTAR is true; expected a number or a string");
    CHECK(r.errors[2].message == "cat.json:18: array element [3] is \"7\"; expected an object of OMM keywords");
    CHECK(r.errors[3].message == "cat.json:24: array element [4]: BSTAR is an object; expected a number or a string");

    const tle_read_result broken = parse_omm_json("[" + vanguard() + ",\n{\"EPOCH\": }]", "broken.json");
    REQUIRE(broken.errors.size() == 1);
    CHECK_THAT(broken.errors[0].message, Contains("broken.json: not valid JSON: parse error at line 7"));
    CHECK(parse_omm_json("42", "n.json").errors.at(0).message.find("n.json:1: the JSON text is a single value") == 0);
    CHECK(parse_omm_json("[]", "e.json").elsets.empty());
}
