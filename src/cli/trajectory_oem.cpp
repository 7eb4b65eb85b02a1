// The CCSDS Orbit Ephemeris Message, version 2.0, KVN form (CCSDS 502.0-B-2,
// Orbit Data Messages, 2009, section 5; 502.0-B-3 of 2023 keeps this layout
// for its version 3.0): a header, then one segment per object - a metadata
// block (META_START .. META_STOP) and its ephemeris data lines
// "epoch x y z x_dot y_dot z_dot" in km and km/s (section 5.2.4).
//
// Our choices, stated in the file's header comments too:
//   REF_FRAME: GCRF for --frame gcrs (our states are GCRS, the geocentric
//     frame the IAU defines; GCRF is its name in the CCSDS/SANA list), TEME for
//     teme, ITRF for itrs (ITRS from IAU 2006/2000A, xp = yp = 0, UT1 = UTC);
//   TIME_SYSTEM: TT, the time scale of --epoch and of the propagator's axis;
//   OBJECT_NAME and OBJECT_ID: the object's id (the input has no other);
//   an object whose status leaves `ok` (impact, non-finite) is frozen by the
//     propagator: its segment ends at its last sample with status ok, and a
//     COMMENT in the segment says why (the states after that are not a
//     trajectory). Every object is ok at the start, so each has a segment.
//   Resolution: 1e-9 km (1 um) and 1e-12 km/s (1 nm/s), fixed-point, above
//     the 1 mm and 1 um/s.
// The samples come in time order and go to a scratch file (sample_spool.hpp);
// commit() reads them back a block of objects at a time (at most
// block_bytes of records in memory) and writes the segments.
#include <erfa.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <vector>

#include "cli/sample_spool.hpp"
#include "cli/trajectory_writer.hpp"
#include "io/atomic_file.hpp"

namespace swarmprop::cli {

namespace {

constexpr std::size_t block_bytes = std::size_t{16} << 20;
constexpr std::size_t flush_bytes = std::size_t{1} << 20;

const char* ref_frame(output_frame frame) {
    switch (frame) {
        case output_frame::gcrs:
            return "GCRF";
        case output_frame::teme:
            return "TEME";
        case output_frame::itrs:
            return "ITRF";
    }
    return "?";
}

const char* frame_comment(output_frame frame) {
    switch (frame) {
        case output_frame::gcrs:
            return "states in the GCRS (REF_FRAME GCRF), as the propagator computes them";
        case output_frame::teme:
            return "states in TEME (IAU 1976/1980 precession-nutation, equation of the equinoxes)";
        case output_frame::itrs:
            return "states in the ITRS (REF_FRAME ITRF): IAU 2006/2000A, no polar motion, UT1 = UTC";
    }
    return "";
}

// "YYYY-MM-DDThh:mm:ss.ffffff" TT at t seconds after the epoch.
std::string tt_text(double tt1, double tt2, double t) {
    int year, month, day, hmsf[4];
    if (eraD2dtf("TT", 6, tt1, tt2 + t / 86400.0, &year, &month, &day, hmsf) != 0)
        throw std::runtime_error("OEM: epoch + " + std::to_string(t) + " s cannot be written as a date");
    char text[48];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%06d", year, month, day, hmsf[0], hmsf[1],
                  hmsf[2], hmsf[3]);
    return text;
}

std::string utc_now_text() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
    return text;
}

// Fixed-point, locale-independent (std::to_chars).
void append_fixed(std::string& out, double value, int decimals) {
    char text[64];
    const auto [end, error] =
        std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals);
    if (error != std::errc{}) throw std::runtime_error("OEM: a value too large to write");
    out.append(text, end);
}

std::string number(double x) {
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

class oem_writer final : public trajectory_writer {
public:
    oem_writer(const std::filesystem::path& path, const trajectory_metadata& meta)
        : m_file(path), m_meta(meta), m_spool(path, meta.ids.size()) {
        for (const std::string& id : meta.ids) {
            // One KVN value per line: an id with a line break cannot be one
            // (the CSV reader refuses them, so only a library caller can).
            if (id.find_first_of("\r\n") != std::string::npos)
                throw std::runtime_error("OEM: an object id contains a line break");
        }
    }

    void sample(const trajectory_sample& s) override {
        m_spool.append(s.x, s.y, s.z, s.vx, s.vy, s.vz, s.state->status_data());
        m_times.push_back(s.t);
    }

    void commit() override {
        m_spool.flush();
        write_header();
        const std::size_t n = m_spool.objects(), samples = m_spool.samples();
        m_epochs.reserve(samples);
        for (const double t : m_times) m_epochs.push_back(tt_text(m_meta.epoch_tt1, m_meta.epoch_tt2, t));
        const std::size_t per_record = sizeof(spool_record);
        // Objects per block: all their samples within block_bytes; at least one,
        // whose samples are then read in parts.
        const std::size_t block =
            std::max<std::size_t>(1, block_bytes / std::max<std::size_t>(1, samples * per_record));
        const std::size_t part =
            std::max<std::size_t>(1, std::min(samples, block_bytes / (per_record * block)));
        std::vector<spool_record> records(part * block);
        for (std::size_t o0 = 0; o0 < n; o0 += block) {
            const std::size_t nb = std::min(block, n - o0);
            const auto load = [&](std::size_t s0) {
                const std::size_t s1 = std::min(samples, s0 + part);
                for (std::size_t s = s0; s < s1; ++s)
                    m_spool.read(s, o0, std::span<spool_record>(records.data() + (s - s0) * nb, nb));
            };
            // Pass 1: each object's samples with status ok (they lead: a
            // lane that leaves ok never returns), and the status it ends with.
            std::vector<std::size_t> ok_samples(nb, 0);
            std::vector<lane_status> final_status(nb, lane_status::ok);
            for (std::size_t s0 = 0; s0 < samples; s0 += part) {
                load(s0);
                for (std::size_t s = s0; s < std::min(samples, s0 + part); ++s)
                    for (std::size_t j = 0; j < nb; ++j) {
                        const lane_status st = records[(s - s0) * nb + j].status;
                        if (st == lane_status::ok && ok_samples[j] == s) ok_samples[j] = s + 1;
                        if (st != lane_status::ok && final_status[j] == lane_status::ok) final_status[j] = st;
                    }
            }
            // Pass 2: the segments (the records are still loaded when one
            // part holds every sample).
            const bool loaded = part >= samples;
            for (std::size_t j = 0; j < nb; ++j) {
                // An object without a state at the start (an element set SGP4
                // refused) has no data line, and OEM has no empty segment:
                // a comment in its place.
                if (ok_samples[j] == 0) {
                    m_text += "\nCOMMENT object " + m_meta.ids[o0 + j] + ": no state (status " +
                              lane_status_name(final_status[j]) + "), no segment\n";
                    continue;
                }
                write_segment_header(o0 + j, ok_samples[j], final_status[j]);
                for (std::size_t s0 = 0; s0 < ok_samples[j]; s0 += part) {
                    if (!loaded) load(s0);
                    for (std::size_t s = s0; s < std::min(ok_samples[j], s0 + part); ++s)
                        write_line(s, records[(s - s0) * nb + j]);
                }
            }
        }
        flush();
        m_file.commit();
    }

private:
    void write_header() {
        m_text += "CCSDS_OEM_VERS = 2.0\n";
        m_text += "COMMENT swarmprop " + m_meta.method + ", step " + number(m_meta.step) +
                  " s, samples every " + number(m_meta.output_step) + " s over " + number(m_meta.duration) +
                  " s, bodies " + m_meta.force_model + "\n";
        m_text += "COMMENT epoch " + m_meta.epoch_text + "; " + frame_comment(m_meta.frame) + "\n";
        m_text += "COMMENT a segment of an object that failed ends at its last sample with status ok\n";
        m_text += "CREATION_DATE = " + utc_now_text() + "\n";
        m_text += "ORIGINATOR = swarmprop\n";
    }

    void write_segment_header(std::size_t object, std::size_t ok_samples, lane_status status) {
        const std::string& id = m_meta.ids[object];
        m_text += "\nMETA_START\n";
        // (The element set's name where the input had one, else the id.)
        const bool named = object < m_meta.names.size() && !m_meta.names[object].empty();
        m_text += "OBJECT_NAME = " + (named ? m_meta.names[object] : id) + "\n";
        m_text += "OBJECT_ID = " + id + "\n";
        m_text += "CENTER_NAME = EARTH\n";
        m_text += std::string("REF_FRAME = ") + ref_frame(m_meta.frame) + "\n";
        m_text += "TIME_SYSTEM = TT\n";
        m_text += "START_TIME = " + m_epochs.front() + "\n";
        m_text += "STOP_TIME = " + m_epochs[ok_samples - 1] + "\n";
        m_text += "META_STOP\n\n";
        if (status != lane_status::ok)
            m_text += std::string("COMMENT status ") + lane_status_name(status) + " after " +
                      m_epochs[ok_samples - 1] + " TT\n";
    }

    void write_line(std::size_t s, const spool_record& r) {
        m_text += m_epochs[s];
        for (int c = 0; c < 6; ++c) {
            m_text.push_back(' ');
            // m -> km, m/s -> km/s.
            append_fixed(m_text, r.state[c] / 1000.0, c < 3 ? 9 : 12);
        }
        m_text.push_back('\n');
        if (m_text.size() >= flush_bytes) flush();
    }

    void flush() {
        m_file.write(m_text);
        m_text.clear();
    }

    detail::atomic_file m_file;
    trajectory_metadata m_meta;
    sample_spool m_spool;
    std::vector<double> m_times;        // s after the start, one per sample
    std::vector<std::string> m_epochs;  // their TT dates
    std::string m_text;
};

}  // namespace

std::unique_ptr<trajectory_writer> make_oem_trajectory_writer(const std::filesystem::path& path,
                                                              const trajectory_metadata& meta) {
    return std::make_unique<oem_writer>(path, meta);
}

}  // namespace swarmprop::cli
