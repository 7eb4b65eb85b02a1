// Substep weights of the symplectic schemes SY2..SY8 (SPEC.md section 4):
// symmetric compositions of the second-order leapfrog,
//   S(h) = L(w_{m} h) ... L(w_1 h) L(w_0 h) L(w_1 h) ... L(w_{m} h),
// H. Yoshida (1990), "Construction of higher order symplectic integrators",
// Phys. Lett. A 150, 262-268. The arrays hold the substeps in execution
// order, so w[k] == w[M-1-k].
#pragma once

#include "schemes/tableau.hpp"

namespace swarmprop::schemes {

namespace yoshida_detail {

// 2^(1/3) written out because std::cbrt is not constexpr in C++20 (GCC 12).
// Digits from bc(1): e(l(2)/3) at scale 60; the literal rounds to the nearest
// double. The test checks its cube against 2.
inline constexpr double cube_root_of_two = 1.2599210498948731647672106072782283505702514647015;

// Triple-jump weights (Yoshida 1990; also Creutz & Gocksch 1989, Forest &
// Ruth 1990): the unique real solution of 2 w1 + w0 = 1 and
// 2 w1^3 + w0^3 = 0.
inline constexpr double sy4_w1 = 1.0 / (2.0 - cube_root_of_two);
inline constexpr double sy4_w0 = -cube_root_of_two / (2.0 - cube_root_of_two);

// Yoshida (1990) Table 1, solution A (sixth order, 7 substeps). Printed to
// 15 significant digits; w0 is not listed in the table and follows from the
// consistency condition w0 + 2 (w1 + w2 + w3) = 1.
inline constexpr double sy6_w1 = -0.117767998417887e1;
inline constexpr double sy6_w2 = 0.235573213359357e0;
inline constexpr double sy6_w3 = 0.784513610477560e0;
inline constexpr double sy6_w0 = 1.0 - 2.0 * (sy6_w1 + sy6_w2 + sy6_w3);

// Yoshida (1990) Table 2, solution C (eighth order, 15 substeps), 15
// significant digits as printed; w0 again from the consistency condition.
inline constexpr double sy8_w1 = 0.311790812418427e0;
inline constexpr double sy8_w2 = -0.155946803821447e1;
inline constexpr double sy8_w3 = -0.167896928259640e1;
inline constexpr double sy8_w4 = 0.166335809963315e1;
inline constexpr double sy8_w5 = -0.106458714789183e1;
inline constexpr double sy8_w6 = 0.136934946416871e1;
inline constexpr double sy8_w7 = 0.629030650210433e0;
inline constexpr double sy8_w0 = 1.0 - 2.0 * (sy8_w1 + sy8_w2 + sy8_w3 + sy8_w4 + sy8_w5 + sy8_w6 + sy8_w7);

}  // namespace yoshida_detail

// SY2: the plain leapfrog, one substep of the full step.
inline constexpr leapfrog_composition<1> sy2_composition = {{1.0}};

// SY4: Yoshida's fourth-order triple jump, w1 w0 w1.
inline constexpr leapfrog_composition<3> sy4_composition = {{
    yoshida_detail::sy4_w1,
    yoshida_detail::sy4_w0,
    yoshida_detail::sy4_w1,
}};

// SY6: Yoshida Table 1 solution A, w3 w2 w1 w0 w1 w2 w3.
inline constexpr leapfrog_composition<7> sy6_composition = {{
    yoshida_detail::sy6_w3,
    yoshida_detail::sy6_w2,
    yoshida_detail::sy6_w1,
    yoshida_detail::sy6_w0,
    yoshida_detail::sy6_w1,
    yoshida_detail::sy6_w2,
    yoshida_detail::sy6_w3,
}};

// SY8: Yoshida Table 2 solution C, w7 ... w1 w0 w1 ... w7.
inline constexpr leapfrog_composition<15> sy8_composition = {{
    yoshida_detail::sy8_w7,
    yoshida_detail::sy8_w6,
    yoshida_detail::sy8_w5,
    yoshida_detail::sy8_w4,
    yoshida_detail::sy8_w3,
    yoshida_detail::sy8_w2,
    yoshida_detail::sy8_w1,
    yoshida_detail::sy8_w0,
    yoshida_detail::sy8_w1,
    yoshida_detail::sy8_w2,
    yoshida_detail::sy8_w3,
    yoshida_detail::sy8_w4,
    yoshida_detail::sy8_w5,
    yoshida_detail::sy8_w6,
    yoshida_detail::sy8_w7,
}};

}  // namespace swarmprop::schemes
