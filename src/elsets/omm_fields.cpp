// OMM keywords -> element set. Keywords and units: CCSDS 502.0-B-3
// ("Orbit Data Messages"), section 4 (OMM), tables 4-1 to 4-3: mean elements
// in degrees and rev/day, BSTAR in 1/Earth radii, MEAN_MOTION_DOT rev/day^2
// and MEAN_MOTION_DDOT rev/day^3 (both as in a TLE: ndot/2, nddot/6).
#include "elsets/omm_fields.hpp"

#include <erfa.h>

#include <cmath>
#include <string>

#include "io/message_text.hpp"
#include "io/strict_number.hpp"

namespace swarmprop::detail {
namespace {

struct omm_failure {
    std::string message;
};

class omm_reader {
public:
    omm_reader(const omm_fields& fields, std::string_view source, std::size_t line, bool metadata_implied)
        : m_fields(fields), m_source(source), m_line(line), m_metadata_implied(metadata_implied) {}

    const omm_value* find(std::string_view key) const {
        const auto it = m_fields.find(key);
        return it == m_fields.end() ? nullptr : &it->second;
    }

    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        throw omm_failure{std::string(m_source) + ":" + std::to_string(line) + ": " + what};
    }

    const omm_value& required(std::string_view key) const {
        const omm_value* value = find(key);
        if (!value || value->text.empty()) {
            fail(value ? value->line : m_line, std::string(key) + (value ? " is empty" : " is missing") +
                                                   "; SGP4 needs it in every OMM");
        }
        return *value;
    }

    double number(const omm_value& value, std::string_view key) const {
        double x = 0.0;
        if (parse_double(value.text, x) != number_status::ok || !std::isfinite(x)) {
            fail(value.line, std::string(key) + " is " + abridged(value.text, "\"") + "; expected a finite number");
        }
        return x;
    }

    double number(std::string_view key, bool mandatory, double fallback = 0.0) const {
        const omm_value* value = mandatory ? &required(key) : find(key);
        return value ? number(*value, key) : fallback;
    }

    double angle(std::string_view key, double upper) const {
        const omm_value& value = required(key);
        const double x = number(value, key);
        if (!(x >= 0.0 && x <= upper)) {
            fail(value.line, std::string(key) + " is " + abridged(value.text, "\"") + "; expected degrees from 0 to " +
                                 std::to_string(static_cast<int>(upper)));
        }
        return x;
    }

    std::uint64_t integer(std::string_view key, bool mandatory) const {
        const omm_value* value = mandatory ? &required(key) : find(key);
        if (!value) return 0;
        std::uint64_t x = 0;
        if (parse_unsigned(value->text, x) != number_status::ok || x > 0xFFFFFFFFu) {
            fail(value->line, std::string(key) + " is " + abridged(value->text, "\"") + "; expected a non-negative integer");
        }
        return x;
    }

    void expect(std::string_view key, std::string_view wanted, std::string_view why) const {
        if (m_metadata_implied && !find(key)) return;
        const omm_value& value = required(key);
        if (value.text != wanted) {
            fail(value.line, std::string(key) + " is " + abridged(value.text, "\"") + "; expected " +
                                 std::string(wanted) + " (" + std::string(why) + ")");
        }
    }

private:
    const omm_fields& m_fields;
    std::string_view m_source;
    std::size_t m_line;
    bool m_metadata_implied;
};

bool digits(std::string_view text, std::size_t first, std::size_t count, int& out) {
    if (first + count > text.size()) return false;
    int value = 0;
    for (std::size_t i = first; i < first + count; ++i) {
        if (text[i] < '0' || text[i] > '9') return false;
        value = value * 10 + (text[i] - '0');
    }
    out = value;
    return true;
}

// EPOCH: CCSDS 502.0-B-3 section 7.5.10 forms YYYY-MM-DDThh:mm:ss[.d...][Z]
// and YYYY-DDDThh:mm:ss[.d...][Z], UTC. Sets the two-part Julian date (the
// fraction from the clock, so that it is exact to the text's digits).
bool parse_epoch(std::string_view text, tle_elset& out) {
    if (!text.empty() && text.back() == 'Z') text.remove_suffix(1);
    const std::size_t t = text.find('T');
    if (t == std::string_view::npos) return false;
    int year = 0, month = 0, day = 0, day_of_year = 0, hour = 0, minute = 0;
    if (!digits(text, 0, 4, year) || text[4] != '-') return false;
    const bool calendar = t == 10;
    if (calendar) {
        if (!digits(text, 5, 2, month) || text[7] != '-' || !digits(text, 8, 2, day)) return false;
    } else if (t == 8) {
        if (!digits(text, 5, 3, day_of_year) || day_of_year < 1 || day_of_year > 366) return false;
        month = 1;
        day = 1;
    } else {
        return false;
    }
    const std::string_view clock = text.substr(t + 1);
    if (clock.size() < 8 || !digits(clock, 0, 2, hour) || clock[2] != ':' || !digits(clock, 3, 2, minute) ||
        clock[5] != ':') {
        return false;
    }
    double seconds = 0.0;
    const std::string_view seconds_text = clock.substr(6);
    if (seconds_text.size() < 2 || seconds_text[0] < '0' || seconds_text[0] > '9' ||
        seconds_text.find_first_not_of("0123456789.") != std::string_view::npos ||
        parse_double(seconds_text, seconds) != number_status::ok) {
        return false;
    }
    if (hour > 23 || minute > 59 || !(seconds < 61.0)) return false;
    double jd0 = 0.0, jd1 = 0.0;
    if (eraCal2jd(year, month, day, &jd0, &jd1) != 0) return false;  // jd0 + jd1 = JD of 0h
    const double whole = jd0 + jd1 + (calendar ? 0.0 : static_cast<double>(day_of_year - 1));
    out.epoch_jd_whole = whole;
    out.epoch_jd_fraction = (hour * 3600.0 + minute * 60.0 + seconds) / 86400.0;
    double jan0 = 0.0;
    eraCal2jd(year, 1, 1, &jd0, &jan0);
    out.epoch_year = year;
    out.epoch_day = (whole - (jd0 + jan0)) + 1.0 + out.epoch_jd_fraction;
    return true;
}

}  // namespace

bool elset_from_omm(const omm_fields& fields, std::string_view source, std::size_t line, tle_elset& out,
                    std::string& error, bool metadata_implied) {
    const omm_reader r(fields, source, line, metadata_implied);
    try {
        tle_elset set;
        set.line = line;
        r.expect("MEAN_ELEMENT_THEORY", "SGP4", "the elements are SGP4 mean elements only then");
        r.expect("CENTER_NAME", "EARTH", "SGP4 is a model of Earth orbits");
        r.expect("REF_FRAME", "TEME", "SGP4's frame");
        r.expect("TIME_SYSTEM", "UTC", "SGP4 element sets are dated in UTC");
        if (const omm_value* name = r.find("OBJECT_NAME")) set.name = name->text;
        if (const omm_value* id = r.find("OBJECT_ID")) set.designator = id->text;
        const omm_value& epoch = r.required("EPOCH");
        if (!parse_epoch(epoch.text, set)) {
            r.fail(epoch.line, "EPOCH is " + abridged(epoch.text, "\"") +
                                   "; expected YYYY-MM-DDThh:mm:ss[.fff] or YYYY-DDDThh:mm:ss[.fff] (UTC)");
        }
        set.mean_motion_rev_per_day = r.number("MEAN_MOTION", true);
        if (!(set.mean_motion_rev_per_day > 0.0)) r.fail(r.required("MEAN_MOTION").line, "MEAN_MOTION must be above 0 rev/day");
        set.eccentricity = r.number("ECCENTRICITY", true);
        if (!(set.eccentricity >= 0.0 && set.eccentricity < 1.0)) {
            r.fail(r.required("ECCENTRICITY").line, "ECCENTRICITY must be in [0, 1)");
        }
        // The same bounds as the TLE reader's (CCSDS 502.0-B-3 table 4-2).
        set.inclination_deg = r.angle("INCLINATION", 180.0);
        set.raan_deg = r.angle("RA_OF_ASC_NODE", 360.0);
        set.argp_deg = r.angle("ARG_OF_PERICENTER", 360.0);
        set.mean_anomaly_deg = r.angle("MEAN_ANOMALY", 360.0);
        set.catalog_number = static_cast<std::uint32_t>(r.integer("NORAD_CAT_ID", true));
        set.bstar = r.number("BSTAR", true);
        set.ndot_over_2 = r.number("MEAN_MOTION_DOT", false);
        set.nddot_over_6 = r.number("MEAN_MOTION_DDOT", false);
        set.ephemeris_type = static_cast<int>(r.integer("EPHEMERIS_TYPE", false));
        set.element_number = static_cast<int>(r.integer("ELEMENT_SET_NO", false));
        set.revolution_number = static_cast<std::uint32_t>(r.integer("REV_AT_EPOCH", false));
        if (const omm_value* c = r.find("CLASSIFICATION_TYPE"); c && c->text.size() == 1) set.classification = c->text[0];
        out = std::move(set);
        return true;
    } catch (const omm_failure& failure) {
        error = failure.message;
        return false;
    }
}

}  // namespace swarmprop::detail
