// The default scenario: a Walker-delta constellation shell plus the debris
// cloud of a breakup in a sun-synchronous orbit, with area-to-mass ratios per
// object kind (data/README.md documents it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarmprop/state.hpp"

namespace swarmprop::cli {

struct scenario_parameters {
    // Walker delta i: T/P/F = 53 deg: 1584/72/1 at 550 km, the published
    // layout of the first Starlink shell: a large constellation's typical
    // count and spread of planes.
    int planes = 72;
    int satellites_per_plane = 22;
    int phasing = 1;  // F: relative phase between adjacent planes, in units of 360/T deg
    double shell_altitude_m = 550e3;
    double shell_inclination_deg = 53.0;

    // Breakup of a parent in a circular 800 km sun-synchronous orbit (98.6 deg
    // is the sun-synchronous inclination near that height). The fragments get
    // isotropic delta-v, each Cartesian component normal with sigma (so the
    // magnitude is Maxwell distributed, mean 1.6 sigma ~ 32 m/s), and drift on
    // two-body orbits from the breakup to the scenario epoch, which spreads the
    // cloud along the parent's orbit as a real one would be spread.
    int fragments = 2000;
    double parent_altitude_m = 800e3;
    double parent_inclination_deg = 98.6;
    double parent_raan_deg = 30.0;
    double parent_latitude_argument_deg = 45.0;  // argument of latitude at breakup
    double delta_v_sigma_mps = 20.0;
    double delta_v_max_mps = 150.0;          // draws above are redrawn (no outliers)
    double breakup_before_epoch_s = 3.0 * 3600.0;
    double min_perigee_altitude_m = 200e3;   // draws below are redrawn: the default run must not impact

    // Area-to-mass ratios (the cd_area_mass = C_D A/m and cr_area_mass =
    // C_R A/m columns, SPEC section 8), per object kind. Typical published
    // values, not any particular object's (README, "Default scenario"):
    // - C_D = 2.2, the conventional drag coefficient of a satellite in
    //   free-molecular flow (Cook 1965; Vallado 2013, sec. 8.6.2; Montenbruck
    //   & Gill 2000, sec. 3.5.2: "typically 1.5 .. 3.0", 2.0 .. 2.3 usual);
    // - C_R = 1 + epsilon, 1 for an absorbing and 2 for a specularly
    //   reflecting surface (Montenbruck & Gill 2000, sec. 3.4.1); 1.3 is a
    //   typical mean of solar arrays and multi-layer insulation;
    // - intact LEO satellites: A/m ~ 0.01 .. 0.02 m^2/kg (e.g. a ~260 kg
    //   Starlink v1.0 with a few m^2 of mean cross-section); 0.015 here;
    // - breakup fragments of catalogued size: A/m ~ 0.02 .. 0.1 m^2/kg, the
    //   bulk of the NASA Standard Breakup Model's distribution for > 10 cm
    //   fragments (Johnson, Krisko, Liou & Anz-Meador 2001, Adv. Space Res.
    //   28(9)); drawn log-uniform in that range, one draw per fragment from
    //   a stream of its own (seed ^ area_mass_stream), so that the
    //   positions do not depend on it.
    double drag_coefficient = 2.2;
    double radiation_pressure_coefficient = 1.3;
    double satellite_area_mass = 0.015;     // m^2/kg
    double fragment_area_mass_min = 0.02;   // m^2/kg
    double fragment_area_mass_max = 0.1;    // m^2/kg

    std::uint64_t seed = 20240601;
};

// XORed into the seed for the fragments' area-to-mass draws.
inline constexpr std::uint64_t area_mass_stream = 0xa4ea2a55ULL;

struct scenario {
    std::vector<std::string> ids;
    swarm_state state;
};

// Deterministic for given parameters (see splitmix64.hpp for the only caveat).
// Altitudes are above constants::earth_mean_radius, the radius at which the
// propagator declares an impact. Throws input_error for parameters that admit
// no scenario (e.g. a perigee bound the fragments cannot meet).
scenario generate_scenario(const scenario_parameters& parameters);

}  // namespace swarmprop::cli
