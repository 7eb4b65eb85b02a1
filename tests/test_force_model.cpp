// Force-model options: parse_bodies, bodies_name, set_epoch_iso.
#include <catch2/catch.hpp>

#include <string>

#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/force_model.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

double epoch_jd(const force_model& m) { return m.epoch_jd_tt1 + m.epoch_jd_tt2; }

force_model epoch_of(const char* text) {
    force_model m;
    set_epoch_iso(m, text);
    return m;
}

}  // namespace

TEST_CASE("parse_bodies accepts the four body sets in any order", "[force_model]") {
    struct expected {
        const char* text;
        bool moon, sun;
    };
    const expected cases[] = {
        {"earth", false, false},         {"earth,moon", true, false},
        {"earth,sun", false, true},      {"earth,moon,sun", true, true},
        {"sun,earth,moon", true, true},  {"moon,earth", true, false},
        {" earth , moon ", true, false}, {"Earth,MOON,Sun", true, true},
    };
    for (const auto& c : cases) {
        INFO(c.text);
        const force_model m = parse_bodies(c.text);
        CHECK(m.moon == c.moon);
        CHECK(m.sun == c.sun);
    }
}

TEST_CASE("parse_bodies keeps the rest of the base model", "[force_model]") {
    force_model base;
    base.epoch_jd_tt1 = 2460000.5;
    base.epoch_jd_tt2 = 0.125;
    const force_model m = parse_bodies("earth", base);
    CHECK_FALSE(m.moon);
    CHECK_FALSE(m.sun);
    CHECK(m.epoch_jd_tt1 == 2460000.5);
    CHECK(m.epoch_jd_tt2 == 0.125);
    CHECK(m.third_body_count() == 0);
    CHECK(parse_bodies("earth,moon,sun").third_body_count() == 2);
}

TEST_CASE("parse_bodies errors name the text and the problem", "[force_model]") {
    CHECK_THROWS_AS(parse_bodies(""), input_error);
    CHECK_THROWS_WITH(parse_bodies(""), Contains("--bodies \"\"") && Contains("empty list"));
    CHECK_THROWS_WITH(parse_bodies("earth,mars"),
                      Contains("\"earth,mars\"") && Contains("unknown body \"mars\""));
    CHECK_THROWS_WITH(parse_bodies("moon,sun"), Contains("\"moon,sun\"") && Contains("earth"));
    CHECK_THROWS_WITH(parse_bodies("earth,moon,moon"), Contains("\"moon\" is listed twice"));
    CHECK_THROWS_WITH(parse_bodies("earth,,moon"), Contains("empty body name at position 2"));
    CHECK_THROWS_WITH(parse_bodies("earth,"), Contains("empty body name at position 2"));
    CHECK_THROWS_WITH(parse_bodies("earth moon"), Contains("unknown body \"earth moon\""));
}

TEST_CASE("bodies_name round-trips through parse_bodies", "[force_model]") {
    for (const char* text : {"earth", "earth,moon", "earth,sun", "earth,moon,sun"}) {
        CHECK(bodies_name(parse_bodies(text)) == text);
    }
    CHECK(bodies_name(parse_bodies("sun,moon,earth")) == "earth,moon,sun");
}

TEST_CASE("set_epoch_iso converts TT calendar dates to two-part Julian dates", "[force_model]") {
    SECTION("J2000.0") {
        const force_model m = epoch_of("2000-01-01T12:00:00");
        CHECK(epoch_jd(m) == constants::jd_j2000);
        // eraDtf2d's split: 0h of the day, then the fraction of the day.
        CHECK(m.epoch_jd_tt1 == 2451544.5);
        CHECK(m.epoch_jd_tt2 == 0.5);
    }
    SECTION("accepted forms") {
        CHECK(epoch_jd(epoch_of("2000-01-01")) == 2451544.5);
        CHECK(epoch_jd(epoch_of("2000-01-01T12:00")) == 2451545.0);
        CHECK(epoch_jd(epoch_of("2000-01-01T12:00:00 TT")) == 2451545.0);
        CHECK(epoch_jd(epoch_of("2000-01-01T12:00:00.000")) == 2451545.0);
    }
    SECTION("fractions of a second keep their precision in the second part") {
        const force_model m = epoch_of("2024-06-01T06:30:15.25");
        CHECK(m.epoch_jd_tt1 == 2460462.5);  // 2024-06-01 0h
        const double expected = (6 * 3600.0 + 30 * 60.0 + 15.25) / 86400.0;
        CHECK(m.epoch_jd_tt2 == Approx(expected).epsilon(1e-15));
    }
    SECTION("leap days and month ends") {
        CHECK(epoch_jd(epoch_of("2024-02-29")) == 2460369.5);
        CHECK(epoch_jd(epoch_of("2000-02-29")) == 2451603.5);  // 2000 is a leap year
        CHECK(epoch_jd(epoch_of("2023-12-31T23:59:59.999")) == Approx(2460310.5).margin(2e-8));
    }
}

TEST_CASE("set_epoch_iso errors name the text and the bad field", "[force_model]") {
    force_model m;
    CHECK_THROWS_AS(set_epoch_iso(m, "2024-13-01"), input_error);
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-13-01"),
                      Contains("--epoch \"2024-13-01\": month 13 out of range"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-00-10"), Contains("month 0 out of range"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2023-02-29"), Contains("day 29 out of range 1..28"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "1900-02-29"), Contains("day 29 out of range 1..28"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-04-31"), Contains("day 31 out of range 1..30"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-01-00"), Contains("day 0 out of range"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-01-01T24:00"), Contains("hour 24 out of range"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-01-01T12:60"), Contains("minute 60 out of range"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-01-01T12:00:60"), Contains("second 60 out of range"));
    for (const char* bad :
         {"", "2024", "2024-1-01", "24-01-01", "2024/01/01", "2024-01-01T", "2024-01-01T12",
          "2024-01-01T1:00", "2024-01-01T12:00:", "2024-01-01T12:00:0", "2024-01-01T12:00:00.",
          "2024-01-01T12:00:00.5x", "2024-01-01 12:00", "2024-01-01T12:00:00+01:00", "x2024-01-01",
          "2024-01-01TT"}) {
        INFO(bad);
        CHECK_THROWS_WITH(set_epoch_iso(m, bad),
                          Contains("--epoch \"" + std::string(bad) + "\"") && Contains("expected"));
    }
}

TEST_CASE("set_epoch_iso reads a UTC epoch (Z) through the leap seconds", "[force_model]") {
    // TT - UTC = 32.184 s + (TAI - UTC): 32 s from 1999 to 2005, 37 s since
    // 2017 (IERS Bulletin C); a leap second's 60th second exists in UTC only.
    const auto seconds_after = [](const char* utc, const char* tt) {
        const force_model a = epoch_of(utc), b = epoch_of(tt);
        return ((a.epoch_jd_tt1 - b.epoch_jd_tt1) + (a.epoch_jd_tt2 - b.epoch_jd_tt2)) * 86400.0;
    };
    CHECK(seconds_after("2000-01-01T12:00:00Z", "2000-01-01T12:01:04.184") == Approx(0.0).margin(1e-6));
    CHECK(seconds_after("2024-03-01Z", "2024-03-01T00:01:09.184") == Approx(0.0).margin(1e-6));
    CHECK(seconds_after("2024-03-01T00:00z", "2024-03-01T00:01:09.184") == Approx(0.0).margin(1e-6));
    CHECK(seconds_after("2016-12-31T23:59:60Z", "2017-01-01T00:01:08.184") == Approx(0.0).margin(1e-6));
    force_model m;
    CHECK_THROWS_WITH(set_epoch_iso(m, "2016-12-30T23:59:60Z"),
                      Contains("--epoch \"2016-12-30T23:59:60Z\"") && Contains("beyond the end of that day"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "1950-01-01T00:00:00Z"), Contains("UTC begins in 1960"));
    CHECK_THROWS_WITH(set_epoch_iso(m, "2024-03-01T00:00:60"), Contains("second 60 out of range 0..59"));
    CHECK(epoch_jd(m) == constants::jd_j2000);  // untouched
}

TEST_CASE("ephemeris_covers: 1900-2100 TT with Moon or Sun, anything two-body", "[force_model]") {
    force_model m = epoch_of("2099-12-31T00:00");
    CHECK(ephemeris_covers(m, 0.0, 86400.0));               // ends at 2100-01-01T00:00 exactly
    CHECK_FALSE(ephemeris_covers(m, 0.0, 86400.0 + 1.0));
    CHECK(ephemeris_covers(m, 86400.0, -1e9));              // either order
    m = epoch_of("1900-01-01");
    CHECK(ephemeris_covers(m, 0.0, 60.0));
    CHECK_FALSE(ephemeris_covers(m, -1.0, 60.0));
    m.moon = false;
    CHECK_FALSE(ephemeris_covers(m, -1.0, 60.0));  // the Sun alone needs it too
    m.sun = false;
    CHECK(ephemeris_covers(m, -1e11, 1e11));         // two-body: no ephemeris
}

TEST_CASE("set_epoch_iso leaves the model untouched on error", "[force_model]") {
    force_model m;
    m.epoch_jd_tt1 = 1.0;
    m.epoch_jd_tt2 = 2.0;
    m.moon = false;
    CHECK_THROWS_AS(set_epoch_iso(m, "2024-02-30"), input_error);
    CHECK(m.epoch_jd_tt1 == 1.0);
    CHECK(m.epoch_jd_tt2 == 2.0);
    CHECK_FALSE(m.moon);
    set_epoch_iso(m, "2024-02-29T00:00");
    CHECK(m.epoch_jd_tt1 == 2460369.5);
    CHECK(m.epoch_jd_tt2 == 0.0);
    CHECK_FALSE(m.moon);
}
