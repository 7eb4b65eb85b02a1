// Piecewise-exponential atmospheres (SPEC section 8), internal: a user's
// table file and the built-in `exponential` model of Vallado (2013).
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace swarmprop::detail {

struct exponential_layer {
    double base_height;  // h0_i, m above the WGS84 ellipsoid
    double base_density;  // rho0_i, kg/m^3
    double scale_height;  // H_i, m
};

// rho(h) = rho0_i exp(-(h - h0_i) / H_i) for h0_i <= h < h0_{i+1}; the first
// layer also serves below its h0, the last above its own (SPEC section 8).
// Layers strictly ascending in h0, H > 0, rho0 >= 0 (checked by the parser).
class exponential_atmosphere {
public:
    explicit exponential_atmosphere(std::vector<exponential_layer> layers) : m_layers(std::move(layers)) {}

    // kg/m^3 at geodetic height h (m).
    double density(double height) const noexcept;

    const std::vector<exponential_layer>& layers() const noexcept { return m_layers; }

private:
    std::vector<exponential_layer> m_layers;
};

// `--atmosphere exponential`: Vallado, D. A. (2013), "Fundamentals of
// Astrodynamics and Applications", 4th ed., Microcosm Press, Table 8-4
// ("Exponential Atmospheric Model"), 28 layers from 0 to 1000 km: U.S.
// Standard Atmosphere 1976 at 0 km, CIRA-72 from 25 km up. It is
// discontinuous at the layer boundaries (each layer's H is fitted on its
// own), by at most 0.14 % (tests/test_atmosphere.cpp measures it): the drag
// steps by that much when a lane crosses a boundary.
const exponential_atmosphere& vallado_atmosphere();

// A user's table: CSV (the object reader's CSV rules: comma-separated,
// quoting, LF or CRLF, blank lines skipped) whose header is exactly
// `h0_km,rho0_kg_m3,H_km`, then at least one row of three finite numbers,
// h0_km strictly ascending, rho0_kg_m3 >= 0, H_km > 0. Throws input_error
// "source:line: ..." naming the field.
exponential_atmosphere parse_atmosphere_table(std::string_view text, std::string_view source);
exponential_atmosphere read_atmosphere_table(const std::filesystem::path& path);

}  // namespace swarmprop::detail
