// A spherical-harmonic gravity field read from an ICGEM .gfc file (SPEC
// section 8), internal. The geopotential evaluation (geopotential.hpp) takes
// it as it is: fully normalised coefficients, degree 0 and 1 zero.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

namespace swarmprop::detail {

struct gravity_field {
    double gm = 0.0;      // the file's earth_gravity_constant, m^3/s^2
    double radius = 0.0;  // the file's reference radius R, m
    int degree = 0;       // coefficients kept: degrees 0..degree (<= the file's max_degree)
    int file_max_degree = 0;
    // Fully normalised Cbar_nm, Sbar_nm in triangular order (index()); the
    // terms of degree 0 and 1 are zero whatever the file says (the central
    // term is the propagator's own mu_earth / r^2; degree 1 vanishes in a
    // geocentric frame), and so are terms the file does not list.
    std::vector<double> c;
    std::vector<double> s;

    static constexpr std::size_t index(int n, int m) noexcept {
        return std::size_t(n) * std::size_t(n + 1) / 2 + std::size_t(m);
    }
    double cbar(int n, int m) const noexcept { return c[index(n, m)]; }
    double sbar(int n, int m) const noexcept { return s[index(n, m)]; }
};

// Parses ICGEM text (`source` labels the messages, e.g. the path) and keeps
// the coefficients of degree <= `degree`. The header (everything before the
// line `end_of_head`) must give earth_gravity_constant (> 0), radius (> 0) and
// max_degree (>= `degree`); `norm`, when given, must be fully_normalized (the
// ICGEM format's default when absent); other header lines (free text,
// modelname, tide_system, errors, ...) are not read. After it: blank lines and
// `gfc n m C S [sigmaC [sigmaS]]` lines, 0 <= m <= n <= max_degree, each
// (n, m) once (checked up to `degree`: the lines beyond it are checked for
// their numbers only, not kept). Numbers may use a Fortran exponent (1.0D-06). Time-variable
// lines (gfct, trnd, asin, acos: ICGEM format 2.0) are refused rather than
// dropped, since dropping them would silently change the static field. Throws
// input_error "source:line: ..." naming the offending text.
gravity_field parse_gravity_field(std::string_view text, std::string_view source, int degree);

// The same for a file (its path labels the messages).
gravity_field read_gravity_field(const std::filesystem::path& path, int degree);

}  // namespace swarmprop::detail
