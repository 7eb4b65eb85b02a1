// The contract between the driver (src/propagator.cpp) and the per-ISA kernels.
// Plain data and function pointers only: no xsimd or TBB types cross it.
#pragma once

#include <cstddef>

#include "swarmprop/lane_status.hpp"
#include "swarmprop/methods.hpp"

namespace swarmprop::kernels {

inline constexpr int max_third_bodies = 2;

// The highest geopotential degree the kernels evaluate: their per-lane V-W
// columns live on the stack, (max + 2) entries each (geopotential_lanes.hpp).
// The same as swarmprop::max_geopotential_degree (propagator.cpp checks).
inline constexpr int max_geopotential_degree = 120;

// The spherical-harmonic field of SPEC section 8 as the kernels read it: the
// coefficients and the V-W recursion's factors, precomputed once per run by
// detail::geopotential (src/environment/geopotential.*, whose formulas and
// triangular layout, index(n, m) = n (n + 1)/2 + m, they are). Owned by the
// driver; the arrays outlive every block that points at them.
struct geopotential_field {
    int degree;     // N >= 2 (a field of degree 0 or 1 is not passed at all)
    double gm;      // the field's GM, m^3/s^2
    double radius;  // its reference radius R, m
    const double* c;  // Cbar_nm, n <= N
    const double* s;  // Sbar_nm, n <= N
    const double* a;  // recursion factors a_nm, b_nm, n <= N + 1
    const double* b;
    const double* d;  // sectoral factors d_m, m <= N + 1
    const double* f_minus;  // acceleration factors, n <= N
    const double* f_plus;
    const double* f_z;
};

// Everything that is common to all lanes at one force-evaluation time, computed
// once per stage by the driver: third-body positions and GM, and each body's
// acceleration of the central body (the indirect term of SPEC section 1).
struct stage_bodies {
    double position[max_third_bodies][3];  // geocentric, m
    double mu[max_third_bodies];           // m^3/s^2
    double indirect[max_third_bodies][3];  // mu_b r_b / |r_b|^3, m/s^2
    double distance[max_third_bodies];     // |r_b|, m
    // The geopotential (SPEC section 8), null when off (N < 2): the run's
    // field, the same pointer in every stage (here so that the force
    // functors, which see only their stage, reach it), and the GCRS -> ITRS
    // rotation at this stage's time, r_itrs = rotation r_gcrs (row-major).
    const geopotential_field* geopotential;
    double rotation[3][3];
};

// Views of swarm_state's attitude arrays (SPEC section 5).
struct attitude_arrays {
    double* q[4];              // qw, qx, qy, qz (body to inertial)
    double* omega[3];          // wx, wy, wz (rad/s, body axes)
    const double* inertia[3];  // I1, I2, I3 (kg m^2); I1 = 0: the lane has no attitude
    const double* torque[3];   // tau0 (N m, body axes)
    const double* damping;     // N m s
};

// Views of the swarm_state arrays (all padded_size() long, 64-byte aligned).
struct lane_arrays {
    double* x;
    double* y;
    double* z;
    double* vx;
    double* vy;
    double* vz;
    const double* ax0;
    const double* ay0;
    const double* az0;
    double* stabilised_steps;  // steps taken in stabilised (Encke) mode, counted up
    double* event_time;        // when a lane that stopped with impact met the surface (s), else untouched
    lane_status* status;
    // The rotational state; all null when the state has no attitude arrays
    // (then the attitude kernels are not called).
    attitude_arrays attitude{};
};

// propagator_options' stabilisation mode, as plain data.
enum class stabilise_mode_code : int { off = 0, automatic = 1, always = 2 };

// A run of steps whose stage data is known in advance: a tile keeps its lanes
// in registers for all of them.
struct step_block {
    const stage_bodies* stages;  // n_steps * evaluations_per_step, step-major
    const double* h;             // step lengths, n_steps
    std::size_t n_steps;
    double mu_central;        // m^3/s^2
    double impact_radius_sq;  // m^2: a lane closer than this has hit the body
    stabilise_mode_code stabilise;
    double stabilise_threshold;  // fraction of an orbit per step beyond which a lane is stabilised
    bool gravity_gradient;       // attitude lanes feel the gravity-gradient torque
    const double* t;             // start time of each step, n_steps (s): the impacts' event times
    double impact_radius;        // m, sqrt(impact_radius_sq)
};

// The time, within [0, h] (h of either sign), at which the two-body conic of
// the state (r, v) first comes down to `radius` from above: 0 for a state
// already at or inside it, NaN when the conic does not reach it within h.
// Defined in the library (src/surface_crossing.cpp), in scalar code with
// libm: called per lane only for the rare lanes whose conic's periapsis lies
// below the surface (and for those that stop with impact), so the kernels of
// every ISA call the same function with the same arguments.
double surface_crossing_time(const double (&r)[3], const double (&v)[3], double mu, double radius,
                             double h) noexcept;

// Advances lanes [begin, end) (multiples of the batch width) through the block.
// Returns how many lanes left status ok. Never throws.
using block_kernel = std::size_t (*)(const lane_arrays& lanes, std::size_t begin, std::size_t end,
                                     const step_block& block) noexcept;

struct kernel_table {
    std::size_t batch_lanes;                               // SIMD width in doubles
    block_kernel run[method_count][max_third_bodies + 1];  // [method][third-body count]
    // The general kernels: the rotational state advanced too (SPEC section 5)
    // for states with attitude arrays (batches without an attitude lane skip
    // it), and the environment's forces (SPEC section 8) when the stage data
    // carry them. `run` has neither, not even their run-time tests.
    block_kernel run_general[method_count][max_third_bodies + 1];
    // The kernels' geopotential acceleration (GCRS, m/s^2) of positions
    // x, y, z (GCRS, m), lanes [0, n), n a multiple of batch_lanes, arrays
    // 64-byte aligned; st.geopotential non-null. The very code the force
    // functors run, for the tests and benchmarks.
    void (*geopotential_acceleration)(const stage_bodies& st, const double* x, const double* y, const double* z,
                                      double* ax, double* ay, double* az, std::size_t n) noexcept;
};

// One per ISA whose kernels are built, defined in the TU generated from
// kernels/isa_table.cpp.in (cmake/swarmprop_kernels.cmake).
const kernel_table& kernel_table_scalar() noexcept;
const kernel_table& kernel_table_sse2() noexcept;
const kernel_table& kernel_table_avx2() noexcept;
const kernel_table& kernel_table_avx512() noexcept;

}  // namespace swarmprop::kernels
