// OMM KVN: the keywords become the same element set a TLE gives (SGP4 then
// agrees), several messages per file, units in brackets, both EPOCH forms,
// and bad messages named by file, line and keyword without losing the rest.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "elsets/omm_kvn.hpp"
#include "elsets/sgp4.hpp"
#include "elsets/tle.hpp"

using namespace swarmprop::detail;

namespace {

// Vanguard 1 as CelesTrak serves it (the same set python3-sgp4's
// sample_omm.xml holds), in KVN.
std::string vanguard_kvn(const std::string& epoch = "2020-10-13T04:52:48.472320",
                         const std::string& theory = "SGP4", const std::string& extra = "") {
    return "CCSDS_OMM_VERS = 2.0\n"
           "COMMENT GENERATED VIA SPACE-TRACK.ORG API\n"
           "CREATION_DATE = 2020-10-13T12:00:00\n"
           "ORIGINATOR = 18 SPCS\n"
           "META_START\n"
           "OBJECT_NAME = VANGUARD 1\n"
           "OBJECT_ID = 1958-002B\n"
           "CENTER_NAME = EARTH\n"
           "REF_FRAME = TEME\n"
           "TIME_SYSTEM = UTC\n"
           "MEAN_ELEMENT_THEORY = " + theory + "\n"
           "META_STOP\n"
           "EPOCH = " + epoch + "\n"
           "MEAN_MOTION = 10.84869164 [rev/day]\n"
           "ECCENTRICITY = .1845686\n"
           "INCLINATION = 34.2443 [deg]\n"
           "RA_OF_ASC_NODE = 225.5254\n"
           "ARG_OF_PERICENTER = 162.2516\n"
           "MEAN_ANOMALY = 205.2356\n"
           "EPHEMERIS_TYPE = 0\n"
           "CLASSIFICATION_TYPE = U\n"
           "NORAD_CAT_ID = 5\n"
           "ELEMENT_SET_NO = 999\n"
           "REV_AT_EPOCH = 21814\n" + extra +
           "BSTAR = -.22483E-4\n"
           "MEAN_MOTION_DOT = -1.6E-7\n"
           "MEAN_MOTION_DDOT = 0\n";
}

std::string with_checksum(std::string line) {
    line[68] = static_cast<char>('0' + tle_checksum(line));
    return line;
}

}  // namespace

TEST_CASE("omm kvn: the same element set as the TLE, the same SGP4 states", "[omm]") {
    const tle_read_result omm = parse_omm_kvn(vanguard_kvn(), "vanguard.omm");
    REQUIRE(omm.errors.empty());
    REQUIRE(omm.elsets.size() == 1);
    const tle_elset& s = omm.elsets[0];
    CHECK(s.name == "VANGUARD 1");
    CHECK(s.designator == "1958-002B");
    CHECK(s.catalog_number == 5);
    CHECK(s.mean_motion_rev_per_day == 10.84869164);
    CHECK(s.inclination_deg == 34.2443);
    CHECK(s.bstar == -0.22483e-4);
    CHECK(s.revolution_number == 21814);
    CHECK(s.epoch_year == 2020);
    CHECK(s.epoch_day == Approx(287.20333880).margin(1e-11));

    const std::string tle = with_checksum("1 00005U 58002B   20287.20333880 -.00000016  00000-0 -22483-4 0  9990") +
                            "\n" +
                            with_checksum("2 00005  34.2443 225.5254 1845686 162.2516 205.2356 10.84869164218140");
    const tle_read_result two = parse_tle_file(tle, "vanguard.tle");
    REQUIRE(two.elsets.size() == 1);
    CHECK(two.elsets[0].epoch_jd_whole + two.elsets[0].epoch_jd_fraction == s.epoch_jd_whole + s.epoch_jd_fraction);
    for (const double minutes : {0.0, 720.0, 1440.0}) {
        const sgp4_result a = sgp4_propagate(s, minutes);
        const sgp4_result b = sgp4_propagate(two.elsets[0], minutes);
        REQUIRE(a.error == sgp4_error::none);
        for (int j = 0; j < 3; ++j) {
            CHECK(std::abs(a.r[j] - b.r[j]) < 1e-9);
            CHECK(std::abs(a.v[j] - b.v[j]) < 1e-12);
        }
    }
    // The day-of-year EPOCH form and a trailing Z are the same instant.
    const tle_read_result doy = parse_omm_kvn(vanguard_kvn("2020-287T04:52:48.472320Z"), "doy.omm");
    REQUIRE(doy.elsets.size() == 1);
    CHECK(doy.elsets[0].epoch_jd_whole == s.epoch_jd_whole);
    CHECK(doy.elsets[0].epoch_jd_fraction == s.epoch_jd_fraction);
}

TEST_CASE("omm kvn: bad messages are named; the others in the file are read", "[omm]") {
    const std::string good = vanguard_kvn();
    SECTION("another mean-element theory") {
        const tle_read_result r = parse_omm_kvn(good + vanguard_kvn("2020-10-13T04:52:48", "DSST") + good, "many.omm");
        CHECK(r.elsets.size() == 2);
        REQUIRE(r.errors.size() == 1);
        CHECK(r.errors[0].message.rfind("many.omm:38: MEAN_ELEMENT_THEORY is \"DSST\"; expected SGP4", 0) == 0);
    }
    SECTION("a missing mandatory keyword") {
        std::string text = good;
        text.erase(text.find("BSTAR"), text.find('\n', text.find("BSTAR")) - text.find("BSTAR") + 1);
        const tle_read_result r = parse_omm_kvn(text, "m.omm");
        REQUIRE(r.errors.size() == 1);
        CHECK(r.errors[0].message == "m.omm:1: BSTAR is missing; SGP4 needs it in every OMM");
    }
    SECTION("malformed values and lines") {
        CHECK(parse_omm_kvn(vanguard_kvn("2020-13-45T04:52:48"), "e.omm").errors.at(0).message.rfind(
                  "e.omm:13: EPOCH is \"2020-13-45T04:52:48\"", 0) == 0);
        const tle_read_result n = parse_omm_kvn(vanguard_kvn("2020-10-13T04:52:48", "SGP4", "BSTAR = 1.2.3\n"), "n.omm");
        CHECK(n.errors.at(0).message == "n.omm:26: BSTAR appears twice in one OMM (first on line 25)");
        const tle_read_result x = parse_omm_kvn(vanguard_kvn("2020-10-13T04:52:48", "SGP4", "NOT KVN\n"), "x.omm");
        CHECK(x.errors.at(0).message == "x.omm:25: \"NOT KVN\" is not a KEYWORD = value line");
        std::string bad_e = good;
        bad_e.replace(bad_e.find("ECCENTRICITY = .1845686"), 23, "ECCENTRICITY = 0.18x");
        const tle_read_result v = parse_omm_kvn(bad_e, "v.omm");
        CHECK(v.errors.at(0).message == "v.omm:15: ECCENTRICITY is \"0.18x\"; expected a finite number");
        std::string bad_i = good;
        bad_i.replace(bad_i.find("INCLINATION = 34.2443"), 21, "INCLINATION = 234.244");
        CHECK(parse_omm_kvn(bad_i, "i.omm").errors.at(0).message ==
              "i.omm:16: INCLINATION is \"234.244\"; expected degrees from 0 to 180");
        const tle_read_result before = parse_omm_kvn("EPOCH = 2020-10-13T04:52:48\n" + good, "b.omm");
        CHECK(before.elsets.size() == 1);
        CHECK(before.errors.at(0).message ==
              "b.omm:1: \"EPOCH = 2020-10-13T04:52:48\" comes before the first CCSDS_OMM_VERS line");
    }
}
