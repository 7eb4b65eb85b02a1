// `swarmprop propagate --output-step`: sampled trajectories as long CSV, CCSDS
// OEM and HDF5 (issue 21). What must hold:
//   - a sample at time t has the bits of a separate run with --duration t
//     (the run stops at sample times through propagate_steps, whose parts give
//     the bits of one call), the t = 0 sample those of the input;
//   - the OEM reads back (a small KVN reader here, written from CCSDS
//     502.0-B-2 section 5) with its keywords, TT epochs and km, km/s values
//     equal to the CSV's to the printed resolution; a failed object's segment
//     ends at its last good sample;
//   - the HDF5 file reads back through the HDF5 C API with the CSV's very
//     doubles, chunked, and (where Debian's python3-h5py is installed) h5py
//     reads it;
//   - --frame itrs: velocities are the time derivative of the positions
//     (the Earth-rotation term is there), rotations keep |r|;
//   - progress on a terminal only (a pseudo-terminal here);
//   - bad options exit 2 with no file, a failing write exits 1 with no file
//     and no temporary.
#include <catch2/catch.hpp>

#include <erfa.h>
#include <fcntl.h>
#include <hdf5.h>
#include <pty.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_process.hpp"
#include "file_size_limit.hpp"
#include "population.hpp"
#include "scratch_files.hpp"
#include "swarmprop/io.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

// A mixed population plus one object falling straight down from 200 km, which
// impacts within the first minute.
std::string input_csv(std::size_t n) {
    swarm_state state = test::mixed_population(n, 21);
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < n; ++i) ids.push_back("obj-" + std::to_string(i));
    std::string text = format_objects_csv(ids, state);
    text += "faller,6578137,0,0,-7000,0,0,0,ok,\n";
    return text;
}

std::vector<std::string> split(const std::string& line, char by = ',') {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, by)) fields.push_back(field);
    if (!line.empty() && line.back() == by) fields.push_back("");
    return fields;
}

// A CSV file as rows of named fields.
struct csv_table {
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
};

csv_table read_csv(const fs::path& path) {
    csv_table table;
    std::istringstream in(test::file_bytes(path));
    std::string line;
    std::getline(in, line);
    table.header = split(line);
    while (std::getline(in, line)) {
        const auto fields = split(line);
        REQUIRE(fields.size() == table.header.size());
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < fields.size(); ++i) row[table.header[i]] = fields[i];
        table.rows.push_back(row);
    }
    return table;
}

std::vector<std::string> base_args(const std::string& duration, const std::string& output) {
    return {"propagate",
            "--input",
            "in.csv",
            "--output",
            output,
            "--method",
            "rk4",
            "--step",
            "10",
            "--duration",
            duration,
            "--epoch",
            "2024-03-01T00:00:00",
            "--threads",
            "1"};
}

std::vector<std::string> plus(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

fs::path setup_dir(const std::string& name, std::size_t n = 12) {
    const fs::path dir = test::fresh_scratch_dir("test_trajectory_output_tmp", name);
    test::write_file_bytes(dir / "in.csv", input_csv(n));
    return dir;
}

void run_ok(const fs::path& dir, const std::vector<std::string>& args) {
    const test::run_result r = test::run_cli(dir, args);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
}

constexpr const char* state_columns[] = {"x", "y", "z", "vx", "vy", "vz"};

// ---- a small OEM (KVN) reader ---------------------------------------------

struct oem_segment {
    std::vector<std::pair<std::string, std::string>> meta;  // in order
    std::vector<std::string> comments;
    std::vector<std::string> epochs;
    std::vector<std::array<double, 6>> states;  // km, km/s
    std::string value(const std::string& key) const {
        for (const auto& [k, v] : meta)
            if (k == key) return v;
        return "";
    }
};

struct oem_file {
    std::vector<std::pair<std::string, std::string>> header;
    std::vector<oem_segment> segments;
};

std::string trimmed(std::string s) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    while (!s.empty() && s.front() == ' ') s.erase(s.begin());
    return s;
}

oem_file read_oem(const fs::path& path) {
    oem_file file;
    std::istringstream in(test::file_bytes(path));
    std::string line;
    enum { header, meta, data } where = header;
    while (std::getline(in, line)) {
        line = trimmed(line);
        if (line.empty()) continue;
        if (line == "META_START") {
            REQUIRE(where != meta);
            file.segments.emplace_back();
            where = meta;
            continue;
        }
        if (line == "META_STOP") {
            REQUIRE(where == meta);
            where = data;
            continue;
        }
        if (line.starts_with("COMMENT")) {
            if (where != header) file.segments.back().comments.push_back(trimmed(line.substr(7)));
            continue;
        }
        if (where == header || where == meta) {
            const auto eq = line.find('=');
            REQUIRE(eq != std::string::npos);
            auto& list = where == header ? file.header : file.segments.back().meta;
            list.emplace_back(trimmed(line.substr(0, eq)), trimmed(line.substr(eq + 1)));
            continue;
        }
        // A data line: epoch and six numbers.
        std::istringstream fields(line);
        std::string epoch;
        std::array<double, 6> s{};
        fields >> epoch;
        for (double& v : s) REQUIRE(static_cast<bool>(fields >> v));
        std::string rest;
        REQUIRE_FALSE(static_cast<bool>(fields >> rest));
        file.segments.back().epochs.push_back(epoch);
        file.segments.back().states.push_back(s);
    }
    return file;
}

// Seconds from the TT date `from` to `to` ("YYYY-MM-DDThh:mm:ss.ffffff").
double tt_seconds_between(const std::string& from, const std::string& to) {
    const auto jd = [](const std::string& t) {
        int y, mo, d, h, mi;
        double s;
        REQUIRE(std::sscanf(t.c_str(), "%d-%d-%dT%d:%d:%lf", &y, &mo, &d, &h, &mi, &s) == 6);
        double a, b;
        REQUIRE(eraDtf2d("TT", y, mo, d, h, mi, s, &a, &b) == 0);
        return std::pair{a, b};
    };
    const auto [a1, a2] = jd(from);
    const auto [b1, b2] = jd(to);
    return ((b1 - a1) + (b2 - a2)) * 86400.0;
}

}  // namespace

TEST_CASE("trajectory CSV: each sample has the bits of a run ending at its time", "[trajectory]") {
    const fs::path dir = setup_dir("csv_bits");
    // 330 s: samples at 0, 60, ..., 300 and at the end, 330.
    run_ok(dir, plus(base_args("330", "traj.csv"), {"--output-step", "60"}));
    const csv_table traj = read_csv(dir / "traj.csv");
    REQUIRE(traj.header == std::vector<std::string>{"id", "t", "x", "y", "z", "vx", "vy", "vz", "status",
                                                    "stabilised_steps", "t_event"});
    const std::size_t objects = 13;
    const std::vector<std::string> times = {"0", "60", "120", "180", "240", "300", "330"};
    REQUIRE(traj.rows.size() == objects * times.size());

    const csv_table input = read_csv(dir / "in.csv");
    for (std::size_t s = 0; s < times.size(); ++s) {
        CAPTURE(times[s]);
        std::vector<std::map<std::string, std::string>> expected;
        if (s == 0) {
            expected = input.rows;
        } else {
            run_ok(dir, base_args(times[s], "final.csv"));
            expected = read_csv(dir / "final.csv").rows;
        }
        REQUIRE(expected.size() == objects);
        for (std::size_t i = 0; i < objects; ++i) {
            const auto& row = traj.rows[s * objects + i];
            CAPTURE(row.at("id"));
            CHECK(row.at("id") == expected[i].at("id"));
            CHECK(std::stod(row.at("t")) == std::stod(times[s]));
            for (const char* c : state_columns) CHECK(row.at(c) == expected[i].at(c));
            if (s > 0) {
                CHECK(row.at("status") == expected[i].at("status"));
                CHECK(row.at("stabilised_steps") == expected[i].at("stabilised_steps"));
                CHECK(row.at("t_event") == expected[i].at("t_event"));
            }
        }
    }
    // The faller hit the ground in the first minute, and the run says so.
    CHECK(traj.rows[objects - 1].at("status") == "ok");
    CHECK(traj.rows[2 * objects - 1].at("status") == "impact");
}

TEST_CASE("trajectory OEM: reads back with its keywords, TT epochs, km and km/s", "[trajectory]") {
    const fs::path dir = setup_dir("oem");
    run_ok(dir, plus(base_args("330", "traj.csv"), {"--output-step", "60"}));
    run_ok(dir, plus(base_args("330", "traj.oem"), {"--output-step", "60"}));
    const csv_table traj = read_csv(dir / "traj.csv");
    const oem_file oem = read_oem(dir / "traj.oem");

    REQUIRE(oem.header.size() >= 3);
    CHECK(oem.header[0] == std::pair<std::string, std::string>{"CCSDS_OEM_VERS", "2.0"});
    CHECK(oem.header[1].first == "CREATION_DATE");
    CHECK(oem.header[2] == std::pair<std::string, std::string>{"ORIGINATOR", "swarmprop"});

    const std::size_t objects = 13, samples = 7;
    REQUIRE(oem.segments.size() == objects);
    const std::vector<std::string> keys = {"OBJECT_NAME", "OBJECT_ID",  "CENTER_NAME", "REF_FRAME",
                                           "TIME_SYSTEM", "START_TIME", "STOP_TIME"};
    for (std::size_t i = 0; i < objects; ++i) {
        const oem_segment& seg = oem.segments[i];
        const std::string id = traj.rows[i].at("id");
        CAPTURE(id);
        std::vector<std::string> got;
        for (const auto& kv : seg.meta) got.push_back(kv.first);
        CHECK(got == keys);  // the standard's order
        CHECK(seg.value("OBJECT_NAME") == id);
        CHECK(seg.value("OBJECT_ID") == id);
        CHECK(seg.value("CENTER_NAME") == "EARTH");
        CHECK(seg.value("REF_FRAME") == "GCRF");
        CHECK(seg.value("TIME_SYSTEM") == "TT");
        CHECK(seg.value("START_TIME") == "2024-03-01T00:00:00.000000");
        const bool faller = id == "faller";
        // The faller's segment ends at its last good sample, t = 0.
        const std::size_t lines = faller ? 1 : samples;
        REQUIRE(seg.epochs.size() == lines);
        CHECK(seg.value("STOP_TIME") == seg.epochs.back());
        if (faller) {
            REQUIRE(seg.comments.size() == 1);
            CHECK_THAT(seg.comments[0], Contains("impact"));
        } else {
            CHECK(seg.comments.empty());
        }
        for (std::size_t s = 0; s < lines; ++s) {
            const auto& row = traj.rows[s * objects + i];
            CHECK(tt_seconds_between(seg.value("START_TIME"), seg.epochs[s]) ==
                  Approx(std::stod(row.at("t"))).margin(1e-5));
            // Printed to 1e-9 km and 1e-12 km/s: within half of that (and a
            // rounding of the km value's last bit) of the CSV's m and m/s.
            for (int c = 0; c < 6; ++c) {
                const double metres = std::stod(row.at(state_columns[c]));
                const double resolution = c < 3 ? 1e-6 : 1e-9;
                CHECK(std::fabs(seg.states[s][c] * 1000.0 - metres) <=
                      0.5 * resolution + 1e-15 * std::fabs(metres));
            }
        }
    }
}

namespace {

std::string text_attribute(hid_t where, const char* name) {
    const hid_t attr = H5Aopen(where, name, H5P_DEFAULT);
    REQUIRE(attr >= 0);
    const hid_t type = H5Aget_type(attr);
    REQUIRE(H5Tis_variable_str(type) > 0);
    const hid_t memory = H5Tcopy(H5T_C_S1);
    H5Tset_size(memory, H5T_VARIABLE);
    H5Tset_cset(memory, H5Tget_cset(type));
    char* text = nullptr;
    REQUIRE(H5Aread(attr, memory, &text) >= 0);
    std::string value = text;
    H5free_memory(text);
    H5Tclose(memory);
    H5Tclose(type);
    H5Aclose(attr);
    return value;
}

std::vector<hsize_t> dims_of(hid_t set) {
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    return dims;
}

}  // namespace

TEST_CASE("trajectory HDF5: the CSV's doubles, chunked, with its attributes", "[trajectory]") {
    const fs::path dir = setup_dir("hdf5");
    run_ok(dir, plus(base_args("330", "traj.csv"), {"--output-step", "60"}));
    run_ok(dir, plus(base_args("330", "traj.h5"), {"--output-step", "60"}));
    const csv_table traj = read_csv(dir / "traj.csv");
    const std::size_t objects = 13, samples = 7;

    const hid_t file = H5Fopen((dir / "traj.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    CHECK(text_attribute(file, "frame") == "GCRS");
    CHECK(text_attribute(file, "time_system") == "TT");
    CHECK(text_attribute(file, "method") == "rk4");
    CHECK(text_attribute(file, "epoch") == "2024-03-01T00:00:00 TT");

    const hid_t t = H5Dopen2(file, "t", H5P_DEFAULT);
    REQUIRE(dims_of(t) == std::vector<hsize_t>{samples});
    std::vector<double> times(samples);
    REQUIRE(H5Dread(t, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times.data()) >= 0);
    H5Dclose(t);

    const hid_t id = H5Dopen2(file, "id", H5P_DEFAULT);
    REQUIRE(dims_of(id) == std::vector<hsize_t>{objects});
    const hid_t string_type = H5Tcopy(H5T_C_S1);
    H5Tset_size(string_type, H5T_VARIABLE);
    H5Tset_cset(string_type, H5T_CSET_UTF8);
    std::vector<char*> ids(objects);
    REQUIRE(H5Dread(id, string_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data()) >= 0);

    const hid_t state = H5Dopen2(file, "state", H5P_DEFAULT);
    REQUIRE(dims_of(state) == std::vector<hsize_t>{samples, objects, 6});
    const hid_t props = H5Dget_create_plist(state);
    CHECK(H5Pget_layout(props) == H5D_CHUNKED);
    H5Pclose(props);
    std::vector<double> values(samples * objects * 6);
    REQUIRE(H5Dread(state, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
    H5Dclose(state);

    const hid_t status = H5Dopen2(file, "status", H5P_DEFAULT);
    REQUIRE(dims_of(status) == std::vector<hsize_t>{samples, objects});
    std::vector<std::uint8_t> codes(samples * objects);
    REQUIRE(H5Dread(status, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, codes.data()) >= 0);
    H5Dclose(status);

    for (std::size_t s = 0; s < samples; ++s) {
        for (std::size_t i = 0; i < objects; ++i) {
            const auto& row = traj.rows[s * objects + i];
            CHECK(times[s] == std::stod(row.at("t")));
            CHECK(std::string(ids[i]) == row.at("id"));
            // 17 significant digits read back to the same double.
            for (int c = 0; c < 6; ++c)
                CHECK(values[(s * objects + i) * 6 + c] == std::stod(row.at(state_columns[c])));
            CHECK(std::string(lane_status_name(static_cast<lane_status>(codes[s * objects + i]))) ==
                  row.at("status"));
        }
    }
    const hid_t space = H5Dget_space(id);
    H5Dvlen_reclaim(string_type, space, H5P_DEFAULT, ids.data());
    H5Sclose(space);
    H5Tclose(string_type);
    H5Dclose(id);
    H5Fclose(file);

    // h5py reads it (Debian's python3-h5py, installed by cmake/setup.sh).
    if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0) {
        WARN("python3-h5py is not installed: the h5py read is not checked");
        return;
    }
    const std::string script =
        "import h5py,sys\n"
        "f = h5py.File(sys.argv[1], 'r')\n"
        "s = f['state']\n"
        "print(s.shape[0], s.shape[1], s.shape[2], repr(float(s[6, 0, 3])), "
        "f['id'][0].decode(), f.attrs['frame'])\n";
    test::write_file_bytes(dir / "read.py", script);
    const std::string command = "/usr/bin/python3 " + (dir / "read.py").string() + " " +
                                (dir / "traj.h5").string() + " > " + (dir / "h5py.out").string();
    REQUIRE(std::system(command.c_str()) == 0);
    std::istringstream out(test::file_bytes(dir / "h5py.out"));
    std::size_t d0, d1, d2;
    double vx;
    std::string first_id, frame;
    out >> d0 >> d1 >> d2 >> vx >> first_id >> frame;
    CHECK(d0 == samples);
    CHECK(d1 == objects);
    CHECK(d2 == 6);
    CHECK(vx == std::stod(traj.rows[6 * objects + 0].at("vx")));
    CHECK(first_id == traj.rows[0].at("id"));
    CHECK(frame == "GCRS");
}

TEST_CASE("trajectory frames: ITRS velocity is the derivative of ITRS position", "[trajectory]") {
    const fs::path dir = setup_dir("frames", 4);
    // Samples every step (1 s), so that central differences of the positions
    // approximate the velocities to ~1e-3 m/s (|d3r/dt3| h^2 / 6 with
    // |d3r/dt3| ~ omega^2 v); leaving out the Earth-rotation term
    // omega x r would be ~500 m/s off in LEO.
    const auto args = [&](const std::string& frame, const std::string& output) {
        std::vector<std::string> a = base_args("20", output);
        a[8] = "1";  // --step 1
        return plus(a, {"--output-step", "1", "--frame", frame});
    };
    run_ok(dir, args("gcrs", "gcrs.csv"));
    run_ok(dir, args("itrs", "itrs.csv"));
    run_ok(dir, args("teme", "teme.csv"));
    run_ok(dir, args("itrs", "itrs.oem"));
    run_ok(dir, args("teme", "teme.oem"));
    CHECK(read_oem(dir / "itrs.oem").segments.at(0).value("REF_FRAME") == "ITRF");
    CHECK(read_oem(dir / "teme.oem").segments.at(0).value("REF_FRAME") == "TEME");
    const csv_table gcrs = read_csv(dir / "gcrs.csv"), itrs = read_csv(dir / "itrs.csv"),
                    teme = read_csv(dir / "teme.csv");
    const std::size_t objects = 5, samples = 21;
    REQUIRE(itrs.rows.size() == objects * samples);
    const auto vec = [](const std::map<std::string, std::string>& row, int first) {
        return std::array<double, 3>{std::stod(row.at(state_columns[first])),
                                     std::stod(row.at(state_columns[first + 1])),
                                     std::stod(row.at(state_columns[first + 2]))};
    };
    const auto norm = [](const std::array<double, 3>& v) {
        return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    };
    for (std::size_t i = 0; i < objects - 1; ++i) {  // the faller is left out (it impacts)
        for (std::size_t s = 0; s < samples; ++s) {
            const auto& g = gcrs.rows[s * objects + i];
            const auto& e = itrs.rows[s * objects + i];
            const auto& m = teme.rows[s * objects + i];
            // Rotations keep the length of r; v changes length in ITRS only.
            CHECK(norm(vec(e, 0)) == Approx(norm(vec(g, 0))).epsilon(1e-14));
            CHECK(norm(vec(m, 0)) == Approx(norm(vec(g, 0))).epsilon(1e-14));
            CHECK(norm(vec(m, 3)) == Approx(norm(vec(g, 3))).epsilon(1e-14));
            // TEME in 2024 is ~24 years of precession (50.3"/yr, 0.34 deg)
            // from GCRS: the angle between the two r's.
            const auto a = vec(g, 0), b = vec(m, 0);
            const double cosine = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (norm(a) * norm(b));
            CHECK(std::acos(std::min(1.0, cosine)) * 180.0 / 3.14159265358979 <= 0.4);
            if (s == 0 || s + 1 == samples) continue;
            const auto before = vec(itrs.rows[(s - 1) * objects + i], 0);
            const auto after = vec(itrs.rows[(s + 1) * objects + i], 0);
            const auto v = vec(e, 3);
            for (int c = 0; c < 3; ++c) CHECK(std::fabs((after[c] - before[c]) / 2.0 - v[c]) < 1e-2);
        }
    }
}

TEST_CASE("trajectory options: mistakes exit 2 and write nothing", "[trajectory]") {
    const fs::path dir = setup_dir("bad_options");
    struct bad_case {
        std::vector<std::string> extra;
        std::string output;
        std::string message;
    };
    const std::vector<bad_case> cases = {
        {{"--output-step", "25"}, "traj.csv", "--output-step 25: not a whole multiple of --step 10"},
        {{"--output-step", "0"}, "traj.csv", "--output-step"},
        {{"--output-step", "60"}, "traj.txt", "cannot tell the trajectory format"},
        {{"--output-step", "60", "--output-format", "xml"}, "traj.csv", "--output-format \"xml\""},
        {{"--output-step", "60", "--frame", "icrs"}, "traj.csv", "--frame \"icrs\""},
        {{"--frame", "itrs"}, "traj.csv", "--frame itrs: applies to trajectories only"},
        {{"--output-format", "oem"}, "traj.csv", "--output-format oem: applies to trajectories only"},
        {{"--output-step", "60", "--checkpoint", "ck.bin", "--checkpoint-every", "60"},
         "traj.csv",
         "--output-step: not with --checkpoint"},
    };
    for (const bad_case& c : cases) {
        CAPTURE(c.message);
        const test::run_result r = test::run_cli(dir, plus(base_args("330", c.output), c.extra));
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(c.message));
        CHECK_FALSE(fs::exists(dir / c.output));
        CHECK_FALSE(fs::exists(dir / "ck.bin"));
    }
}

TEST_CASE("trajectory output: a failing write leaves no file and no temporary", "[trajectory]") {
    const fs::path dir = setup_dir("failing_write", 200);
    for (const std::string name : {"traj.csv", "traj.oem", "traj.h5"}) {
        CAPTURE(name);
        test::run_result r;
        {
            // 200 objects x 34 samples: far beyond 64 KiB in every format.
            const test::file_size_limit limit(65536);
            r = test::run_cli(dir, plus(base_args("330", name), {"--output-step", "10"}));
        }
        CHECK(r.exit_code == 1);
        CHECK_FALSE(r.err.empty());
        CHECK_FALSE(fs::exists(dir / name));
        CHECK_FALSE(test::has_temporary(dir, name));
        // Nothing else either (the scratch file is unlinked from the start).
        std::size_t entries = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
        CHECK(entries == 1);  // in.csv
    }
}

namespace {

// Runs the CLI in `dir` with stderr on a pseudo-terminal (stdout to a file)
// and the environment without CI, the line allowed at once; returns what the terminal received.
std::string run_on_terminal(const fs::path& dir, const std::vector<std::string>& args, int& exit_code) {
    int master = -1, slave = -1;
    REQUIRE(openpty(&master, &slave, nullptr, nullptr, nullptr) == 0);
    std::vector<std::string> storage = {SWARMPROP_CLI_PATH};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_storage;
    for (char** e = environ; *e; ++e)
        if (!std::string_view(*e).starts_with("CI=") &&
            !std::string_view(*e).starts_with("SWARMPROP_PROGRESS_AFTER="))
            env_storage.emplace_back(*e);
    env_storage.emplace_back("SWARMPROP_PROGRESS_AFTER=0");
    std::vector<char*> env;
    for (std::string& s : env_storage) env.push_back(s.data());
    env.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    const std::string out = (dir / "cli.stdout").string();
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, slave, 2);
    posix_spawn_file_actions_addclose(&actions, master);
    const std::string cwd = fs::current_path().string();
    fs::current_path(dir);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data());
    fs::current_path(cwd);
    posix_spawn_file_actions_destroy(&actions);
    close(slave);
    REQUIRE(spawned == 0);
    std::string received;
    char buffer[4096];
    for (;;) {
        const ssize_t n = read(master, buffer, sizeof buffer);
        if (n > 0) {
            received.append(buffer, std::size_t(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        break;  // EIO: the child closed its side
    }
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    close(master);
    exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return received;
}

}  // namespace

TEST_CASE("progress: shown on a terminal, never in a file", "[trajectory]") {
    const fs::path dir = test::fresh_scratch_dir("test_trajectory_output_tmp", "progress");
    test::write_file_bytes(dir / "in.csv",
                           test::file_bytes(fs::path(SWARMPROP_SOURCE_DIR) / "data/default_scenario.csv"));
    // 3,584 objects x 600 steps: parts of 279 steps (1e6 object-steps), the
    // line allowed at once (SWARMPROP_PROGRESS_AFTER=0, set by
    // run_on_terminal), so the first part's end shows it whatever the
    // machine's speed.
    const std::vector<std::string> args = {"propagate", "--input",  "in.csv", "--output",  "out.csv",
                                           "--method",  "rk4",      "--step", "10",        "--duration",
                                           "6000",      "--bodies", "earth",  "--threads", "1"};
    int code = -1;
    const std::string terminal = run_on_terminal(dir, args, code);
    REQUIRE(code == 0);
    const std::string summary = test::file_bytes(dir / "cli.stdout");
    INFO(terminal);
    CHECK_THAT(terminal, Contains("object-steps/s"));
    CHECK_THAT(terminal, Contains(" left"));
    CHECK_THAT(terminal, Contains("of 2.15e+06 object-steps"));
    // After the first part (279 of 600 steps), not only at the end.
    CHECK_THAT(terminal, Contains("(46.5%)"));
    // Cleared before the summary: the output ends with erase-line.
    CHECK(terminal.ends_with("\r\033[K"));
    CHECK(summary.find('\033') == std::string::npos);
    // The same run with stderr in a file: nothing on it.
    const test::run_result piped = test::run_cli(dir, args);
    CHECK(piped.exit_code == 0);
    CHECK(piped.err.empty());
}

TEST_CASE("trajectory output: SIGTERM mid-run leaves no file and no scratch", "[trajectory]") {
    const fs::path dir = test::fresh_scratch_dir("test_trajectory_output_tmp", "sigterm");
    test::write_file_bytes(dir / "in.csv",
                           test::file_bytes(fs::path(SWARMPROP_SOURCE_DIR) / "data/default_scenario.csv"));
    for (const std::string name : {"traj.csv", "traj.oem", "traj.h5"}) {
        CAPTURE(name);
        // A day at 10 s with Moon and Sun: far longer than the wait below.
        test::spawn_settings settings;
        settings.default_signals = true;
        const test::cli_process process =
            test::start_cli(dir,
                            {"propagate", "--input", "in.csv", "--output", name, "--method", "rk4", "--step",
                             "10", "--duration", "86400", "--output-step", "60", "--threads", "1"},
                            settings);
        std::this_thread::sleep_for(std::chrono::milliseconds(700));
        REQUIRE_FALSE(test::has_ended(process.pid));
        kill(process.pid, SIGTERM);
        const test::run_result r = test::finish_cli(process);
        CHECK(r.signal == SIGTERM);
        CHECK_THAT(r.err, Contains("no output written"));
        std::vector<std::string> left;
        for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
        CHECK(left == std::vector<std::string>{"in.csv"});
    }
}
