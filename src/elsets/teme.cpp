// TEME -> GCRS through ERFA (the path and its justification: teme.hpp).
#include "elsets/teme.hpp"

#include <erfa.h>

namespace swarmprop::detail {

bool utc_to_tt(double utc1, double utc2, double& tt1, double& tt2, bool* dubious) {
    double tai1 = 0.0, tai2 = 0.0;
    const int status = eraUtctai(utc1, utc2, &tai1, &tai2);
    if (status < 0) return false;
    if (dubious) *dubious = status == 1;
    eraTaitt(tai1, tai2, &tt1, &tt2);
    return true;
}

matrix3 teme_to_gcrs_matrix(double tt1, double tt2) {
    // GCRS (mean J2000) -> true of date, IAU 1976/1980.
    double npb[3][3];
    eraPnm80(tt1, tt2, npb);
    // TEME -> true of date: eraRz rotates the frame, so -eqeq turns a TEME
    // vector's right ascension up by eqeq (TEME x axis = true equinox + eqeq).
    // eraEqeq94 takes TDB; TT differs by < 2 ms, i.e. < 1e-12 rad here.
    double teme_to_tod[3][3];
    eraIr(teme_to_tod);
    eraRz(-eraEqeq94(tt1, tt2), teme_to_tod);
    double tod_to_gcrs[3][3];
    eraTr(npb, tod_to_gcrs);
    double m[3][3];
    eraRxr(tod_to_gcrs, teme_to_tod, m);
    matrix3 out{};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out[i][j] = m[i][j];
    }
    return out;
}

vector3 rotate(const matrix3& m, const vector3& x) {
    vector3 y{};
    for (int i = 0; i < 3; ++i) y[i] = m[i][0] * x[0] + m[i][1] * x[1] + m[i][2] * x[2];
    return y;
}

vector3 rotate_transposed(const matrix3& m, const vector3& x) {
    vector3 y{};
    for (int i = 0; i < 3; ++i) y[i] = m[0][i] * x[0] + m[1][i] * x[1] + m[2][i] * x[2];
    return y;
}

gcrs_state teme_to_gcrs(const vector3& r_teme, const vector3& v_teme, double utc1, double utc2) {
    gcrs_state out;
    double tt1 = 0.0, tt2 = 0.0;
    if (!utc_to_tt(utc1, utc2, tt1, tt2)) return out;
    const matrix3 m = teme_to_gcrs_matrix(tt1, tt2);
    out.r = rotate(m, r_teme);
    out.v = rotate(m, v_teme);
    out.ok = true;
    return out;
}

}  // namespace swarmprop::detail
