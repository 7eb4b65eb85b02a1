// TEME (the "true equator, mean equinox" frame SGP4 works in) to GCRS,
// through ERFA. Path (Vallado et al. 2006, section "Coordinate systems"):
//   TEME -> true of date: rotation about the true pole by the equation of
//     the equinoxes, IAU 1994 (eraEqeq94): TEME's x axis lies eqeq east of
//     the true equinox, since SGP4 measures from it with GMST (IAU 1982);
//   true of date -> GCRS: the transpose of the IAU 1976 precession / IAU 1980
//     nutation matrix (eraPnm80).
// No frame bias and no observed nutation corrections (dpsi, deps): TEME is
// defined by these models, and the IAU 1980 path's mean J2000 frame is GCRS
// to the 1980 model's accuracy (~0.02" bias, ~0.05" nutation; the test
// checks an independent IAU 2006/2000A path agrees to 0.1").
// UTC -> TT from ERFA's leap-second table (eraUtctai, eraTaitt).
#pragma once

#include <array>

namespace swarmprop::detail {

using vector3 = std::array<double, 3>;
using matrix3 = std::array<std::array<double, 3>, 3>;

// TT as a two-part Julian date from a two-part UTC one (ERFA's quasi-JD for
// leap-second days); false where ERFA refuses the date (a malformed JD).
// `dubious` (optional) is set before 1960 (no UTC yet: TAI - UTC taken as 0)
// and for dates past the table's end.
bool utc_to_tt(double utc1, double utc2, double& tt1, double& tt2, bool* dubious = nullptr);

// The rotation M with r_GCRS = M r_TEME at TT (tt1 + tt2).
matrix3 teme_to_gcrs_matrix(double tt1, double tt2);

vector3 rotate(const matrix3& m, const vector3& x);
vector3 rotate_transposed(const matrix3& m, const vector3& x);  // M^T x: GCRS -> TEME

struct gcrs_state {
    vector3 r{};  // km
    vector3 v{};  // km/s
    bool ok = false;
};

// An SGP4 state (TEME, km, km/s) at UTC (utc1 + utc2) in GCRS. The velocity
// is rotated by the same matrix: TEME's rotation relative to GCRS is
// precession-nutation, < 1e-11 rad/s, i.e. < 1e-7 km/s at GEO, far below
// SGP4's accuracy (Vallado et al. 2006 treat TEME as quasi-inertial too).
gcrs_state teme_to_gcrs(const vector3& r_teme, const vector3& v_teme, double utc1, double utc2);

}  // namespace swarmprop::detail
