// The columns of an object file the reader understands (internal).
//
// One table, so that adding columns (the rotational state of a later issue) is
// a matter of new rows here and a destination for them, not of new parsing code.
#pragma once

#include <array>
#include <string_view>

#include "swarmprop/state.hpp"

namespace swarmprop::detail {

inline constexpr std::string_view id_column_name = "id";
// Optional text: the object's name (an element set's OBJECT_NAME), carried
// from input to output; written right after `id`.
inline constexpr std::string_view name_column_name = "name";

struct numeric_column {
    std::string_view name;
    bool required;
    double default_value;  // used when an optional column is absent
    component target;      // where the value goes in swarm_state
};

inline constexpr std::array<numeric_column, 9> numeric_object_columns{{
    {"x", true, 0.0, component::x},
    {"y", true, 0.0, component::y},
    {"z", true, 0.0, component::z},
    {"vx", true, 0.0, component::vx},
    {"vy", true, 0.0, component::vy},
    {"vz", true, 0.0, component::vz},
    {"ax0", false, 0.0, component::ax0},
    {"ay0", false, 0.0, component::ay0},
    {"az0", false, 0.0, component::az0},
}};

// The columns write_objects_csv puts before any extra ones, in order. After
// the extra ones come stabilised_steps (steps taken in Encke mode) and status.
inline constexpr std::array<std::string_view, 7> written_state_columns{
    "id", "x", "y", "z", "vx", "vy", "vz"};
inline constexpr std::string_view stabilised_steps_column_name = "stabilised_steps";
inline constexpr std::string_view status_column_name = "status";
// Last: the event time of a lane that stopped with impact, empty for the others.
inline constexpr std::string_view event_time_column_name = "t_event";

}  // namespace swarmprop::detail
