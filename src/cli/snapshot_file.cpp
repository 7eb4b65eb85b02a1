#include "cli/snapshot_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <span>
#include <string_view>
#include <system_error>

#include "cli/checksum64.hpp"
#include "io/atomic_file.hpp"
#include "source_id.hpp"
#include "swarmprop/errors.hpp"

#ifndef SWARMPROP_VERSION_TEXT
#error "SWARMPROP_VERSION_TEXT (CMake's PROJECT_VERSION) must be defined"
#endif

namespace swarmprop::cli {

namespace {

// The layout (README, "Checkpoint and resume"): magic, u32 format version,
// u32 zero, u64 payload size P, P payload bytes, u64 checksum64 of all bytes
// before it. Numbers are little-endian, doubles IEEE 754 binary64 (their exact
// bits: the resumed run must compute with the very same values), texts a u32
// length and their bytes.
constexpr std::string_view magic = "SWARMCKP";
constexpr std::size_t header_bytes = 24;
constexpr std::size_t trailer_bytes = 8;

// The first pass counts the payload's bytes (the header announces them, so
// that a truncated file says so); the second writes them. One description of
// the layout (encode) serves both.
struct size_sink {
    std::uint64_t bytes = 0;
    void put(std::string_view b) { bytes += b.size(); }
};

// Into the file and the checksum; small fields are gathered, the large
// arrays go straight from the state (no second copy of a 0.2 GB state).
struct file_sink {
    detail::atomic_file& file;
    checksum64& sum;
    std::string buffer{};
    void put(std::string_view b) {
        sum.update(b);
        if (b.size() >= (std::size_t(1) << 16)) {
            flush();
            file.write(b);
            return;
        }
        buffer.append(b);
        if (buffer.size() >= (std::size_t(1) << 20)) flush();
    }
    void flush() {
        file.write(buffer);
        buffer.clear();
    }
};

template <class Sink>
struct encoder {
    Sink& sink;
    template <class T>
    void raw(const T& v) {
        sink.put({reinterpret_cast<const char*>(&v), sizeof v});
    }
    void u8(bool v) { raw(std::uint8_t(v ? 1 : 0)); }
    void u32(std::uint32_t v) { raw(v); }
    void u64(std::uint64_t v) { raw(v); }
    void f64(double v) { raw(v); }
    void text(std::string_view s) {
        u32(std::uint32_t(s.size()));
        sink.put(s);
    }
    void doubles(std::span<const double> v) { sink.put({reinterpret_cast<const char*>(v.data()), v.size() * 8}); }
};

template <class Sink>
void encode(encoder<Sink>& e, const run_snapshot& s) {
    e.text(s.swarmprop_version);
    const snapshot_run& r = s.run;
    e.text(r.method);
    e.f64(r.step);
    e.f64(r.duration);
    e.text(r.epoch_text);
    e.f64(r.epoch_jd_tt1);
    e.f64(r.epoch_jd_tt2);
    e.u8(r.moon);
    e.u8(r.sun);
    e.text(r.stabilise);
    e.f64(r.stabilise_threshold);
    e.u8(r.gravity_gradient);
    e.text(r.isa);
    e.f64(r.checkpoint_every);
    e.text(r.input_path);
    e.u64(r.input_bytes);
    e.u64(r.input_checksum);
    e.u64(r.geopotential_degree);
    e.text(r.gravity_model_path);
    e.u64(r.gravity_model_bytes);
    e.u64(r.gravity_model_checksum);
    e.text(r.atmosphere);
    e.text(r.atmosphere_table_path);
    e.u64(r.atmosphere_table_bytes);
    e.u64(r.atmosphere_table_checksum);
    e.f64(r.harris_priester_exponent);
    e.f64(r.decay_altitude);
    e.u64(s.steps_done);
    e.u64(s.steps_total);
    e.u64(s.lanes_failed);

    const object_table& t = s.objects;
    const swarm_state& state = t.state;
    e.u64(state.size());
    e.u8(state.has_attitude_arrays());
    e.u8(state.has_area_mass_arrays());
    e.u32(std::uint32_t(t.ignored_columns.size()));
    for (const std::string& name : t.ignored_columns) e.text(name);
    for (const std::string& id : t.ids) e.text(id);
    for (const std::size_t line : t.source_lines) e.u64(line);
    // Format 2: the names (element-set inputs), so that a resumed run writes them.
    e.u8(!t.names.empty());
    for (const std::string& name : t.names) e.text(name);
    for (int c = 0; c < component_count; ++c) e.doubles(state.values(static_cast<component>(c)));
    if (state.has_attitude_arrays())
        for (int c = 0; c < attitude_component_count; ++c) e.doubles(state.values(static_cast<attitude_component>(c)));
    if (state.has_area_mass_arrays())
        for (int c = 0; c < area_mass_component_count; ++c)
            e.doubles(state.values(static_cast<area_mass_component>(c)));
    e.sink.put({reinterpret_cast<const char*>(state.status_data()), state.size()});
}

class decoder {
public:
    decoder(std::string_view payload, std::string where) : m_rest(payload), m_where(std::move(where)) {}

    template <class T>
    T raw(const char* what) {
        T v;
        std::memcpy(&v, take(sizeof v, what).data(), sizeof v);
        return v;
    }
    bool u8(const char* what) {
        const auto v = raw<std::uint8_t>(what);
        if (v > 1) fail(std::string(what) + " is " + std::to_string(v) + ", not 0 or 1");
        return v == 1;
    }
    std::uint64_t u64(const char* what) { return raw<std::uint64_t>(what); }
    double f64(const char* what) { return raw<double>(what); }
    std::string text(const char* what) { return std::string(take(raw<std::uint32_t>(what), what)); }
    void doubles(std::span<double> out, const char* what) {
        std::memcpy(out.data(), take(out.size() * 8, what).data(), out.size() * 8);
    }
    std::string_view take(std::uint64_t n, const char* what) {
        if (n > m_rest.size()) fail(std::string("the payload ends inside ") + what);
        const std::string_view part = m_rest.substr(0, std::size_t(n));
        m_rest.remove_prefix(std::size_t(n));
        return part;
    }
    std::size_t left() const noexcept { return m_rest.size(); }
    [[noreturn]] void fail(const std::string& what) const { throw input_error(m_where + what); }

private:
    std::string_view m_rest;
    std::string m_where;
};

void decode(decoder& d, run_snapshot& s) {
    snapshot_run& r = s.run;
    r.method = d.text("the method");
    r.step = d.f64("the step");
    r.duration = d.f64("the duration");
    r.epoch_text = d.text("the epoch");
    r.epoch_jd_tt1 = d.f64("the epoch");
    r.epoch_jd_tt2 = d.f64("the epoch");
    r.moon = d.u8("the Moon flag");
    r.sun = d.u8("the Sun flag");
    r.stabilise = d.text("the stabilisation mode");
    r.stabilise_threshold = d.f64("the stabilisation threshold");
    r.gravity_gradient = d.u8("the gravity-gradient flag");
    r.isa = d.text("the ISA");
    r.checkpoint_every = d.f64("the checkpoint interval");
    r.input_path = d.text("the input path");
    r.input_bytes = d.u64("the input size");
    r.input_checksum = d.u64("the input checksum");
    r.geopotential_degree = d.u64("the geopotential degree");
    r.gravity_model_path = d.text("the gravity model path");
    r.gravity_model_bytes = d.u64("the gravity model size");
    r.gravity_model_checksum = d.u64("the gravity model checksum");
    r.atmosphere = d.text("the atmosphere");
    r.atmosphere_table_path = d.text("the atmosphere table path");
    r.atmosphere_table_bytes = d.u64("the atmosphere table size");
    r.atmosphere_table_checksum = d.u64("the atmosphere table checksum");
    r.harris_priester_exponent = d.f64("the Harris-Priester exponent");
    r.decay_altitude = d.f64("the decay altitude");
    s.steps_done = d.u64("the step reached");
    s.steps_total = d.u64("the step count");
    s.lanes_failed = d.u64("the failed-lane count");
    if (s.steps_done > s.steps_total)
        d.fail("step reached " + std::to_string(s.steps_done) + " is beyond the run's " +
               std::to_string(s.steps_total) + " steps");

    const std::uint64_t n = d.u64("the object count");
    // Each object takes at least 4 + 8 + 80 + 1 bytes: a count beyond what is
    // left is damage, not a reason to allocate terabytes.
    if (n > d.left() / 93) d.fail("object count " + std::to_string(n) + " does not fit the file's size");
    const bool attitude = d.u8("the attitude flag");
    const bool area_mass = d.u8("the area-to-mass flag");
    object_table& t = s.objects;
    const auto ignored = d.raw<std::uint32_t>("the ignored columns");
    if (ignored > d.left() / 4) d.fail("ignored column count " + std::to_string(ignored) + " does not fit the file");
    for (std::uint32_t i = 0; i < ignored; ++i) t.ignored_columns.push_back(d.text("the ignored columns"));
    t.ids.reserve(std::size_t(n));
    for (std::uint64_t i = 0; i < n; ++i) t.ids.push_back(d.text("the object ids"));
    t.source_lines.reserve(std::size_t(n));
    for (std::uint64_t i = 0; i < n; ++i) t.source_lines.push_back(std::size_t(d.u64("the input lines")));
    if (d.u8("the names flag")) {
        t.names.reserve(std::size_t(n));
        for (std::uint64_t i = 0; i < n; ++i) t.names.push_back(d.text("the object names"));
    }
    t.state = swarm_state(std::size_t(n));
    for (int c = 0; c < component_count; ++c) d.doubles(t.state.values(static_cast<component>(c)), "the state arrays");
    if (attitude) {
        t.state.enable_attitude();
        for (int c = 0; c < attitude_component_count; ++c)
            d.doubles(t.state.values(static_cast<attitude_component>(c)), "the attitude arrays");
    }
    if (area_mass) {
        t.state.enable_area_mass();
        for (int c = 0; c < area_mass_component_count; ++c)
            d.doubles(t.state.values(static_cast<area_mass_component>(c)), "the area-to-mass arrays");
    }
    const std::string_view statuses = d.take(n, "the statuses");
    for (std::size_t i = 0; i < statuses.size(); ++i) {
        const auto status = static_cast<lane_status>(std::uint8_t(statuses[i]));
        if (status != lane_status::ok && status != lane_status::nonfinite && status != lane_status::impact &&
            status != lane_status::decayed && sgp4_error_code(status) == 0)
            d.fail("object " + std::to_string(i) + " has status code " + std::to_string(std::uint8_t(statuses[i])));
        t.state.set_status(i, status);
    }
    if (d.left() != 0) d.fail(std::to_string(d.left()) + " bytes follow the statuses");
}

std::string hex(std::uint64_t v) {
    char text[24];
    std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(v));
    return text;
}

std::string read_bytes(const std::filesystem::path& path, const std::string& where) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw input_error(where + "is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int error = errno;
        throw input_error(where + "cannot open: " + std::generic_category().message(error));
    }
    std::string bytes;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec) bytes.resize(std::size_t(size));
    errno = 0;
    in.read(bytes.data(), std::streamsize(bytes.size()));
    if (in.bad() || std::size_t(in.gcount()) != bytes.size()) {
        const int error = errno;
        throw input_error(where + "reading failed" +
                          (error != 0 ? ": " + std::generic_category().message(error) : std::string()));
    }
    return bytes;
}

}  // namespace

// The project version and the identity of the sources it was built from
// (cmake/swarmprop_source_id.cmake): a snapshot resumes only in a build of the
// very same sources, whose bits it can continue.
const char* swarmprop_version() noexcept { return SWARMPROP_VERSION_TEXT "+" SWARMPROP_SOURCE_ID; }

void write_snapshot(const std::filesystem::path& path, const run_snapshot& snapshot) {
    size_sink counter;
    encoder<size_sink> count{counter};
    encode(count, snapshot);

    detail::atomic_file file(path);
    checksum64 sum;
    file_sink sink{file, sum};
    encoder<file_sink> e{sink};
    sink.put(magic);
    e.u32(snapshot_format_version);
    e.u32(0);
    e.u64(counter.bytes);
    encode(e, snapshot);
    const std::uint64_t checksum = sum.value();
    sink.put({reinterpret_cast<const char*>(&checksum), sizeof checksum});
    sink.flush();
    file.commit();
}

run_snapshot read_snapshot(const std::filesystem::path& path) {
    const std::string where = "snapshot '" + path.string() + "': ";
    const std::string bytes = read_bytes(path, where);
    const std::string_view all = bytes;
    if (all.size() < magic.size() || all.substr(0, magic.size()) != magic)
        throw input_error(where + "not a swarmprop checkpoint (it does not begin with \"SWARMCKP\")");
    if (all.size() < header_bytes + trailer_bytes)
        throw input_error(where + "truncated: " + std::to_string(all.size()) + " bytes, shorter than a header");
    std::uint32_t format = 0;
    std::memcpy(&format, all.data() + 8, 4);
    if (format != snapshot_format_version)
        throw input_error(where + "snapshot format version " + std::to_string(format) + "; this swarmprop (" +
                          swarmprop_version() + ") reads version " + std::to_string(snapshot_format_version) +
                          " only");
    std::uint64_t payload = 0;
    std::memcpy(&payload, all.data() + 16, 8);
    const std::uint64_t expected = payload + header_bytes + trailer_bytes;
    if (payload > all.size() || all.size() < expected)
        throw input_error(where + "truncated: " + std::to_string(all.size()) + " bytes of the " +
                          std::to_string(expected) + " its header announces (a copy or write cut short?)");
    if (all.size() > expected)
        throw input_error(where + std::to_string(all.size() - expected) + " bytes beyond the " +
                          std::to_string(expected) + " its header announces");
    std::uint64_t stored = 0;
    std::memcpy(&stored, all.data() + header_bytes + payload, 8);
    const std::uint64_t computed = checksum64::of(all.substr(0, header_bytes + std::size_t(payload)));
    if (stored != computed)
        throw input_error(where + "checksum mismatch (stored " + hex(stored) + ", computed " + hex(computed) +
                          "): the file is corrupted");

    decoder d(all.substr(header_bytes, std::size_t(payload)), where);
    run_snapshot snapshot;
    snapshot.swarmprop_version = d.text("the version");
    if (snapshot.swarmprop_version != swarmprop_version())
        d.fail("written by swarmprop " + snapshot.swarmprop_version + ", this is swarmprop " + swarmprop_version() +
               "; resume it with the version that wrote it (results may differ between versions)");
    decode(d, snapshot);
    return snapshot;
}

std::pair<std::uint64_t, std::uint64_t> file_checksum(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int error = errno;
        throw input_error("cannot open '" + path.string() + "': " + std::generic_category().message(error));
    }
    checksum64 sum;
    std::uint64_t size = 0;
    std::string buffer(std::size_t(1) << 20, '\0');
    while (in) {
        in.read(buffer.data(), std::streamsize(buffer.size()));
        const auto got = std::size_t(in.gcount());
        sum.update(std::string_view(buffer.data(), got));
        size += got;
    }
    if (in.bad()) throw input_error("reading '" + path.string() + "' failed");
    return {sum.value(), size};
}

}  // namespace swarmprop::cli
