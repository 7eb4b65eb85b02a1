// The population of `swarmprop study environment`: the default scenario's
// two kinds (scenario.hpp: a Walker shell and a breakup's fragments, with
// their area-to-mass ratios), scaled down, plus a few high area-to-mass
// debris objects in geostationary orbit, where radiation pressure matters.
#pragma once

#include <cstdint>

#include "study/environment_study.hpp"

namespace swarmprop::cli {

struct environment_population_parameters {
    int planes = 12;                // of the Walker shell (53 deg, 550 km, F = 1)
    int satellites_per_plane = 12;
    int fragments = 500;            // of the 800 km sun-synchronous breakup
    // Geostationary debris: circular, a = 42164.17 km (GM_E / n^2 with the
    // sidereal day), inclinations uniform in 0 .. 15 deg and nodes and
    // phases uniform, A/m log-uniform in 1 .. 10 m^2/kg, C_R 1.3: the
    // high area-to-mass population found in GEO surveys (Schildknecht,
    // "Optical surveys for space debris", Astron. Astrophys. Rev. 14 (2007)
    // 41-111: A/m of ~1 .. 10 m^2/kg and more, inclinations up to ~15 deg;
    // thought to be multi-layer insulation).
    int geo_debris = 48;
    double geo_area_mass_min = 1.0;   // m^2/kg
    double geo_area_mass_max = 10.0;  // m^2/kg
    std::uint64_t seed = 20240601;
};

// Kinds "walker-shell", "fragments", "geo-debris" (those with objects), in
// that order. Throws input_error for counts that give no population.
study::environment_population environment_population(const environment_population_parameters& parameters);

}  // namespace swarmprop::cli
