// OMM CSV: CelesTrak's form (python3-sgp4's sample_omm.csv, read from the
// installed package), implied metadata, and bad rows named by line.
#include <catch2/catch.hpp>

#include <string>

#include "elsets/omm_csv.hpp"
#include "elsets/sgp4.hpp"
#include "python_sgp4_data.hpp"

using namespace swarmprop::detail;

namespace {

const std::string header =
    "OBJECT_NAME,OBJECT_ID,EPOCH,MEAN_MOTION,ECCENTRICITY,INCLINATION,RA_OF_ASC_NODE,ARG_OF_PERICENTER,"
    "MEAN_ANOMALY,EPHEMERIS_TYPE,CLASSIFICATION_TYPE,NORAD_CAT_ID,ELEMENT_SET_NO,REV_AT_EPOCH,BSTAR,"
    "MEAN_MOTION_DOT,MEAN_MOTION_DDOT";
const std::string vanguard =
    "VANGUARD 1,1958-002B,2020-10-13T04:52:48.472320,10.84869164,.1845686,34.2443,225.5254,162.2516,"
    "205.2356,0,U,5,999,21814,-.22483E-4,-1.6E-7,0";

}  // namespace

TEST_CASE("omm csv: CelesTrak's form, from python3-sgp4's sample", "[omm]") {
    const std::string text = read_python_sgp4_file("sample_omm.csv");
    INFO("python3-sgp4 must be installed (cmake/setup.sh installs it): " << python_sgp4_dir);
    REQUIRE(!text.empty());
    const tle_read_result r = parse_omm_csv(text, "sample_omm.csv");
    REQUIRE(r.errors.empty());
    REQUIRE(r.elsets.size() == 1);
    CHECK(r.elsets[0].name == "VANGUARD 1");
    CHECK(r.elsets[0].catalog_number == 5);
    CHECK(r.elsets[0].epoch_day == Approx(287.20333880).margin(1e-11));
    const tle_read_result ours = parse_omm_csv(header + "\n" + vanguard + "\n", "ours.csv");
    REQUIRE(ours.elsets.size() == 1);
    CHECK(sgp4_propagate(ours.elsets[0], 600.0).r == sgp4_propagate(r.elsets[0], 600.0).r);
}

TEST_CASE("omm csv: bad rows are named; the others are read", "[omm]") {
    const tle_read_result r = parse_omm_csv(header + ",MEAN_ELEMENT_THEORY\n" + vanguard + ",SGP4\n" + vanguard +
                                                ",DSST\n" + vanguard + "\n" + vanguard + ",\n",
                                            "rows.csv");
    CHECK(r.elsets.size() == 2);  // an empty MEAN_ELEMENT_THEORY is an absent one: implied SGP4
    REQUIRE(r.errors.size() == 2);
    CHECK(r.errors[0].message.rfind("rows.csv:3: MEAN_ELEMENT_THEORY is \"DSST\"; expected SGP4", 0) == 0);
    CHECK(r.errors[1].message == "rows.csv:4: the row has 17 fields; the header has 18");

    std::string no_bstar = header;
    no_bstar.replace(no_bstar.find("BSTAR"), 5, "BSTAX");
    CHECK(parse_omm_csv(no_bstar + "\n" + vanguard, "b.csv").errors.at(0).message ==
          "b.csv:2: BSTAR is missing; SGP4 needs it in every OMM");
    CHECK(parse_omm_csv("", "e.csv").errors.at(0).message ==
          "e.csv:1: the file is empty; expected a header row of OMM keywords");
    CHECK(parse_omm_csv("EPOCH,EPOCH\n", "d.csv").errors.at(0).message == "d.csv:1: header column \"EPOCH\" appears twice");
}
