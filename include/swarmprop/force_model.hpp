// Which gravitating bodies act on the lanes, and the epoch that places the
// third bodies (SPEC section 1).
#pragma once

#include <string>
#include <string_view>

#include "swarmprop/export.hpp"

namespace swarmprop {

struct force_model {
    // The central body is always the Earth (point mass). Moon and Sun add
    // third-body terms with the indirect acceleration of the Earth.
    bool moon = true;
    bool sun = true;

    // Epoch of t = 0 as a two-part Julian date in TT (ERFA's convention:
    // any split, e.g. 2451545.0 + 0.25). ERFA's eraEpv00 nominally takes TDB;
    // TDB - TT stays below 2 ms, far below what moves the Moon measurably.
    double epoch_jd_tt1 = 2451545.0;
    double epoch_jd_tt2 = 0.0;

    int third_body_count() const noexcept { return int(moon) + int(sun); }
};

// Parses "earth", "earth,moon", "earth,sun", "earth,moon,sun" (any order,
// earth required; names are case-insensitive and may carry spaces around
// them). Sets moon/sun of `base` and returns it. Throws input_error naming the
// text, e.g. `--bodies "earth,mars": unknown body "mars" ...`.
SWARMPROP_API force_model parse_bodies(std::string_view text, force_model base = {});

// "earth,moon,sun" style name of the bodies in `model`.
SWARMPROP_API std::string bodies_name(const force_model& model);

// Parses an ISO-8601 epoch "YYYY-MM-DD", "YYYY-MM-DDTHH:MM[:SS[.fff]]" in TT
// (an optional trailing " TT" is accepted) or, with a trailing "Z" (ISO
// 8601's mark of UTC), in UTC - converted to TT through ERFA's leap seconds
// (UTC from 1960; second 60 only where a leap second was) - and stores it in
// model.epoch_jd_tt1/2 (TT: as ERFA's eraDtf2d splits it, JD of 0h and
// fraction of the day). Throws input_error naming the text and the field,
// e.g. `--epoch "2024-13-01": month 13 out of range 1..12`; the model is left
// unchanged then.
SWARMPROP_API void set_epoch_iso(force_model& model, std::string_view iso_tt);

// Whether the times t_first .. t_last (seconds after the epoch, either order)
// lie where the model's third-body positions are valid: 1900-01-01 to
// 2100-01-01 TT, the span ERFA's eraEpv00 is meant for. Always true for the
// two-body model (no ephemeris). propagator refuses runs outside it; callers
// can ask first and name their own options.
SWARMPROP_API bool ephemeris_covers(const force_model& model, double t_first, double t_last) noexcept;

}  // namespace swarmprop
