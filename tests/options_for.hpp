// Propagator options of the tests that set a method, a stabilisation mode and
// whether Moon and Sun act, on one thread (internal to the tests).
#pragma once

#include "swarmprop/propagator.hpp"

namespace swarmprop::test {

inline propagator_options options_for(method_id m, stabilise_mode mode, bool moon_and_sun) {
    propagator_options o;
    o.method = m;
    o.forces.moon = o.forces.sun = moon_and_sun;
    o.threads = 1;
    o.stabilise = mode;
    return o;
}

}  // namespace swarmprop::test
