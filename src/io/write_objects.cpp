// write_objects_csv / format_objects_csv: the CSV object writer.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_set>

#include "area_mass_checks.hpp"
#include "attitude_checks.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_text.hpp"
#include "io/object_columns.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/io.hpp"

namespace swarmprop {

namespace {

constexpr component written_components[] = {component::x,  component::y,  component::z,
                                            component::vx, component::vy, component::vz};

// Flushing every ~1 MiB keeps memory flat for a million objects while still
// writing in large blocks.
constexpr std::size_t flush_bytes = std::size_t{1} << 20;

void check_arguments(std::span<const std::string> ids, const swarm_state& state,
                     std::span<const named_column> extra_columns, std::span<const std::string> object_names) {
    if (ids.size() != state.size()) {
        throw input_error("write_objects_csv: " + std::to_string(ids.size()) + " ids for " +
                          std::to_string(state.size()) + " objects");
    }
    if (!object_names.empty() && object_names.size() != state.size()) {
        throw input_error("write_objects_csv: " + std::to_string(object_names.size()) + " names for " +
                          std::to_string(state.size()) + " objects");
    }
    for (std::size_t i = 0; i < object_names.size(); ++i) {
        if (object_names[i].find_first_of("\r\n") != std::string::npos) {
            throw input_error("write_objects_csv: the name of object " + std::to_string(i) +
                              " contains a line break");
        }
    }
    std::unordered_set<std::string> names;
    if (!object_names.empty()) names.emplace(detail::name_column_name);
    for (const std::string_view name : detail::written_state_columns) names.emplace(name);
    names.emplace(detail::status_column_name);
    names.emplace(detail::stabilised_steps_column_name);
    names.emplace(detail::event_time_column_name);
    if (state.has_attitude_arrays()) {
        for (const std::string_view name : detail::attitude_column_names) names.emplace(name);
    }
    if (state.has_area_mass_arrays()) {
        for (const std::string_view name : detail::area_mass_column_names) names.emplace(name);
    }
    for (const named_column& column : extra_columns) {
        if (column.name.empty()) throw input_error("write_objects_csv: an extra column has no name");
        if (!names.insert(column.name).second) {
            throw input_error("write_objects_csv: column '" + column.name + "' would appear twice");
        }
        if (column.values.size() != state.size()) {
            throw input_error("write_objects_csv: column '" + column.name + "' has " +
                              std::to_string(column.values.size()) + " values for " +
                              std::to_string(state.size()) + " objects");
        }
    }
    // The reader takes one line per record, so a line break inside an id would
    // produce a file that cannot be read back.
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (ids[i].empty())
            throw input_error("write_objects_csv: object " + std::to_string(i) + " has an empty id");
        if (ids[i].find_first_of("\r\n") != std::string::npos) {
            throw input_error("write_objects_csv: the id of object " + std::to_string(i) +
                              " contains a line break");
        }
    }
}

// A step count (held as a double, exact below 2^53) as an integer.
void append_count(std::string& buffer, double count) {
    char text[24];
    const auto end = std::to_chars(text, text + sizeof text, static_cast<std::uint64_t>(count)).ptr;
    buffer.append(text, end);
}

// A value that is not finite has no meaning as a state (an object SGP4
// refused holds NaN): an empty field, the files' "no value".
void append_value(std::string& buffer, double value) {
    if (std::isfinite(value)) detail::append_double(buffer, value);
}

// Produces the text in pieces; `sink(std::string_view)` receives each piece.
template <class Sink>
void emit_objects_csv(std::span<const std::string> ids, const swarm_state& state,
                      std::span<const named_column> extra_columns, double time_origin,
                      std::span<const std::string> names, Sink&& sink) {
    std::string buffer;
    buffer.reserve(flush_bytes + 4096);
    for (std::size_t c = 0; c < detail::written_state_columns.size(); ++c) {
        if (c > 0) buffer.push_back(',');
        buffer.append(detail::written_state_columns[c]);
        if (c == 0 && !names.empty()) {
            buffer.push_back(',');
            buffer.append(detail::name_column_name);
        }
    }
    const bool attitude = state.has_attitude_arrays();
    if (attitude) {
        for (const std::string_view name : detail::attitude_column_names) {
            buffer.push_back(',');
            buffer.append(name);
        }
    }
    const bool area_mass = state.has_area_mass_arrays();
    if (area_mass) {
        for (const std::string_view name : detail::area_mass_column_names) {
            buffer.push_back(',');
            buffer.append(name);
        }
    }
    for (const named_column& column : extra_columns) {
        buffer.push_back(',');
        detail::append_field(buffer, column.name);
    }
    buffer.push_back(',');
    buffer.append(detail::stabilised_steps_column_name);
    buffer.push_back(',');
    buffer.append(detail::status_column_name);
    buffer.push_back(',');
    buffer.append(detail::event_time_column_name);
    buffer.push_back('\n');

    for (std::size_t lane = 0; lane < ids.size(); ++lane) {
        detail::append_field(buffer, ids[lane]);
        if (!names.empty()) {
            buffer.push_back(',');
            // An empty name stays an empty field (append_field would quote it).
            if (!names[lane].empty()) detail::append_field(buffer, names[lane]);
        }
        for (const component c : written_components) {
            buffer.push_back(',');
            append_value(buffer, state.data(c)[lane]);
        }
        if (attitude) {
            // An object without attitude gets empty fields (the reader's "none").
            const bool has = state.has_attitude(lane);
            for (int c = 0; c < attitude_component_count; ++c) {
                buffer.push_back(',');
                if (has) append_value(buffer, state.data(static_cast<attitude_component>(c))[lane]);
            }
        }
        if (area_mass) {  // every object: 0 (no force) is a value the reader takes
            for (int c = 0; c < area_mass_component_count; ++c) {
                buffer.push_back(',');
                detail::append_double(buffer, state.data(static_cast<area_mass_component>(c))[lane]);
            }
        }
        for (const named_column& column : extra_columns) {
            buffer.push_back(',');
            append_value(buffer, column.values[lane]);
        }
        buffer.push_back(',');
        append_count(buffer, state.data(component::stabilised_steps)[lane]);
        buffer.push_back(',');
        buffer.append(lane_status_name(state.status(lane)));
        buffer.push_back(',');
        const double event = state.data(component::event_time)[lane];
        if (std::isfinite(event)) detail::append_double(buffer, event - time_origin);
        buffer.push_back('\n');
        if (buffer.size() >= flush_bytes) {
            sink(std::string_view(buffer));
            buffer.clear();
        }
    }
    if (!buffer.empty()) sink(std::string_view(buffer));
}

}  // namespace

std::string format_objects_csv(std::span<const std::string> ids, const swarm_state& state,
                               std::span<const named_column> extra_columns, double time_origin,
                               std::span<const std::string> names) {
    check_arguments(ids, state, extra_columns, names);
    std::string text;
    emit_objects_csv(ids, state, extra_columns, time_origin, names,
                     [&](std::string_view piece) { text.append(piece); });
    return text;
}

void write_objects_csv(const std::filesystem::path& path, std::span<const std::string> ids,
                       const swarm_state& state, std::span<const named_column> extra_columns,
                       double time_origin, std::span<const std::string> names) {
    check_arguments(ids, state, extra_columns, names);
    detail::atomic_file file(path);
    emit_objects_csv(ids, state, extra_columns, time_origin, names,
                     [&](std::string_view piece) { file.write(piece); });
    file.commit();
}

}  // namespace swarmprop
