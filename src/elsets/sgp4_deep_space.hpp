// SDP4's deep-space part (STR#3 section 10 "DEEP", as restructured and
// corrected in Rev06: dscom, dsinit, dspace, dpper). Internal to the model.
#pragma once

#include "elsets/sgp4.hpp"

namespace swarmprop::detail {

// The geometry of the Sun's and the Moon's orbits relative to the satellite's
// at the epoch (Rev06 "dscom"): the s and z coefficients of the lunar-solar
// perturbation series; ss*/sz* are the solar, s*/z* the lunar ones.
struct lunisolar_geometry {
    double sinim, cosim, emsq;
    double s1, s2, s3, s4, s5, ss1, ss2, ss3, ss4, ss5;
    double sz1, sz3, sz11, sz13, sz21, sz23, sz31, sz33;
    double z1, z3, z11, z13, z21, z23, z31, z33;
};

// Fills the long-period coefficients of `ds` and returns the geometry that
// deep_space_init needs. `epoch_1950`: days since 1950 Jan 0.0.
lunisolar_geometry lunisolar_terms(double epoch_1950, double ecco, double argpo, double inclo, double nodeo,
                                   double no, sgp4_deep_space& ds);

// Secular rates and resonance coefficients (Rev06 "dsinit", at t = 0).
void deep_space_init(sgp4_model& model, const lunisolar_geometry& g);

// Secular lunar-solar effects and the resonance integration to t minutes
// (Rev06 "dspace"): updates the mean elements in place.
void deep_space_secular(const sgp4_model& model, double t, double& em, double& argpm, double& inclm, double& mm,
                        double& nodem, double& nm);

// Lunar-solar long-period periodics at t minutes (Rev06 "dpper", init = 'n',
// improved mode), with the Lyddane form below 0.2 rad inclination.
void deep_space_periodics(const sgp4_deep_space& ds, double t, double& ep, double& inclp, double& nodep,
                          double& argpp, double& mp);

}  // namespace swarmprop::detail
