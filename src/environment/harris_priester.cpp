#include "environment/harris_priester.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace swarmprop::detail {

namespace {

using hp_row = harris_priester_row;  // g/km^3 = 1e-12 kg/m^3

// Montenbruck & Gill (2000), Table 3.8, mean solar activity.
constexpr std::array<hp_row, 50> hp_table{{
    {100, 497400.0, 497400.0}, {120, 24900.0, 24900.0}, {130, 8377.0, 8710.0},  {140, 3899.0, 4059.0},
    {150, 2122.0, 2215.0},     {160, 1263.0, 1344.0},   {170, 800.8, 875.8},    {180, 528.3, 601.0},
    {190, 361.7, 429.7},       {200, 255.7, 316.2},     {210, 183.9, 239.6},    {220, 134.1, 185.3},
    {230, 99.49, 145.5},       {240, 74.88, 115.7},     {250, 57.09, 93.08},    {260, 44.03, 75.55},
    {270, 34.30, 61.82},       {280, 26.97, 50.95},     {290, 21.39, 42.26},    {300, 17.08, 35.26},
    {320, 10.99, 25.11},       {340, 7.214, 18.19},     {360, 4.824, 13.37},    {380, 3.274, 9.955},
    {400, 2.249, 7.492},       {420, 1.558, 5.684},     {440, 1.091, 4.355},    {460, 0.7701, 3.362},
    {480, 0.5474, 2.612},      {500, 0.3916, 2.042},    {520, 0.2819, 1.605},   {540, 0.2042, 1.267},
    {560, 0.1488, 1.005},      {580, 0.1092, 0.7997},   {600, 0.08070, 0.6390}, {620, 0.06012, 0.5123},
    {640, 0.04519, 0.4121},    {660, 0.03430, 0.3325},  {680, 0.02632, 0.2691}, {700, 0.02043, 0.2185},
    {720, 0.01607, 0.1779},    {740, 0.01281, 0.1452},  {760, 0.01036, 0.1190}, {780, 0.008496, 0.09776},
    {800, 0.007069, 0.08059},  {840, 0.004680, 0.05741}, {880, 0.003200, 0.04210}, {920, 0.002210, 0.03130},
    {960, 0.001560, 0.02360},  {1000, 0.001150, 0.01810},
}};

constexpr double g_per_km3 = 1e-12;  // kg/m^3

struct profile_pair {
    double minimum, maximum;
};

// M&G eq. (3.104)-(3.105): between rows i and i+1 each profile is exponential
// with the scale height H = (h_i - h_{i+1}) / ln(rho_{i+1} / rho_i), i.e.
// rho(h) = rho_i (rho_{i+1}/rho_i)^((h - h_i)/(h_{i+1} - h_i)).
profile_pair profiles(double height) noexcept {
    const double h_km = height * 1e-3;
    if (!(h_km > hp_table.front().h_km && h_km < hp_table.back().h_km)) return {0.0, 0.0};
    const auto it = std::upper_bound(hp_table.begin(), hp_table.end(), h_km,
                                     [](double h, const hp_row& r) { return h < r.h_km; });
    const hp_row& lo = *(it - 1);
    const hp_row& hi = *it;
    const double u = (h_km - lo.h_km) / (hi.h_km - lo.h_km);
    return {g_per_km3 * lo.rho_min * std::pow(hi.rho_min / lo.rho_min, u),
            g_per_km3 * lo.rho_max * std::pow(hi.rho_max / lo.rho_max, u)};
}

}  // namespace

std::span<const harris_priester_row> harris_priester_table() noexcept { return hp_table; }

double harris_priester_minimum(double height) noexcept { return profiles(height).minimum; }
double harris_priester_maximum(double height) noexcept { return profiles(height).maximum; }

double harris_priester_density(double height, const Eigen::Vector3d& r_itrs, const Eigen::Vector3d& sun_itrs,
                               double exponent) noexcept {
    const profile_pair p = profiles(height);
    if (p.maximum == 0.0) return 0.0;
    constexpr double lag = harris_priester_lag_deg * std::numbers::pi / 180.0;
    const double cl = std::cos(lag), sl = std::sin(lag);
    const Eigen::Vector3d sun = sun_itrs.normalized();
    const Eigen::Vector3d apex(cl * sun.x() - sl * sun.y(), sl * sun.x() + cl * sun.y(), sun.z());
    // M&G eq. (3.106): cos^n(psi/2) = (1/2 + cos(psi)/2)^(n/2).
    const double cos_psi = r_itrs.normalized().dot(apex);
    const double half = std::clamp(0.5 + 0.5 * cos_psi, 0.0, 1.0);
    return p.minimum + (p.maximum - p.minimum) * std::pow(half, 0.5 * exponent);
}

}  // namespace swarmprop::detail
