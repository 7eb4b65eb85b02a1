// The near-Earth environment of issue 20 (SPEC section 8): which forces beyond
// the technote's point masses act, and their models. A proposal of the public
// contract, not yet consumed by `propagator` (the kernels do not evaluate
// these forces yet): nothing here changes a propagation today.
//
// Per-object quantities are not options but lane data (columns of the object
// CSV, arrays of swarm_state): cd_area_mass = C_D A / m and cr_area_mass =
// C_R A / m, m^2/kg, 0 or absent = no drag / no radiation pressure.
#pragma once

#include <string>

namespace swarmprop {

enum class atmosphere_model {
    off,              // no drag (the default: the technote's model)
    exponential,      // Vallado (2013), Table 8-4, piecewise exponential, 0..1000 km
    harris_priester,  // Montenbruck & Gill (2000), Table 3.8, with the diurnal bulge
    table,            // a user's h0_km,rho0_kg_m3,H_km file: atmosphere_table_path
};

struct environment_options {
    // Degree and order N of the geopotential (`--geopotential N`); 0 = the
    // point-mass Earth of today; 1 is the same as 0 (no degree-1 term).
    int geopotential_degree = 0;
    // ICGEM .gfc file of the coefficients (`--gravity-model FILE`); empty =
    // the shipped EGM2008 to degree 90 (data/EGM2008_90.gfc).
    std::string gravity_model_path;

    // `--atmosphere off|exponential|harris-priester|FILE`.
    atmosphere_model atmosphere = atmosphere_model::off;
    std::string atmosphere_table_path;  // with atmosphere_model::table
    // Harris-Priester's cos^n(psi/2) exponent: 2 (low inclination) .. 6 (polar).
    double harris_priester_exponent = 6.0;

    // `--decay-altitude H`: a lane whose geodetic height falls below it
    // (metres) stops with status `decayed`.
    double decay_altitude = 100000.0;
};

}  // namespace swarmprop
