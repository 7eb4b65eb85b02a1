// The near-Earth environment of issue 20 (SPEC section 8): which forces beyond
// the technote's point masses act, and their models (propagator_options::
// environment), all evaluated per lane by the kernels: the geopotential,
// drag with its atmosphere, solar radiation pressure, and decay (README
// "Drag, radiation pressure, decay").
//
// Per-object quantities are not options but lane data (columns of the object
// CSV, arrays of swarm_state): cd_area_mass = C_D A / m and cr_area_mass =
// C_R A / m, m^2/kg, 0 or absent = no drag / no radiation pressure.
#pragma once

#include <string>

#include "swarmprop/export.hpp"

namespace swarmprop {

enum class atmosphere_model {
    off,              // no drag (the default: the technote's model)
    exponential,      // Vallado (2013), Table 8-4, piecewise exponential, 0..1000 km
    harris_priester,  // Montenbruck & Gill (2000), Table 3.8, with the diurnal bulge
    table,            // a user's h0_km,rho0_kg_m3,H_km file: atmosphere_table_path
};

// The highest geopotential degree the propagator evaluates (the kernels keep
// per-lane columns of V, W of this size on the stack).
inline constexpr int max_geopotential_degree = 120;

struct environment_options {
    // Degree and order N of the geopotential (`--geopotential N`); 0 = the
    // point-mass Earth of today; 1 is the same as 0 (no degree-1 term).
    int geopotential_degree = 0;
    // ICGEM .gfc file of the coefficients (`--gravity-model FILE`); empty =
    // default_gravity_model_path(), the shipped EGM2008 to degree 90.
    std::string gravity_model_path;

    // `--atmosphere off|exponential|harris-priester|FILE`.
    atmosphere_model atmosphere = atmosphere_model::off;
    std::string atmosphere_table_path;  // with atmosphere_model::table
    // Harris-Priester's cos^n(psi/2) exponent: 2 (low inclination), 4 or 6
    // (polar) from the CLI; the propagator takes any even whole number 2 .. 12.
    double harris_priester_exponent = 6.0;

    // `--decay-altitude H`: with an atmosphere, a lane whose geodetic height
    // at a step's end is below it (metres) stops with status `decayed`.
    double decay_altitude = 100000.0;
};

// The shipped EGM2008 (degree 90) file: share/swarmprop/EGM2008_90.gfc
// beside the library's lib/ directory (wherever the installation was put),
// else under the configured install prefix, else data/EGM2008_90.gfc of the
// source tree the library was built from (a build tree), else the installed
// path (which the reader's error then names). The last two are compiled in
// (SWARMPROP_DATA_INSTALL_DIR, SWARMPROP_DATA_SOURCE_DIR).
SWARMPROP_API std::string default_gravity_model_path();

// What a gravity-model file holds (its header, checked as the propagator
// checks it: every coefficient line is read for its numbers). Throws
// input_error "path:line: ..." for an unreadable or malformed file.
struct gravity_model_info {
    std::string path;
    double gm = 0.0;      // m^3/s^2
    double radius = 0.0;  // m
    int max_degree = 0;
};
SWARMPROP_API gravity_model_info read_gravity_model_info(const std::string& path);

// "point mass" or "geopotential NxN (FILE)".
SWARMPROP_API std::string gravity_model_name(const environment_options& environment);

}  // namespace swarmprop
