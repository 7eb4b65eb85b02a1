// The CSV object format (swarmprop/io.hpp): exact round trips, the reader's
// tolerance (CRLF, column order, blanks, quoting) and its refusals, each with a
// message that points at file, line, column and text.
#include <catch2/catch.hpp>

#include "file_size_limit.hpp"

#include <sys/resource.h>

#include <bit>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scratch_files.hpp"
#include "swarmprop/constants.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/io.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

fs::path scratch_dir(const std::string& name) {
    return test::fresh_scratch_dir("test_csv_io_tmp", name);
}
void write_text(const fs::path& path, const std::string& text) {
    test::write_file_bytes(path, text);
}
std::string read_text(const fs::path& path) {
    return test::file_bytes(path);
}

// The message of the input_error `f` throws; fails the test if it throws none.
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const input_error& e) {
        return e.what();
    }
    FAIL("expected an input_error");
    return {};
}

std::string parse_error(const std::string& text, const std::string& name = "objects.csv") {
    return error_of([&] { (void)parse_objects_csv(text, name); });
}

const std::string header = "id,x,y,z,vx,vy,vz\n";
const std::string good_row = "sat-1,7000000,0,0,0,7546,0\n";

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

std::vector<std::string> temporaries_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.find(".tmp") != std::string::npos) names.push_back(name);
    }
    return names;
}

}  // namespace

TEST_CASE("csv: written values read back bit-identical", "[io]") {
    // Doubles whose shortest decimal form needs 17 digits, subnormals, extremes
    // and a negative zero: 17 significant digits must carry all of them.
    const std::vector<double> tricky = {0.1,
                                        1.0 / 3.0,
                                        -0.0,
                                        std::nextafter(1.0, 2.0),
                                        std::numeric_limits<double>::denorm_min(),
                                        -std::numeric_limits<double>::min(),
                                        std::numeric_limits<double>::max(),
                                        -std::numeric_limits<double>::max(),
                                        123456789.12345678,
                                        2.2250738585072014e-308,
                                        5e-324};
    // Plus random bit patterns (mt19937_64 is specified exactly by the standard).
    std::mt19937_64 bits(12345);
    std::vector<double> values = tricky;
    while (values.size() < 600) {
        const double v = std::bit_cast<double>(bits());
        if (std::isfinite(v)) values.push_back(v);
    }
    const std::size_t n = values.size() / 5;
    swarm_state state(n);
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < n; ++i) {
        // x keeps every object outside the Earth; the other five take the values.
        state.set_lane(i, Eigen::Vector3d(1e7 + double(i), values[5 * i], values[5 * i + 1]),
                       Eigen::Vector3d(values[5 * i + 2], values[5 * i + 3], values[5 * i + 4]));
        ids.push_back("obj-" + std::to_string(i));
    }
    // Ids that need quoting must survive too.
    ids[1] = "with,comma";
    ids[2] = "say \"hi\"";
    ids[3] = " padded ";
    state.set_status(4, lane_status::impact);
    state.set_status(5, lane_status::nonfinite);

    const fs::path dir = scratch_dir("round_trip");
    const fs::path file = dir / "objects.csv";
    write_objects_csv(file, ids, state);
    const object_table back = read_objects_csv(file);

    REQUIRE(back.ids == ids);
    REQUIRE(back.state.size() == n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 6; ++c) {
            const auto comp = static_cast<component>(c);
            INFO("object " << i << " component " << c << ": " << state.data(comp)[i]);
            CHECK(same_bits(back.state.data(comp)[i], state.data(comp)[i]));
        }
    }
    // `status` is ours, not an input column: the reader reports it as ignored.
    CHECK(back.ignored_columns == std::vector<std::string>{"stabilised_steps", "status", "t_event"});
    CHECK(back.source_lines.front() == 2);
    CHECK(temporaries_in(dir).empty());
}

TEST_CASE("csv: output layout", "[io]") {
    swarm_state state(2);
    state.set_lane(0, Eigen::Vector3d(7e6, 0.1, -0.0), Eigen::Vector3d(1.0 / 3.0, 7546.0, -1e-300));
    state.set_lane(1, Eigen::Vector3d(-8e6, 1e20, 5e-324), Eigen::Vector3d(0, 0, 0));
    state.set_status(1, lane_status::impact);
    const std::vector<std::string> ids = {"a", "b,c"};
    const std::string text = format_objects_csv(ids, state);
    CHECK(text == "id,x,y,z,vx,vy,vz,stabilised_steps,status,t_event\n"
                  "a,7000000,0.10000000000000001,-0,0.33333333333333331,7546,-1e-300,0,ok,\n"
                  "\"b,c\",-8000000,1e+20,4.9406564584124654e-324,0,0,0,0,impact,\n");

    SECTION("extra columns go before the status") {
        const std::vector<double> mass = {12.5, 0.25};
        const std::vector<named_column> extra = {{"mass", mass}};
        const std::string with_extra = format_objects_csv(ids, state, extra);
        CHECK(with_extra.starts_with("id,x,y,z,vx,vy,vz,mass,stabilised_steps,status,t_event\n"));
        CHECK_THAT(with_extra, Contains(",-1e-300,12.5,0,ok,\n"));
    }
    SECTION("mismatched arguments are refused") {
        const std::vector<std::string> one_id = {"a"};
        CHECK_THAT(error_of([&] { (void)format_objects_csv(one_id, state); }), Contains("1 ids for 2 objects"));
        const std::vector<double> short_column = {1.0};
        const std::vector<named_column> bad = {{"mass", short_column}};
        CHECK_THAT(error_of([&] { (void)format_objects_csv(ids, state, bad); }), Contains("'mass'"));
        const std::vector<double> values = {1.0, 2.0};
        const std::vector<named_column> clash = {{"vx", values}};
        CHECK_THAT(error_of([&] { (void)format_objects_csv(ids, state, clash); }), Contains("'vx'"));
        const std::vector<std::string> broken = {"a", "line\nbreak"};
        CHECK_THAT(error_of([&] { (void)format_objects_csv(broken, state); }), Contains("line break"));
    }
}

TEST_CASE("csv: columns are found by name", "[io]") {
    const std::string shuffled = "vz,extra,VX,y,id,x,ax0,z,vy,vx,az0\n"
                                 "3.5,ignored,99,2,deb-1,7000000,1e-6,1,7546,-0.5,-2e-7\n";
    const object_table t = parse_objects_csv(shuffled, "shuffled.csv");
    REQUIRE(t.ids == std::vector<std::string>{"deb-1"});
    CHECK(t.state.position(0) == Eigen::Vector3d(7000000, 2, 1));
    CHECK(t.state.velocity(0) == Eigen::Vector3d(-0.5, 7546, 3.5));
    // ay0 is absent: its default 0; names are case-sensitive, so VX is unknown.
    CHECK(t.state.extra_acceleration(0) == Eigen::Vector3d(1e-6, 0, -2e-7));
    CHECK(t.ignored_columns == std::vector<std::string>{"extra", "VX"});

    SECTION("optional columns default to zero") {
        const object_table plain = parse_objects_csv(header + good_row, "plain.csv");
        CHECK(plain.state.extra_acceleration(0) == Eigen::Vector3d::Zero());
    }
}

TEST_CASE("csv: line ends, blanks, quoting and byte-order mark", "[io]") {
    const std::string lf = header + good_row + "sat-2,0,-7100000,0,7490,0,0\n";
    const object_table reference = parse_objects_csv(lf, "lf.csv");

    std::string crlf;
    for (const char c : lf) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    const auto same_as_reference = [&](const object_table& t) {
        REQUIRE(t.ids == reference.ids);
        for (std::size_t i = 0; i < t.ids.size(); ++i) {
            CHECK(t.state.position(i) == reference.state.position(i));
            CHECK(t.state.velocity(i) == reference.state.velocity(i));
        }
    };
    same_as_reference(parse_objects_csv(crlf, "crlf.csv"));
    same_as_reference(parse_objects_csv(crlf.substr(0, crlf.size() - 2), "crlf-no-final-newline.csv"));
    same_as_reference(parse_objects_csv(lf.substr(0, lf.size() - 1), "no-final-newline.csv"));
    same_as_reference(parse_objects_csv("\xEF\xBB\xBF" + lf, "bom.csv"));
    same_as_reference(parse_objects_csv(lf + "\n\n", "blank-lines.csv"));
    same_as_reference(parse_objects_csv(" id , x,y,z,vx,vy,vz\r\n \"sat-1\" ,  7000000 ,0,0,\t0,+7546,0 \r\n"
                                        "sat-2,0,-7.1e6,0,7490,0,0",
                                        "blanks.csv"));

    SECTION("a file on disk with CRLF") {
        const fs::path file = scratch_dir("crlf") / "crlf.csv";
        write_text(file, crlf);
        same_as_reference(read_objects_csv(file));
    }
}

TEST_CASE("csv: malformed numbers name file, line, column and text", "[io]") {
    // Row 3 of the file (line 1 is the header) has vx = text.
    const std::string message = parse_error(header + good_row + "sat-2,7000000,0,0,1.2.3,7546,0\n");
    CHECK(message == "objects.csv:3: column 'vx': \"1.2.3\" is not a number");

    for (const std::string text : {"", "12abc", "1,5", "0x10", "--1", "+-1", "1e", "e5", "one", "1 2"}) {
        INFO("text: " << text);
        const std::string m = parse_error(header + "a,7000000,0,0,0,7546,\"" + text + "\"\n");
        CHECK_THAT(m, Contains("objects.csv:2: column 'vz': \"" + text + "\" is not a number"));
    }
    CHECK(parse_error(header + "a,7000000,0,0,1e999,7546,0\n") ==
          "objects.csv:2: column 'vx': \"1e999\" is out of the range of a double");
}

TEST_CASE("csv: non-finite values are refused by name", "[io]") {
    for (const std::string text : {"nan", "NaN", "inf", "-inf", "infinity", "-nan"}) {
        INFO("text: " << text);
        CHECK(parse_error(header + good_row + "b,7000000,0," + text + ",0,7546,0\n") ==
              "objects.csv:3: column 'z': \"" + text + "\" is not finite");
    }
    CHECK_THAT(parse_error("id,x,y,z,vx,vy,vz,ay0\nb,7000000,0,0,0,7546,0,inf\n"),
               Contains("objects.csv:2: column 'ay0': \"inf\" is not finite"));
}

TEST_CASE("csv: objects inside the Earth are refused", "[io]") {
    std::string text = header;
    for (int i = 0; i < 3; ++i) text += "sat-" + std::to_string(i) + ",7000000,0,0,0,7546,0\n";
    text += "deb-17,6000000,0,0,0,7546,0\n";
    CHECK(parse_error(text) == "objects.csv:5: object 'deb-17' is inside the Earth: |r| = 6000.000 km < 6371.009 km");
    // Just outside the mean radius is fine, the metre below it is not.
    const std::string surface = std::to_string(constants::earth_mean_radius);
    CHECK_NOTHROW(parse_objects_csv(header + "s," + surface + ",0,0,0,0,0\n", "surface.csv"));
    CHECK_THAT(parse_error(header + "s,0,0,-6371008,0,0,0\n"), Contains("|r| = 6371.008 km < 6371.009 km"));
}

TEST_CASE("csv: structural errors", "[io]") {
    SECTION("missing required columns") {
        CHECK(parse_error("id,x,y,z,vx,vy\nsat,7000000,0,0,0,7546\n") ==
              "objects.csv:1: missing required column 'vz'");
        CHECK(parse_error("x,y,z,vx,vy,vz\n7000000,0,0,0,7546,0\n") == "objects.csv:1: missing required column 'id'");
    }
    SECTION("duplicate header column") {
        CHECK(parse_error("id,x,y,z,vx,vy,vz,x\nsat,7000000,0,0,0,7546,0,1\n") ==
              "objects.csv:1: column 'x' appears twice (columns 2 and 8)");
    }
    SECTION("empty file and header without rows") {
        CHECK_THAT(parse_error(""), Contains("objects.csv:1: the file is empty"));
        CHECK_THAT(parse_error("\n\r\n  \n"), Contains("objects.csv:1: the file is empty"));
        CHECK_THAT(parse_error(header), Contains("objects.csv:1: no objects"));
        CHECK_THAT(parse_error(header + "\n\n"), Contains("objects.csv:1: no objects"));
    }
    SECTION("ragged rows") {
        CHECK(parse_error(header + good_row + "b,7000000,0,0,0,7546\n") ==
              "objects.csv:3: the row has 6 fields, the header has 7");
        CHECK(parse_error(header + "b,7000000,0,0,0,7546,0,\n") ==
              "objects.csv:2: the row has 8 fields, the header has 7");
    }
    SECTION("duplicate and empty ids") {
        CHECK(parse_error(header + good_row + "b,8000000,0,0,0,7546,0\n" + good_row) ==
              "objects.csv:4: duplicate id 'sat-1' (first used on line 2)");
        CHECK(parse_error(header + ",7000000,0,0,0,7546,0\n") == "objects.csv:2: column 'id': the id is empty");
    }
    SECTION("bad quoting") {
        CHECK_THAT(parse_error(header + "\"open,7000000,0,0,0,7546,0\n"),
                   Contains("objects.csv:2: field 1: quoted field is not closed"));
        CHECK_THAT(parse_error(header + "\"a\"b,7000000,0,0,0,7546,0\n"),
                   Contains("objects.csv:2: field 1: text after the closing quote"));
    }
    SECTION("line numbers count skipped blank lines") {
        CHECK_THAT(parse_error(header + "\n" + good_row + "\r\n\nb,1,0,0,0,7546,0\n"), Contains("objects.csv:6:"));
    }
    SECTION("control bytes are escaped in messages") {
        // A NUL would end the message where it is printed as a C string.
        CHECK(parse_error(header + "a,7000000,0,0" + std::string(1, '\0') + ",0,7546,0\n") ==
              "objects.csv:2: column 'z': \"0\\x00\" is not a number");
        CHECK(parse_error(header + "a\x1b[2K,6000000,0,0,0,7546,0\n") ==
              "objects.csv:2: object 'a\\x1b[2K' is inside the Earth: |r| = 6000.000 km < 6371.009 km");
        CHECK_THAT(parse_error("id,x,y,z,vx,vy,vz,a\tb,a\tb\nsat,7000000,0,0,0,7546,0,1,2\n"),
                   Contains("column 'a\\tb' appears twice"));
    }
    SECTION("CR-only line endings") {
        CHECK(parse_error("id,x,y,z,vx,vy,vz\rsat,7000000,0,0,0,7546,0\r") ==
              "objects.csv:1: a carriage return (CR) inside the line; if the file has CR-only line endings, "
              "save it with LF or CRLF line endings");
        CHECK_THAT(parse_error(header + "sat,7000000,0,0,0,7546,0\r\rb,7000000,0,0,0,7546,0\n"),
                   Contains("objects.csv:2: a carriage return (CR)"));
    }
    SECTION("long garbage is shortened in messages") {
        const std::string junk(500, 'q');
        const std::string m = parse_error(header + "a,7000000,0,0,0," + junk + ",0\n");
        CHECK_THAT(m, Contains("(500 characters)"));
        CHECK(m.size() < 200);
    }
}

TEST_CASE("csv: files that cannot be read", "[io]") {
    const fs::path dir = scratch_dir("unreadable");
    const fs::path missing = dir / "missing.csv";
    CHECK_THAT(error_of([&] { (void)read_objects_csv(missing); }), Contains(missing.string()));
    CHECK_THAT(error_of([&] { (void)read_objects_csv(dir); }), Contains("is a directory"));
    // A file that opens but fails to read names the file as input_error (not
    // the stream library's exception). /proc/self/mem gives EIO at offset 0
    // on Linux; where a sandboxed /proc behaves otherwise (as a plain stream
    // sees it), there is nothing to check.
    std::ifstream probe("/proc/self/mem", std::ios::binary);
    char byte = 0;
    if (probe && !probe.read(&byte, 1) && probe.bad()) {
        CHECK_THAT(error_of([&] { (void)read_objects_csv("/proc/self/mem"); }),
                   Contains("reading '/proc/self/mem' failed"));
    } else {
        WARN("/proc/self/mem reads without an error here: the read-error message is not exercised");
    }
    // Messages from a real file carry its path as given.
    const fs::path file = dir / "objects.csv";
    write_text(file, header + "sat,7000000,0,0,1.2.3,7546,0\n");
    CHECK(error_of([&] { (void)read_objects_csv(file); }) ==
          file.string() + ":2: column 'vx': \"1.2.3\" is not a number");
}

TEST_CASE("csv: writing replaces the target atomically", "[io]") {
    const fs::path dir = scratch_dir("atomic");
    const fs::path file = dir / "out.csv";
    swarm_state state(1);
    state.set_lane(0, Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(0, 7546, 0));
    const std::vector<std::string> ids = {"sat"};

    write_text(file, "old content\n");
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    write_objects_csv(file, ids, state);
    CHECK(read_text(file) == format_objects_csv(ids, state));
    // Replacing keeps the mode of the file it replaces.
    CHECK((fs::status(file).permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    CHECK(temporaries_in(dir).empty());

    SECTION("a refused write leaves the old file") {
        write_text(file, "old content\n");
        const std::vector<std::string> two_ids = {"a", "b"};
        CHECK_THROWS_AS(write_objects_csv(file, two_ids, state), input_error);
        CHECK(read_text(file) == "old content\n");
    }
    SECTION("a missing directory creates nothing") {
        const fs::path nowhere = dir / "no-such-dir" / "out.csv";
        CHECK_THAT(error_of([&] { write_objects_csv(nowhere, ids, state); }), Contains(nowhere.string()));
        CHECK_FALSE(fs::exists(dir / "no-such-dir"));
    }
    SECTION("a directory as the target") {
        fs::create_directory(dir / "sub");
        CHECK_THAT(error_of([&] { write_objects_csv(dir / "sub", ids, state); }), Contains("is a directory"));
        CHECK(fs::is_directory(dir / "sub"));
    }
    CHECK(temporaries_in(dir).empty());
}

TEST_CASE("csv: a write that fails midway removes its temporary", "[io]") {
    const fs::path dir = scratch_dir("write_fails");
    const fs::path file = dir / "out.csv";
    write_text(file, "old content\n");
    const std::size_t n = 200;  // about 30 kB of text
    swarm_state state(n);
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < n; ++i) {
        state.set_lane(i, Eigen::Vector3d(7e6 + 0.1 * double(i), 1.0 / 3.0, 0.2), Eigen::Vector3d(0.3, 7546, 0.7));
        ids.push_back("sat-" + std::to_string(i));
    }
    std::string message;
    bool threw_runtime_error = false;
    {
        const test::file_size_limit limit(4096);
        try {
            write_objects_csv(file, ids, state);
        } catch (const input_error& e) {
            message = std::string("unexpected input_error: ") + e.what();
        } catch (const std::runtime_error& e) {
            message = e.what();
            threw_runtime_error = true;
        }
    }
    INFO(message);
    CHECK(threw_runtime_error);
    CHECK_THAT(message, Contains("File too large"));
    CHECK(read_text(file) == "old content\n");
    CHECK(temporaries_in(dir).empty());
}
