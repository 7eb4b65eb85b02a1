// `swarmprop propagate --input` with element sets: the same sets as TLE,
// OMM KVN, XML, JSON and CSV give the same states; a state from the CLI is
// what our SGP4 and TEME -> GCRS give, then propagated; bad input (a wrong
// checksum) is refused by line with no output; the format is found by
// content or forced; Alpha-5 ids are decoded; a set SGP4 refuses is a
// per-object status.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "population.hpp"
#include "elsets/sgp4.hpp"
#include "elsets/teme.hpp"
#include "elsets/tle.hpp"
#include "scratch_files.hpp"
#include "swarmprop/element_sets.hpp"
#include "swarmprop/io.hpp"
#include "swarmprop/isa.hpp"
#include "swarmprop/methods.hpp"
#include "swarmprop/propagator.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

// One element set, written out as each format spells it.
struct test_set {
    std::string name;
    std::string tle_catalog;  // 5 columns, Alpha-5 allowed
    std::string norad;        // decoded, as OMM's NORAD_CAT_ID and our id
    std::string tle_designator, omm_designator;
    std::string tle_epoch;  // YYDDD.DDDDDDDD (14 columns)
    std::string omm_epoch;  // the same instant, CCSDS form
    std::string tle_ndot, omm_ndot;    // 10 columns / decimal
    std::string tle_bstar, omm_bstar;  // 8 columns, implied exponent / decimal
    std::string incl, raan, tle_ecc, omm_ecc, argp, ma, n, rev, elnum;
};

// Vanguard 1 (Spacetrack Report No. 3's example set), an Alpha-5 GEO set, a
// Molniya (12 h resonance) and a LEO: near-Earth and deep-space paths.
const std::vector<test_set> sets = {
    {"VANGUARD 1", "00005", "5", "58002B", "1958-002B", "00179.78495062", "2000-06-27T18:50:19.733568",
     " .00000023", "0.00000023", " 28098-4", "0.28098E-4", " 34.2682", "348.7242", "1859667", "0.1859667",
     "331.7664", " 19.3264", "10.82419157", "41366", " 475"},
    {"GEO TEST", "A0123", "100123", "00001A", "2000-001A", "00180.25000000", "2000-06-28T06:00:00",
     " .00000000", "0", " 00000-0", "0", "  0.0500", " 80.0000", "0002000", "0.0002", " 90.0000", "120.0000",
     " 1.00270000", "  123", " 999"},
    {"MOLNIYA TEST", "12345", "12345", "00002A", "2000-002A", "00180.50000000", "2000-06-28T12:00:00",
     " .00000100", "0.000001", " 10000-3", "0.1E-3", " 63.4000", "200.0000", "7000000", "0.7", "270.0000",
     " 10.0000", " 2.00600000", "  100", "  12"},
    {"LEO TEST", "25544", "25544", "98067A", "1998-067A", "00180.75000000", "2000-06-28T18:00:00",
     " .00020000", "0.0002", " 35000-3", "0.35E-3", " 51.6400", " 10.0000", "0005000", "0.0005", " 45.0000",
     "315.0000", "15.50000000", "10000", " 100"},
};

std::string padded(const std::string& text, std::size_t width) {
    return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

std::string with_checksum(std::string line) {
    line[68] = static_cast<char>('0' + detail::tle_checksum(line));
    return line;
}

std::pair<std::string, std::string> tle_lines(const test_set& s) {
    std::string designator = s.tle_designator;
    designator.resize(8, ' ');
    const std::string line1 = "1 " + s.tle_catalog + "U " + designator + " " + s.tle_epoch + " " + s.tle_ndot +
                              "  00000-0 " + s.tle_bstar + " 0 " + padded(s.elnum, 4) + "0";
    const std::string line2 = "2 " + s.tle_catalog + " " + s.incl + " " + s.raan + " " + s.tle_ecc + " " + s.argp +
                              " " + s.ma + " " + padded(s.n, 11) + padded(s.rev, 5) + "0";
    REQUIRE(line1.size() == 69);
    REQUIRE(line2.size() == 69);
    return {with_checksum(line1), with_checksum(line2)};
}

std::string trimmed(const std::string& text) {
    const std::size_t first = text.find_first_not_of(' ');
    return first == std::string::npos ? "" : text.substr(first);
}

// Keyword -> value of one set, in the order CelesTrak writes them.
std::vector<std::pair<std::string, std::string>> omm_keywords(const test_set& s) {
    return {{"OBJECT_NAME", s.name},           {"OBJECT_ID", s.omm_designator},
            {"EPOCH", s.omm_epoch},            {"MEAN_MOTION", trimmed(s.n)},
            {"ECCENTRICITY", s.omm_ecc},       {"INCLINATION", trimmed(s.incl)},
            {"RA_OF_ASC_NODE", trimmed(s.raan)}, {"ARG_OF_PERICENTER", trimmed(s.argp)},
            {"MEAN_ANOMALY", trimmed(s.ma)},   {"EPHEMERIS_TYPE", "0"},
            {"CLASSIFICATION_TYPE", "U"},      {"NORAD_CAT_ID", s.norad},
            {"ELEMENT_SET_NO", trimmed(s.elnum)}, {"REV_AT_EPOCH", trimmed(s.rev)},
            {"BSTAR", s.omm_bstar},            {"MEAN_MOTION_DOT", s.omm_ndot},
            {"MEAN_MOTION_DDOT", "0"}};
}

std::string as_tle() {
    std::string text;
    for (const test_set& s : sets) {
        const auto [l1, l2] = tle_lines(s);
        text += s.name + "\n" + l1 + "\n" + l2 + "\n";
    }
    return text;
}

std::string as_kvn() {
    std::string text;
    for (const test_set& s : sets) {
        text += "CCSDS_OMM_VERS = 2.0\nCREATION_DATE = 2000-06-29T00:00:00\nORIGINATOR = TEST\n"
                "CENTER_NAME = EARTH\nREF_FRAME = TEME\nTIME_SYSTEM = UTC\nMEAN_ELEMENT_THEORY = SGP4\n";
        for (const auto& [key, value] : omm_keywords(s)) text += key + " = " + value + "\n";
    }
    return text;
}

std::string as_xml() {
    std::string text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ndm>\n";
    for (const test_set& s : sets) {
        text += "<omm id=\"CCSDS_OMM_VERS\" version=\"2.0\"><body><segment><metadata>"
                "<CENTER_NAME>EARTH</CENTER_NAME><REF_FRAME>TEME</REF_FRAME><TIME_SYSTEM>UTC</TIME_SYSTEM>"
                "<MEAN_ELEMENT_THEORY>SGP4</MEAN_ELEMENT_THEORY></metadata><data>\n";
        for (const auto& [key, value] : omm_keywords(s)) text += "<" + key + ">" + value + "</" + key + ">\n";
        text += "</data></segment></body></omm>\n";
    }
    return text + "</ndm>\n";
}

// Numbers as JSON numbers (CelesTrak), except in the second set, where every
// value is a string (Space-Track's form).
std::string as_json() {
    std::string text = "[";
    for (std::size_t i = 0; i < sets.size(); ++i) {
        text += i ? ",\n{" : "{";
        bool first = true;
        for (const auto& [key, value] : omm_keywords(sets[i])) {
            const bool text_value = key == "OBJECT_NAME" || key == "OBJECT_ID" || key == "EPOCH" ||
                                    key == "CLASSIFICATION_TYPE" || i == 1;
            std::string number = value;
            if (!text_value && number.starts_with("0") && number.size() > 1 && number[1] != '.') number.erase(0, 1);
            text += (first ? "\"" : ", \"") + key + "\": " + (text_value ? "\"" + value + "\"" : number);
            first = false;
        }
        text += "}";
    }
    return text + "]\n";
}

std::string as_omm_csv() {
    std::string header, text;
    for (const auto& [key, value] : omm_keywords(sets[0])) header += (header.empty() ? "" : ",") + key;
    for (const test_set& s : sets) {
        std::string row;
        for (const auto& [key, value] : omm_keywords(s)) row += (row.empty() ? "" : ",") + value;
        text += row + "\n";
    }
    return header + "\n" + text;
}

struct cli_case {
    fs::path dir;
    test::run_result run;
    std::string output;  // the output file's text ("" when none)
};

std::vector<std::string> propagate_args(const std::string& input, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"propagate", "--input", input, "--output", "out.csv", "--method", "rk4",
                                     "--step", "60", "--duration", "600", "--bodies", "earth"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

cli_case run_on(const std::string& name, const std::string& file, const std::string& text,
                const std::vector<std::string>& extra = {"--epoch", "2000-06-29T00:00:00"}) {
    cli_case c;
    c.dir = test::fresh_scratch_dir("test_elset_input_tmp", name);
    test::write_file_bytes(c.dir / file, text);
    c.run = test::run_cli(c.dir, propagate_args(file, extra));
    if (fs::exists(c.dir / "out.csv")) c.output = test::file_bytes(c.dir / "out.csv");
    return c;
}

// id -> the row's fields, from an output file.
std::map<std::string, std::vector<std::string>> rows_by_id(const std::string& text, std::string& header) {
    std::istringstream lines(text);
    std::getline(lines, header);
    std::map<std::string, std::vector<std::string>> rows;
    std::string line;
    while (std::getline(lines, line)) {
        std::vector<std::string> fields;
        std::stringstream split(line);
        std::string field;
        while (std::getline(split, field, ',')) fields.push_back(field);
        if (!line.empty() && line.back() == ',') fields.push_back("");
        rows[fields.at(0)] = fields;
    }
    return rows;
}

}  // namespace

TEST_CASE("elset input: TLE, OMM KVN, XML, JSON and CSV give the same states", "[elset_input]") {
    const cli_case tle = run_on("tle", "cat.tle", as_tle());
    INFO(tle.run.err);
    REQUIRE(tle.run.exit_code == 0);
    CHECK_THAT(tle.run.out, Contains("input format:    tle: 4 element sets"));
    std::string header;
    const auto tle_rows = rows_by_id(tle.output, header);
    CHECK(header == "id,name,x,y,z,vx,vy,vz,stabilised_steps,status,t_event");
    // Ids are the catalogue numbers in decimal, Alpha-5 A0123 decoded.
    REQUIRE(tle_rows.size() == 4);
    for (const test_set& s : sets) {
        REQUIRE(tle_rows.count(s.norad) == 1);
        CHECK(tle_rows.at(s.norad).at(1) == s.name);
        CHECK(tle_rows.at(s.norad).at(9) == "ok");
    }
    CHECK(tle_rows.count("100123") == 1);

    // The OMM forms share one keyword reader: byte for byte the same output.
    const cli_case kvn = run_on("kvn", "cat.omm", as_kvn());
    INFO(kvn.run.err);
    REQUIRE(kvn.run.exit_code == 0);
    CHECK_THAT(kvn.run.out, Contains("input format:    omm-kvn: 4 element sets"));
    for (const auto& [name, file, text, format] :
         {std::tuple{"xml", "cat.xml", as_xml(), "omm-xml"}, std::tuple{"json", "cat.json", as_json(), "omm-json"},
          std::tuple{"omm_csv", "cat.csv", as_omm_csv(), "omm-csv"}}) {
        const cli_case c = run_on(name, file, text);
        INFO(name << ": " << c.run.err);
        REQUIRE(c.run.exit_code == 0);
        CHECK_THAT(c.run.out, Contains(std::string("input format:    ") + format + ": 4 element sets"));
        CHECK(c.output == kvn.output);
    }

    // TLE against OMM: the same numbers in other spellings (implied decimal
    // points and exponents; an epoch as day of year or as clock time), so
    // the same states to the rounding of the parsed values: 1e-12 of |r|
    // and |v|, a few ulps carried through SGP4 and ten RK4 steps.
    const auto omm_rows = rows_by_id(kvn.output, header);
    REQUIRE(omm_rows.size() == 4);
    for (const auto& [id, row] : tle_rows) {
        INFO("object " << id);
        const auto& other = omm_rows.at(id);
        for (const int first : {2, 5}) {
            double norm2 = 0.0, diff2 = 0.0;
            for (int c = first; c < first + 3; ++c) {
                norm2 += std::stod(row[c]) * std::stod(row[c]);
                diff2 += std::pow(std::stod(row[c]) - std::stod(other[c]), 2);
            }
            CHECK(std::sqrt(diff2) < 1e-12 * std::sqrt(norm2));
        }
    }
}

TEST_CASE("elset input: a state is our SGP4 and TEME -> GCRS at the start, then propagated", "[elset_input]") {
    const cli_case c = run_on("direct", "cat.tle", as_tle(), {"--epoch", "2000-06-29T00:00:00Z"});
    INFO(c.run.err);
    REQUIRE(c.run.exit_code == 0);
    CHECK_THAT(c.run.out, Contains("epoch:           2000-06-29T00:00:00Z (UTC)"));
    std::string header;
    const auto rows = rows_by_id(c.output, header);

    // The start, 2000-06-29 0h UTC, as a two-part JD; SGP4's argument is the
    // UTC minutes since each set's epoch, the rotation at the start's TT.
    const double start_utc1 = 2451724.5, start_utc2 = 0.0;
    const detail::tle_read_result read = detail::parse_tle_file(as_tle(), "cat.tle");
    REQUIRE(read.elsets.size() == 4);
    swarm_state state(4);
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < 4; ++i) {
        const detail::tle_elset& e = read.elsets[i];
        const double minutes = ((start_utc1 - e.epoch_jd_whole) + (start_utc2 - e.epoch_jd_fraction)) * 1440.0;
        const detail::sgp4_result teme = detail::sgp4_propagate(e, minutes);
        REQUIRE(teme.error == detail::sgp4_error::none);
        const detail::gcrs_state g = detail::teme_to_gcrs(teme.r, teme.v, start_utc1, start_utc2);
        REQUIRE(g.ok);
        state.set_lane(i, Eigen::Vector3d(g.r[0], g.r[1], g.r[2]) * 1000.0,
                       Eigen::Vector3d(g.v[0], g.v[1], g.v[2]) * 1000.0);
        ids.push_back(std::to_string(e.catalog_number));
    }
    propagator_options options;
    options.method = *parse_method("rk4");
    options.forces = parse_bodies("earth");
    set_epoch_iso(options.forces, "2000-06-29T00:01:04.184");  // TT = UTC + 32.184 s + 32 s (TAI - UTC in 2000)
    propagator(options).propagate(state, 0.0, 600.0, 60.0);
    for (std::size_t i = 0; i < 4; ++i) {
        INFO("object " << ids[i]);
        const auto& row = rows.at(ids[i]);
        const Eigen::Vector3d r = state.position(i), v = state.velocity(i);
        for (int k = 0; k < 3; ++k) {
            CHECK(std::abs(std::stod(row[2 + k]) - r[k]) < 1e-6);
            CHECK(std::abs(std::stod(row[5 + k]) - v[k]) < 1e-9);
        }
    }

    // --epoch in TT, 64.184 s later on the clock: the same instant.
    const cli_case tt = run_on("direct_tt", "cat.tle", as_tle(), {"--epoch", "2000-06-29T00:01:04.184"});
    REQUIRE(tt.run.exit_code == 0);
    const auto tt_rows = rows_by_id(tt.output, header);
    for (const auto& [id, row] : rows) {
        for (int k = 2; k <= 4; ++k) CHECK(std::abs(std::stod(row[k]) - std::stod(tt_rows.at(id)[k])) < 1e-6);
    }
}

TEST_CASE("elset input: without --epoch the run starts at the latest element-set epoch", "[elset_input]") {
    const cli_case c = run_on("latest", "cat.tle", as_tle(), {});
    INFO(c.run.err);
    REQUIRE(c.run.exit_code == 0);
    CHECK_THAT(c.run.out, Contains("epoch:           2000-06-28T18:00:00.000000Z (UTC; the latest element-set epoch)"));
    // The same as naming that epoch.
    const cli_case named = run_on("latest_named", "cat.tle", as_tle(), {"--epoch", "2000-06-28T18:00:00Z"});
    REQUIRE(named.run.exit_code == 0);
    CHECK(named.output == c.output);
}

TEST_CASE("elset input: a wrong checksum is refused by line, with no output", "[elset_input]") {
    std::string text = as_tle();
    // The Molniya set's line 1 is line 8 of the file (after its name line); its checksum digit moved on by one.
    std::vector<std::string> lines;
    std::istringstream split(text);
    for (std::string line; std::getline(split, line);) lines.push_back(line);
    lines[7][68] = static_cast<char>('0' + (lines[7][68] - '0' + 1) % 10);
    text.clear();
    for (const std::string& line : lines) text += line + "\n";
    const cli_case c = run_on("checksum", "bad.tle", text);
    CHECK(c.run.exit_code == 2);
    CHECK_THAT(c.run.err, Contains("bad.tle:8") && Contains("checksum"));
    CHECK_THAT(c.run.err, Contains("1 bad element set"));
    CHECK_FALSE(fs::exists(c.dir / "out.csv"));
}

TEST_CASE("elset input: the format by content, or by --input-format", "[elset_input]") {
    CHECK(detect_input_format(as_tle(), "a") == input_format::tle);
    const auto [l1, l2] = tle_lines(sets[0]);
    CHECK(detect_input_format(l1 + "\n" + l2 + "\n", "a") == input_format::tle);
    CHECK(detect_input_format("\xEF\xBB\xBF\n  \n" + as_kvn(), "a") == input_format::omm_kvn);
    CHECK(detect_input_format(as_xml(), "a") == input_format::omm_xml);
    CHECK(detect_input_format(as_json(), "a") == input_format::omm_json);
    CHECK(detect_input_format("{\"EPOCH\": 1}", "a") == input_format::omm_json);
    CHECK(detect_input_format(as_omm_csv(), "a") == input_format::omm_csv);
    CHECK(detect_input_format("id,x,y,z,vx,vy,vz\nsat,7e6,0,0,0,7546,0\n", "a") == input_format::objects_csv);
    CHECK(detect_input_format("", "a") == input_format::objects_csv);
    CHECK_THROWS_WITH(detect_input_format("hello world\n", "what.txt"),
                      Contains("what.txt: cannot tell the input format") && Contains("\"hello world\""));
    CHECK_THROWS_WITH(detect_input_format("id,NORAD_CAT_ID,EPOCH,MEAN_MOTION\n", "both.csv"),
                      Contains("both.csv") && Contains("--input-format csv or omm-csv"));
    for (const input_format f : {input_format::objects_csv, input_format::tle, input_format::omm_kvn,
                                 input_format::omm_xml, input_format::omm_json, input_format::omm_csv})
        CHECK(parse_input_format(input_format_name(f)) == f);

    const cli_case unknown = run_on("unknown", "what.txt", "hello world\n");
    CHECK(unknown.run.exit_code == 2);
    CHECK_THAT(unknown.run.err, Contains("what.txt: cannot tell the input format"));
    CHECK_FALSE(fs::exists(unknown.dir / "out.csv"));

    // Forced: a KVN file read as TLE is a bad TLE; as omm-kvn it is read.
    const cli_case as_tle_format = run_on("forced_tle", "cat.omm", as_kvn(), {"--input-format", "tle"});
    CHECK(as_tle_format.run.exit_code == 2);
    CHECK_THAT(as_tle_format.run.err, Contains("cat.omm") && Contains("(tle)"));
    const cli_case forced = run_on("forced_kvn", "cat.txt", as_kvn(), {"--input-format", "omm-kvn", "--epoch", "2000-06-29T00:00:00"});
    CHECK(forced.run.exit_code == 0);
    const cli_case bad_name = run_on("forced_bad", "cat.omm", as_kvn(), {"--input-format", "sp3"});
    CHECK(bad_name.run.exit_code == 2);
    CHECK_THAT(bad_name.run.err, Contains("--input-format \"sp3\"") && Contains("omm-json"));
}

TEST_CASE("elset input: a set SGP4 refuses is a per-object status; the others propagate", "[elset_input]") {
    // Perigee below the surface at the set's own epoch: n = 16.3 rev/day
    // (a = 6596 km), e = 0.1, at perigee (M = 0).
    test_set sunk = sets[3];
    sunk.name = "SUNK";
    sunk.tle_catalog = sunk.norad = "99999";
    sunk.n = "16.30000000";
    sunk.tle_ecc = "1000000";
    sunk.ma = "  0.0000";
    const auto [l1, l2] = tle_lines(sunk);
    const cli_case c = run_on("refused", "cat.tle", as_tle() + "SUNK\n" + l1 + "\n" + l2 + "\n");
    INFO(c.run.err);
    REQUIRE(c.run.exit_code == 0);
    std::string header;
    const auto rows = rows_by_id(c.output, header);
    REQUIRE(rows.size() == 5);
    const auto& row = rows.at("99999");
    CHECK(row.at(9) == "sgp4_decayed");
    for (int k = 2; k <= 7; ++k) CHECK(row.at(k).empty());  // no state exists
    for (const test_set& s : sets) CHECK(rows.at(s.norad).at(9) == "ok");
    CHECK_THAT(c.run.out, Contains("failed objects:  1"));
    CHECK_THAT(c.run.out, Contains("cat.tle:14: object 99999 (SUNK): SGP4 refuses the element set at its own epoch: "
                                   "error 6, decayed") &&
                              Contains("status sgp4_decayed"));
    CHECK_THAT(c.run.err, !Contains("note:"));

    // Its trajectory: no data line in OEM (a comment instead of a segment;
    // the others' segments named by their names), empty fields in CSV.
    for (const std::string out : {"traj.oem", "traj.csv"}) {
        std::vector<std::string> args = propagate_args("cat.tle", {"--epoch", "2000-06-29T00:00:00", "--output-step",
                                                                    "300"});
        args[4] = out;
        const test::run_result t = test::run_cli(c.dir, args);
        INFO(t.err);
        REQUIRE(t.exit_code == 0);
        const std::string text = test::file_bytes(c.dir / out);
        CHECK_THAT(text, !Contains("nan"));
        if (out == "traj.oem") {
            CHECK_THAT(text, Contains("COMMENT object 99999: no state (status sgp4_decayed), no segment"));
            CHECK_THAT(text, Contains("OBJECT_NAME = " + sets[0].name + "\n"));
        } else {
            CHECK_THAT(text, Contains("99999,0,,,,,,,sgp4_decayed"));
        }
    }
}

TEST_CASE("elset input: a resumed run writes the names and statuses of one never interrupted", "[elset_input]") {
    test_set sunk = sets[3];
    sunk.name = "SUNK";
    sunk.tle_catalog = sunk.norad = "99999";
    sunk.n = "16.30000000";
    sunk.tle_ecc = "1000000";
    sunk.ma = "  0.0000";
    const auto [l1, l2] = tle_lines(sunk);
    const cli_case c = run_on("resume", "cat.tle", as_tle() + "SUNK\n" + l1 + "\n" + l2 + "\n",
                              {"--checkpoint", "run.ckpt", "--checkpoint-every", "300"});
    INFO(c.run.err);
    REQUIRE(c.run.exit_code == 0);
    REQUIRE(fs::exists(c.dir / "run.ckpt"));  // after the step ending at 300 s
    const test::run_result resumed =
        test::run_cli(c.dir, {"propagate", "--resume", "run.ckpt", "--output", "resumed.csv"});
    INFO(resumed.err);
    REQUIRE(resumed.exit_code == 0);
    CHECK(test::file_bytes(c.dir / "resumed.csv") == c.output);
    CHECK_THAT(resumed.out, Contains("failed objects:  1") && Contains("sgp4_decayed"));
    CHECK_THAT(resumed.err, !Contains("note:"));
}

TEST_CASE("elset input: a refused lane (NaN, sgp4 status) leaves every other lane's bits alone", "[elset_input]") {
    // The kernels compute frozen lanes masked, batch by batch: a NaN state
    // there must not reach a neighbour through any branch (Encke's mode
    // choice, Kepler's iteration count, the block checks), on any ISA.
    const swarm_state init = test::mixed_population(40);
    swarm_state refused = init;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (const std::size_t lane : {3, 17, 30}) {
        refused.set_lane(lane, Eigen::Vector3d::Constant(nan), Eigen::Vector3d::Constant(nan));
        refused.set_status(lane, lane_status::sgp4_decayed);
    }
    for (const isa which : supported_isas()) {
        for (const method_info& m : method_registry()) {
            for (const stabilise_mode mode : {stabilise_mode::automatic, stabilise_mode::always}) {
                INFO(isa_name(which) << " " << m.name << " " << stabilise_mode_name(mode));
                propagator_options options;
                options.method = m.id;
                options.kernel_isa = which;
                options.stabilise = mode;
                options.threads = 1;
                swarm_state clean = init, dirty = refused;
                const propagator engine(options);
                engine.propagate(clean, 0.0, 1200.0, 60.0);
                const propagation_summary summary = engine.propagate(dirty, 0.0, 1200.0, 60.0);
                CHECK(summary.lanes_failed == 0);
                for (std::size_t i = 0; i < init.size(); ++i) {
                    if (i == 3 || i == 17 || i == 30) {
                        CHECK(dirty.status(i) == lane_status::sgp4_decayed);
                        CHECK(std::isnan(dirty.data(component::x)[i]));
                        continue;
                    }
                    CHECK(dirty.status(i) == clean.status(i));
                    for (int c = 0; c < 6; ++c) {
                        const auto comp = static_cast<component>(c);
                        CHECK(std::memcmp(dirty.data(comp) + i, clean.data(comp) + i, sizeof(double)) == 0);
                    }
                }
            }
        }
    }
}
