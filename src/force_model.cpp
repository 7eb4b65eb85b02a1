// Parsing of the force-model options: the list of bodies and the TT epoch.
//
// Messages name the option and quote the offending text the way the CLI shows
// it (`--bodies "..."`, `--epoch "..."`), followed by what is wrong.
#include "swarmprop/force_model.hpp"

#include <erfa.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <string>
#include <system_error>

#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop {
namespace {

std::string quoted(std::string_view text) {
    std::string out;
    out.reserve(text.size() + 2);
    out += '"';
    out += text;
    out += '"';
    return out;
}

[[noreturn]] void throw_option_error(const char* option, std::string_view text,
                                     const std::string& what) {
    throw input_error(std::string(option) + " " + quoted(text) + ": " + what);
}

bool is_space(char c) noexcept { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) noexcept {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

char to_lower(char c) noexcept { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }

bool equals_ignore_case(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (to_lower(a[k]) != to_lower(b[k])) return false;
    return true;
}

bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

// Gregorian calendar (ERFA's eraCal2jd uses the proleptic Gregorian calendar).
bool is_leap_year(int y) noexcept { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) noexcept {
    static constexpr std::array<int, 12> days = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return m == 2 && is_leap_year(y) ? 29 : days[std::size_t(m - 1)];
}

}  // namespace

force_model parse_bodies(std::string_view text, force_model base) {
    if (trim(text).empty())
        throw_option_error("--bodies", text,
                           "empty list (expected earth, earth,moon, earth,sun or earth,moon,sun)");

    bool earth = false, moon = false, sun = false;
    std::string_view rest = text;
    int position = 0;
    while (true) {
        ++position;
        const std::size_t comma = rest.find(',');
        const std::string_view item = trim(rest.substr(0, comma));
        if (item.empty())
            throw_option_error("--bodies", text,
                               "empty body name at position " + std::to_string(position));
        bool* flag = nullptr;
        if (equals_ignore_case(item, "earth"))
            flag = &earth;
        else if (equals_ignore_case(item, "moon"))
            flag = &moon;
        else if (equals_ignore_case(item, "sun"))
            flag = &sun;
        else
            throw_option_error("--bodies", text,
                               "unknown body " + quoted(item) + " (known: earth, moon, sun)");
        if (*flag) throw_option_error("--bodies", text, quoted(item) + " is listed twice");
        *flag = true;
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    if (!earth) throw_option_error("--bodies", text, "earth (the central body) must be listed");

    base.moon = moon;
    base.sun = sun;
    return base;
}

std::string bodies_name(const force_model& model) {
    std::string name = "earth";
    if (model.moon) name += ",moon";
    if (model.sun) name += ",sun";
    return name;
}

// Grammar (strict ISO 8601 calendar form, fixed field widths):
//   YYYY-MM-DD [ T hh:mm [ :ss [ .f+ ] ] ] [ " TT" ]
// The value stored is TT. A trailing "Z" (UTC in ISO 8601, the scale element
// sets are dated in) is converted by ERFA's leap-second table (eraUtctai,
// eraTaitt): TT - UTC = 32.184 s + TAI - UTC, 69.184 s since 2017.
void set_epoch_iso(force_model& model, std::string_view iso_tt) {
    constexpr const char* expected = "expected YYYY-MM-DD or YYYY-MM-DDThh:mm[:ss[.fff]] (TT; with a trailing Z, UTC)";

    std::string_view s = iso_tt;
    // ISO 8601's "Z" marks UTC: converted through ERFA's leap seconds below.
    bool utc = false;
    if (s.size() >= 3 && s.substr(s.size() - 3) == " TT") {
        s.remove_suffix(3);
    } else if (!s.empty() && (s.back() == 'Z' || s.back() == 'z')) {
        s.remove_suffix(1);
        utc = true;
    }

    std::size_t pos = 0;
    // Reads exactly `width` digits at pos as an integer.
    const auto fixed_int = [&](std::size_t width, int& value) -> bool {
        if (pos + width > s.size()) return false;
        value = 0;
        for (std::size_t k = 0; k < width; ++k) {
            const char c = s[pos + k];
            if (!is_digit(c)) return false;
            value = value * 10 + (c - '0');
        }
        pos += width;
        return true;
    };
    const auto literal = [&](char c) -> bool {
        if (pos < s.size() && s[pos] == c) {
            ++pos;
            return true;
        }
        return false;
    };

    int year = 0, month = 0, day = 0, hour = 0, minute = 0, whole_second = 0;
    double second = 0.0;
    if (!(fixed_int(4, year) && literal('-') && fixed_int(2, month) && literal('-') &&
          fixed_int(2, day)))
        throw_option_error("--epoch", iso_tt, expected);
    if (pos < s.size()) {
        if (!(literal('T') && fixed_int(2, hour) && literal(':') && fixed_int(2, minute)))
            throw_option_error("--epoch", iso_tt, expected);
        if (pos < s.size()) {
            if (!(literal(':') && fixed_int(2, whole_second)))
                throw_option_error("--epoch", iso_tt, expected);
            second = whole_second;
            if (pos < s.size()) {
                // ".f+" : parse "0.fff" from the fraction digits (exact decimal
                // rounding by from_chars) and add the whole seconds.
                if (!literal('.') || pos == s.size())
                    throw_option_error("--epoch", iso_tt, expected);
                for (std::size_t k = pos; k < s.size(); ++k)
                    if (!is_digit(s[k])) throw_option_error("--epoch", iso_tt, expected);
                std::string fraction = "0.";
                fraction.append(s.substr(pos));
                double f = 0.0;
                const auto res =
                    std::from_chars(fraction.data(), fraction.data() + fraction.size(), f);
                if (res.ec != std::errc() || res.ptr != fraction.data() + fraction.size())
                    throw_option_error("--epoch", iso_tt, expected);
                second += f;
                pos = s.size();
            }
        }
    }

    if (month < 1 || month > 12)
        throw_option_error("--epoch", iso_tt,
                           "month " + std::to_string(month) + " out of range 1..12");
    const int month_days = days_in_month(year, month);
    if (day < 1 || day > month_days)
        throw_option_error("--epoch", iso_tt,
                           "day " + std::to_string(day) + " out of range 1.." +
                               std::to_string(month_days) + " for " + std::to_string(year) + "-" +
                               (month < 10 ? "0" : "") + std::to_string(month));
    if (hour > 23)
        throw_option_error("--epoch", iso_tt,
                           "hour " + std::to_string(hour) + " out of range 0..23");
    if (minute > 59)
        throw_option_error("--epoch", iso_tt,
                           "minute " + std::to_string(minute) + " out of range 0..59");
    // TT has no leap seconds: 60 is never a valid second; in UTC it is on
    // the last day of a leap second (eraDtf2d checks which days).
    if (whole_second > (utc ? 60 : 59))
        throw_option_error("--epoch", iso_tt,
                           "second " + std::to_string(whole_second) + " out of range 0.." + (utc ? "60" : "59"));

    // eraDtf2d (SOFA/ERFA): calendar date and time in the given scale to a
    // two-part JD, d1 = the JD of 0h of the day (ending in .5) and d2 = the
    // fraction of the day, so that the split keeps the full precision of the
    // time of day (J2000.0 = 2451544.5 + 0.5).
    double d1 = 0.0, d2 = 0.0;
    const int status = eraDtf2d(utc ? "UTC" : "TT", year, month, day, hour, minute, second, &d1, &d2);
    // UTC: status 1 is a year past ERFA's leap-second table (its last
    // TAI-UTC is used, as for every such date); 2 a second beyond the day
    // (60 where no leap second was).
    if (status != 0 && !(utc && status == 1))
        throw_option_error(
            "--epoch", iso_tt,
            std::string("not a valid ") + (utc ? "UTC" : "TT") + " date/time (eraDtf2d status " +
                std::to_string(status) + (status == 2 ? ": the second is beyond the end of that day" : "") + ")");
    if (utc) {
        // UTC -> TAI (ERFA's leap seconds; UTC begins in 1960) -> TT.
        // Before 1960 eraDat answers 0 s with a warning only: refused here.
        double tai1 = 0.0, tai2 = 0.0;
        if (year < 1960 || eraUtctai(d1, d2, &tai1, &tai2) < 0)
            throw_option_error("--epoch", iso_tt, "ERFA has no UTC for that date (UTC begins in 1960)");
        eraTaitt(tai1, tai2, &d1, &d2);
    }

    // Commit only after everything succeeded (strong exception guarantee).
    model.epoch_jd_tt1 = d1;
    model.epoch_jd_tt2 = d2;
}

// ERFA's eraEpv00 is meant for 1900-2100 (its documentation); outside it the
// Sun is extrapolated from series fitted to that span. JD (TT) limits:
bool ephemeris_covers(const force_model& model, double t_first, double t_last) noexcept {
    if (model.third_body_count() == 0) return true;
    constexpr double jd_1900 = 2415020.5;  // 1900-01-01T00:00 TT
    constexpr double jd_2100 = 2488069.5;  // 2100-01-01T00:00 TT
    const double epoch = model.epoch_jd_tt1 + model.epoch_jd_tt2;
    const double jd_first = epoch + std::min(t_first, t_last) / constants::seconds_per_day;
    const double jd_last = epoch + std::max(t_first, t_last) / constants::seconds_per_day;
    return !(jd_first < jd_1900 || jd_last > jd_2100);
}

}  // namespace swarmprop
