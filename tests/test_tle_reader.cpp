// The TLE reader: every field from its columns, 2- and 3-line files,
// Alpha-5 catalogue numbers, checksums, and bad element sets reported by
// file, line and field without losing the good ones around them.
#include <catch2/catch.hpp>

#include <string>

#include "elsets/tle.hpp"

using namespace swarmprop::detail;

namespace {

// Vanguard 1, the example of Spacetrack Report No. 3's successors.
const std::string line1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const std::string line2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

// `line` with columns [first, first + text) replaced and the checksum redone.
std::string edited(std::string line, std::size_t first_column, const std::string& text) {
    line.replace(first_column - 1, text.size(), text);
    line[68] = static_cast<char>('0' + tle_checksum(line));
    return line;
}

bool mentions(const tle_read_result& r, std::size_t index, const std::string& text) {
    return index < r.errors.size() && r.errors[index].message.find(text) != std::string::npos;
}

}  // namespace

TEST_CASE("tle: every field of a two-line set, by its columns", "[tle]") {
    CHECK(tle_checksum(line1) == 3);
    CHECK(tle_checksum(line2) == 7);
    const tle_read_result r = parse_tle_file(line1 + "\n" + line2 + "\n", "vanguard.tle");
    REQUIRE(r.errors.empty());
    REQUIRE(r.elsets.size() == 1);
    const tle_elset& s = r.elsets[0];
    CHECK(s.catalog_number == 5);
    CHECK(s.classification == 'U');
    CHECK(s.designator == "58002B");
    CHECK(s.epoch_year == 2000);
    CHECK(s.epoch_day == 179.78495062);
    CHECK(s.epoch_jd_whole == 2451722.5);  // 2000 Jan 0.0 = 2451543.5, + 179 days
    CHECK(s.epoch_jd_fraction == Approx(0.78495062).margin(1e-14));
    CHECK(s.ndot_over_2 == 0.00000023);
    CHECK(s.nddot_over_6 == 0.0);
    CHECK(s.bstar == 0.28098e-4);
    CHECK(s.ephemeris_type == 0);
    CHECK(s.element_number == 475);
    CHECK(s.inclination_deg == 34.2682);
    CHECK(s.raan_deg == 348.7242);
    CHECK(s.eccentricity == 0.1859667);
    CHECK(s.argp_deg == 331.7664);
    CHECK(s.mean_anomaly_deg == 19.3264);
    CHECK(s.mean_motion_rev_per_day == 10.82419157);
    CHECK(s.revolution_number == 41366);
    CHECK(s.line == 1);
    CHECK(s.name.empty());

    // Negative exponent-form fields, a 1900s epoch.
    const std::string l1 = edited(line1, 19, "98001.00000000 -.00012345 -12345-5 -11606-4");
    const tle_read_result n = parse_tle_file(l1 + "\n" + line2, "neg.tle");
    REQUIRE(n.errors.empty());
    CHECK(n.elsets[0].epoch_year == 1998);
    CHECK(n.elsets[0].epoch_jd_whole == 2450814.5);  // 1998 Jan 1.0
    CHECK(n.elsets[0].ndot_over_2 == -0.00012345);
    CHECK(n.elsets[0].nddot_over_6 == -0.12345e-5);
    CHECK(n.elsets[0].bstar == -0.11606e-4);
}

TEST_CASE("tle: three-line files, the 3LE '0 ' prefix, CRLF and blank lines", "[tle]") {
    const std::string text = "VANGUARD 1\r\n" + line1 + "\r\n" + line2 + "\r\n\r\n0 VANGUARD 1 R/B\n" + line1 +
                             "   \n" + line2 + "\n" + line1 + "\n" + line2;
    const tle_read_result r = parse_tle_file(text, "three.tle");
    REQUIRE(r.errors.empty());
    REQUIRE(r.elsets.size() == 3);
    CHECK(r.elsets[0].name == "VANGUARD 1");
    CHECK(r.elsets[1].name == "VANGUARD 1 R/B");
    CHECK(r.elsets[1].line == 6);
    CHECK(r.elsets[2].name.empty());
}

TEST_CASE("tle: Alpha-5 catalogue numbers", "[tle]") {
    std::uint32_t n = 0;
    CHECK((decode_catalog_number("A0000", n) && n == 100000));
    CHECK((decode_catalog_number("H9999", n) && n == 179999));
    CHECK((decode_catalog_number("J0001", n) && n == 180001));  // I is skipped
    CHECK((decode_catalog_number("P1234", n) && n == 231234));  // and O
    CHECK((decode_catalog_number("Z9999", n) && n == 339999));
    CHECK((decode_catalog_number("00005", n) && n == 5));
    CHECK((decode_catalog_number("    5", n) && n == 5));
    CHECK((decode_catalog_number("99999", n) && n == 99999));
    CHECK_FALSE(decode_catalog_number("I0000", n));
    CHECK_FALSE(decode_catalog_number("O0000", n));
    CHECK_FALSE(decode_catalog_number("a0000", n));
    CHECK_FALSE(decode_catalog_number("A00x0", n));
    CHECK_FALSE(decode_catalog_number("5    ", n));

    const tle_read_result r = parse_tle_file(edited(line1, 3, "T1234") + "\n" + edited(line2, 3, "T1234"), "a5.tle");
    REQUIRE(r.errors.empty());
    CHECK(r.elsets[0].catalog_number == 271234);
}

TEST_CASE("tle: bad element sets are named by file, line and field; the rest are read", "[tle]") {
    SECTION("a wrong checksum") {
        std::string bad = line2;
        bad[68] = '8';
        const tle_read_result r =
            parse_tle_file(line1 + "\n" + line2 + "\n" + line1 + "\n" + bad + "\n" + line1 + "\n" + line2, "cat.tle");
        CHECK(r.elsets.size() == 2);
        REQUIRE(r.errors.size() == 1);
        CHECK(r.errors[0].line == 4);
        CHECK(r.errors[0].message.rfind("cat.tle:4: checksum (column 69) is 8", 0) == 0);
        // Off (test data only): the same set parses.
        tle_options lax;
        lax.verify_checksums = false;
        CHECK(parse_tle_file(line1 + "\n" + bad, "cat.tle", lax).elsets.size() == 1);
    }
    SECTION("a malformed field") {
        const tle_read_result r = parse_tle_file(line1 + "\n" + edited(line2, 9, " 34.2x82"), "f.tle");
        CHECK(r.elsets.empty());
        CHECK(mentions(r, 0, "f.tle:2: inclination (columns 9-16) is \" 34.2x82\"; expected a decimal number"));
        const tle_read_result b = parse_tle_file(edited(line1, 54, " 28098x4") + "\n" + line2, "b.tle");
        CHECK(mentions(b, 0, "b.tle:1: B* drag term (columns 54-61)"));
        const tle_read_result e = parse_tle_file(line1 + "\n" + edited(line2, 27, "18596.7"), "e.tle");
        CHECK(mentions(e, 0, "eccentricity (columns 27-33)"));
        const tle_read_result i = parse_tle_file(line1 + "\n" + edited(line2, 9, "234.2682"), "i.tle");
        CHECK(mentions(i, 0, "inclination (columns 9-16) is \"234.2682\"; expected degrees from 0 to 180"));
        const tle_read_result d = parse_tle_file(edited(line1, 21, "400.00000000") + "\n" + line2, "d.tle");
        CHECK(mentions(d, 0, "d.tle:1: epoch day (columns 21-32)"));
        const tle_read_result c = parse_tle_file(edited(line1, 3, "I0005") + "\n" + line2, "c.tle");
        CHECK(mentions(c, 0, "c.tle:1: catalogue number (columns 3-7)"));
    }
    SECTION("line 2 of another object") {
        const tle_read_result r = parse_tle_file(line1 + "\n" + edited(line2, 3, "00006"), "m.tle");
        CHECK(mentions(r, 0, "m.tle:2: catalogue number (columns 3-7) \"00006\" is not line 1's \"00005\""));
    }
    SECTION("missing and stray lines") {
        const tle_read_result r = parse_tle_file(
            "LONELY NAME\n" + line1 + "\n" + line2 + "\n" + line1 + "\nNAME\n" + line1 + "\n" + line2 + "\n" + line2 +
                "\n" + line1.substr(0, 60) + "\n" + line2 + "\nLAST NAME",
            "x.tle");
        CHECK(r.elsets.size() == 2);
        CHECK(r.elsets[0].name == "LONELY NAME");
        CHECK(r.elsets[1].name == "NAME");
        REQUIRE(r.errors.size() == 4);
        CHECK(mentions(r, 0, "x.tle:4: line 1 is not followed by a line 2"));
        CHECK(mentions(r, 1, "x.tle:8: line 2 without a line 1"));
        CHECK(mentions(r, 2, "x.tle:9: line 1 has 60 columns; a TLE line has 69"));
        CHECK(mentions(r, 3, "x.tle:11: name line \"LAST NAME\" is not followed by a line 1 (end of file)"));
    }
}

TEST_CASE("tle: the columns between the fields are blank", "[tle]") {
    // Mean motion one column early ("15.5..." from column 52): read by its
    // columns it would be 5.5 rev/day, so the separator must be blank.
    std::string shifted = line2.substr(0, 51) + "10.82419157413667";
    shifted.resize(69, '0');
    const tle_read_result r = parse_tle_file(line1 + "\n" + edited(shifted, 69, "0") + "\n", "s.tle");
    CHECK(r.elsets.empty());
    CHECK(mentions(r, 0, "s.tle:2: column 52 (columns 52-52) is \"1\"; expected a blank"));
    for (const std::size_t column : {9, 33, 44, 53, 62, 64}) {
        INFO("line 1, column " << column);
        const tle_read_result bad = parse_tle_file(edited(line1, column, "7") + "\n" + line2 + "\n", "b.tle");
        CHECK(mentions(bad, 0, "b.tle:1: column " + std::to_string(column)));
    }
    for (const std::size_t column : {8, 17, 26, 34, 43}) {
        INFO("line 2, column " << column);
        const tle_read_result bad = parse_tle_file(line1 + "\n" + edited(line2, column, "7") + "\n", "b.tle");
        CHECK(mentions(bad, 0, "b.tle:2: column " + std::to_string(column)));
    }
}
