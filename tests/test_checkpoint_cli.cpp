// `swarmprop propagate --checkpoint / --resume` end to end: a run killed with
// SIGKILL at a random moment and resumed from its last snapshot writes the
// output of the run never interrupted, byte for byte (every method family,
// stabilisation off/auto/always, with and without attitude, Moon and Sun);
// damaged, foreign and mismatched snapshots are refused, naming the file and
// the problem, with no output written.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "attitude_cases.hpp"
#include "cli/checksum64.hpp"
#include "cli_process.hpp"
#include "population.hpp"
#include "scratch_files.hpp"
#include "swarmprop/io.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

// An input file of mixed orbits (LEO lanes are stabilised at 10 s steps,
// GEO lanes not), a0 on some, attitude on two of three when asked.
std::string population_csv(std::size_t n, bool attitude) {
    swarm_state state = test::mixed_population(n, 11);
    if (attitude) test::add_bodies(state);
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < n; ++i) ids.push_back("obj-" + std::to_string(i));
    const named_column a0[] = {{"ax0", state.values(component::ax0)},
                               {"ay0", state.values(component::ay0)},
                               {"az0", state.values(component::az0)}};
    return format_objects_csv(ids, state, a0);
}

std::vector<std::string> plus(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

std::vector<std::string> run_args(const std::string& method, const std::string& stabilise, const std::string& duration,
                                  const std::string& output) {
    return {"propagate", "--input", "in.csv", "--output", output, "--method", method, "--step", "7.3",
            "--duration", duration, "--stabilise", stabilise, "--bodies", "earth,moon,sun", "--threads", "1"};
}

// Starts `args`, waits until the snapshot exists, then SIGKILLs the process
// after a random delay up to `max_delay`. Returns how it ended.
test::run_result kill_after_first_checkpoint(const fs::path& dir, const std::vector<std::string>& args,
                                             std::chrono::duration<double> max_delay, std::mt19937& bits) {
    const test::cli_process process = test::start_cli(dir, args);
    while (!test::has_ended(process.pid) && !fs::exists(dir / "ck.bin"))
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    std::uniform_real_distribution<double> fraction(0.0, 1.0);
    std::this_thread::sleep_for(fraction(bits) * max_delay);
    kill(process.pid, SIGKILL);
    return test::finish_cli(process);
}

struct resume_case {
    std::string method;
    std::string stabilise;
    bool attitude;
};

// One case: the uninterrupted reference, a run killed after its first
// checkpoint, resumed (and, with `kill_twice`, killed and resumed again).
void check_killed_and_resumed(const resume_case& c, const std::string& duration, bool kill_twice,
                              std::mt19937& bits) {
    const fs::path dir = test::fresh_scratch_dir("test_checkpoint_cli_tmp",
                                                 c.method + "-" + c.stabilise + (c.attitude ? "-att" : ""));
    INFO("method " << c.method << ", stabilise " << c.stabilise << (c.attitude ? ", attitude" : ""));
    test::write_file_bytes(dir / "in.csv", population_csv(40, c.attitude));
    const auto started = std::chrono::steady_clock::now();
    const test::run_result reference = test::run_cli(dir, run_args(c.method, c.stabilise, duration, "ref.csv"));
    const std::chrono::duration<double> run_time = std::chrono::steady_clock::now() - started;
    INFO(reference.err);
    REQUIRE(reference.exit_code == 0);
    const std::string expected = test::file_bytes(dir / "ref.csv");

    // 20 checkpoints over the run; the kill comes within its first third.
    const std::string every = std::to_string(std::stod(duration) / 20.0);
    const auto args = plus(run_args(c.method, c.stabilise, duration, "out.csv"),
                           {"--checkpoint", "ck.bin", "--checkpoint-every", every});
    const test::run_result killed = kill_after_first_checkpoint(dir, args, run_time / 3.0, bits);
    INFO("killed run: " << killed.err);
    REQUIRE(killed.signal == SIGKILL);
    REQUIRE(fs::exists(dir / "ck.bin"));
    REQUIRE_FALSE(fs::exists(dir / "out.csv"));

    const std::vector<std::string> resume = {"propagate", "--resume", "ck.bin", "--output", "out.csv", "--threads", "2"};
    if (kill_twice) {
        const test::run_result again = kill_after_first_checkpoint(dir, resume, run_time / 5.0, bits);
        INFO("killed resumed run: " << again.err);
        REQUIRE(again.signal == SIGKILL);
        REQUIRE_FALSE(fs::exists(dir / "out.csv"));
    }
    const test::run_result resumed = test::run_cli(dir, resume);
    INFO("resumed: " << resumed.err);
    REQUIRE(resumed.exit_code == 0);
    CHECK_THAT(resumed.out, Contains("resumed:") && Contains("from ck.bin after step"));
    CHECK(test::file_bytes(dir / "out.csv") == expected);
}

// A finished run's last snapshot (written before its end) and its output.
struct snapshot_fixture {
    fs::path dir;
    std::string snapshot;
    std::string output;
};

snapshot_fixture make_snapshot(const std::string& name) {
    snapshot_fixture f{test::fresh_scratch_dir("test_checkpoint_cli_tmp", name), {}, {}};
    test::write_file_bytes(f.dir / "in.csv", population_csv(20, true));
    const auto args = plus(run_args("rk4", "auto", "600", "full.csv"), {"--checkpoint", "ck.bin", "--checkpoint-every", "250"});
    const test::run_result r = test::run_cli(f.dir, args);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("checkpoints:     2 written to ck.bin (every 250 s simulated"));
    f.snapshot = test::file_bytes(f.dir / "ck.bin");
    f.output = test::file_bytes(f.dir / "full.csv");
    return f;
}

// Resumes from `bytes` written as bad.bin with `extra` options; the run must
// be refused with exit status 2, every `expect` in its message, no output.
void check_refused(const snapshot_fixture& f, const std::string& bytes, const std::vector<std::string>& extra,
                   const std::vector<std::string>& expect) {
    test::write_file_bytes(f.dir / "bad.bin", bytes);
    fs::remove(f.dir / "out.csv");
    const test::run_result r =
        test::run_cli(f.dir, plus({"propagate", "--resume", "bad.bin", "--output", "out.csv"}, extra));
    INFO(r.err);
    CHECK(r.exit_code == 2);
    for (const std::string& e : expect) CHECK_THAT(r.err, Contains(e));
    CHECK_FALSE(fs::exists(f.dir / "out.csv"));
}

// The snapshot with its payload's version text replaced (same length) and the
// checksum made right again: a snapshot another swarmprop version wrote.
std::string with_version(std::string bytes, const std::string& version) {
    const std::size_t at = 24 + 4;  // header, then the version's u32 length
    REQUIRE(bytes.size() > at + version.size() + 8);
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 24, 4);
    REQUIRE(length == version.size());
    bytes.replace(at, version.size(), version);
    const std::uint64_t sum = cli::checksum64::of(std::string_view(bytes).substr(0, bytes.size() - 8));
    std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
    return bytes;
}

}  // namespace

TEST_CASE("checkpoint: a run killed with SIGKILL and resumed writes the same bytes", "[cli][checkpoint]") {
    std::mt19937 bits(std::random_device{}());
    check_killed_and_resumed({"rk4", "auto", true}, "60005", false, bits);
}

TEST_CASE("checkpoint: killed and resumed, every family and stabilisation mode", "[cli][checkpoint][slow]") {
    std::mt19937 bits(std::random_device{}());
    const resume_case cases[] = {
        {"ls", "auto", false}, {"ld", "off", true},    {"q", "always", false}, {"rk8", "off", false},
        {"rk2", "always", true}, {"sy4", "auto", true}, {"sy8", "off", false},
    };
    for (const resume_case& c : cases) check_killed_and_resumed(c, "40000", false, bits);
    // Killed twice: the resumed run goes on writing snapshots of its own.
    check_killed_and_resumed({"q", "auto", true}, "60005", true, bits);
}

TEST_CASE("checkpoint: damaged, foreign and mismatched snapshots are refused", "[cli][checkpoint]") {
    const snapshot_fixture f = make_snapshot("refusals");
    const std::string& good = f.snapshot;
    REQUIRE(good.size() > 1000);

    SECTION("an intact snapshot resumes, with the options that match it") {
        check_refused(f, good, {"--method", "rk8"}, {"--method rk8: the snapshot 'bad.bin' was made with --method rk4"});
        const test::run_result r = test::run_cli(
            f.dir, {"propagate", "--resume", "ck.bin", "--output", "out.csv", "--input", "in.csv", "--method", "rk4",
                    "--step", "7.3", "--duration", "600", "--stabilise", "auto", "--bodies", "earth,sun,moon"});
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        CHECK(test::file_bytes(f.dir / "out.csv") == f.output);
    }
    SECTION("a flipped byte") {
        for (const std::size_t at : {std::size_t(40), good.size() / 2, good.size() - 200, good.size() - 3}) {
            std::string bad = good;
            bad[at] = char(bad[at] ^ 0x10);
            INFO("byte " << at);
            check_refused(f, bad, {}, {"snapshot 'bad.bin': checksum mismatch", "corrupted"});
        }
    }
    SECTION("truncated") {
        check_refused(f, good.substr(0, good.size() - 100), {},
                      {"snapshot 'bad.bin': truncated: " + std::to_string(good.size() - 100) + " bytes of the " +
                           std::to_string(good.size())});
        check_refused(f, good.substr(0, 12), {}, {"snapshot 'bad.bin': truncated: 12 bytes"});
        check_refused(f, good + "x", {}, {"snapshot 'bad.bin': 1 bytes beyond the"});
    }
    SECTION("not a snapshot") {
        check_refused(f, "id,x,y,z,vx,vy,vz\n", {}, {"snapshot 'bad.bin': not a swarmprop checkpoint"});
        check_refused(f, "", {}, {"snapshot 'bad.bin': not a swarmprop checkpoint"});
        const test::run_result r = test::run_cli(f.dir, {"propagate", "--resume", "none.bin", "--output", "out.csv"});
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains("snapshot 'none.bin': cannot open: No such file"));
    }
    SECTION("another format version or swarmprop version") {
        std::string bad = good;
        bad[8] = 4;
        check_refused(f, bad, {}, {"snapshot 'bad.bin': snapshot format version 4", "reads version 3 only"});
        // (Same length as this build's version: 0.1.0+ and the sources' 16 hex digits.)
        check_refused(f, with_version(good, "0.1.0+0000000000000000"), {},
                      {"snapshot 'bad.bin': written by swarmprop 0.1.0+0000000000000000, this is swarmprop 0.1.0+",
                       "resume it with the version that wrote it"});
    }
    SECTION("options that contradict the snapshot") {
        check_refused(f, good, {"--step", "20"}, {"--step 20: the snapshot 'bad.bin' was made with --step 7.3"});
        check_refused(f, good, {"--duration", "601"}, {"--duration 601: ", "with --duration 600"});
        check_refused(f, good, {"--stabilise", "off"}, {"--stabilise off: ", "with --stabilise auto"});
        check_refused(f, good, {"--stabilise-threshold", "0.01"}, {"with --stabilise-threshold 0.001"});
        check_refused(f, good, {"--bodies", "earth"}, {"--bodies earth: ", "with --bodies earth,moon,sun"});
        check_refused(f, good, {"--epoch", "2024-01-01"}, {"--epoch 2024-01-01: ", "with --epoch 2000-01-01T12:00:00 TT"});
        check_refused(f, good, {"--gravity-gradient", "off"}, {"with --gravity-gradient on"});
        test::write_file_bytes(f.dir / "other.csv", population_csv(21, true));
        check_refused(f, good, {"--input", "other.csv"},
                      {"--input 'other.csv': not the input of the snapshot 'bad.bin' (made from 'in.csv'"});
    }
}

TEST_CASE("checkpoint: bad checkpoint options are refused before the run", "[cli][checkpoint]") {
    const fs::path dir = test::fresh_scratch_dir("test_checkpoint_cli_tmp", "options");
    test::write_file_bytes(dir / "in.csv", population_csv(4, false));
    const auto base = run_args("rk4", "auto", "100", "out.csv");
    const auto refused = [&](const std::vector<std::string>& extra, const std::string& message) {
        const test::run_result r = test::run_cli(dir, plus(base, extra));
        INFO(r.err);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(message));
        CHECK_FALSE(fs::exists(dir / "out.csv"));
        CHECK_FALSE(fs::exists(dir / "nodir"));
    };
    refused({"--checkpoint", "nodir/ck.bin", "--checkpoint-every", "10"},
            "--checkpoint 'nodir/ck.bin': directory 'nodir' does not exist");
    refused({"--checkpoint", "ck.bin"}, "--checkpoint needs --checkpoint-every SECONDS");
    refused({"--checkpoint-every", "10"}, "--checkpoint-every needs --checkpoint FILE");
    refused({"--checkpoint", "ck.bin", "--checkpoint-every", "0"}, "--checkpoint-every \"0\": must be greater than 0");
    refused({"--checkpoint", "out.csv", "--checkpoint-every", "10"},
            "--checkpoint 'out.csv': is the same file as --output 'out.csv'");
    refused({"--checkpoint", "in.csv", "--checkpoint-every", "10"}, "--checkpoint 'in.csv': is the same file as --input");
    // The schedule: after the first step ending at or after each multiple
    // of the interval, at most one per step, none after the last step
    // (10 steps of 7.3 s).
    for (const auto& [every, count] : {std::pair{"1", "9"}, std::pair{"14.6", "4"}, std::pair{"100", "0"}}) {
        const test::run_result r = test::run_cli(
            dir, plus(run_args("rk4", "auto", "73", "ok.csv"), {"--checkpoint", "ck.bin", "--checkpoint-every", every}));
        INFO(r.err);
        CHECK(r.exit_code == 0);
        CHECK_THAT(r.out, Contains("checkpoints:     " + std::string(count) + " written to ck.bin"));
    }
    fs::remove(dir / "ck.bin");
    const test::run_result r = test::run_cli(dir, {"propagate", "--resume", "out.csv", "--output", "out.csv"});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--output 'out.csv': is the same file as --resume 'out.csv'"));
    const test::run_result missing = test::run_cli(dir, {"propagate", "--output", "out.csv", "--method", "rk4"});
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.err, Contains("missing required option --input IN (or --resume FILE)"));
    CHECK_FALSE(fs::exists(dir / "ck.bin"));
}
