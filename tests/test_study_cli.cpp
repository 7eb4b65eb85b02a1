// `swarmprop study technote` end to end: refusals (exit status 2, a message
// naming the option, nothing written) and a tiny run writing its three files.
#include <catch2/catch.hpp>

#include "scratch_files.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

struct outcome {
    int exit_code;
    std::string err;
};

fs::path scratch(const std::string& name) { return swarmprop::test::fresh_scratch_dir("test_study_cli_tmp", name); }
std::string read_text(const fs::path& p) { return swarmprop::test::file_bytes(p); }

// The arguments are the tests' own (no spaces or quotes), so a shell line is safe.
outcome study(const fs::path& dir, const std::string& args) {
    const fs::path err = dir / "stderr.txt";
    const std::string line = std::string(SWARMPROP_CLI_PATH) + " study " + args + " > " + (dir / "stdout.txt").string() +
                             " 2> " + err.string();
    const int status = std::system(line.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(err)};
}

}  // namespace

TEST_CASE("study: bad command lines are refused before any run", "[study][cli]") {
    const fs::path dir = scratch("refusals");
    const std::string out = (dir / "out").string();
    const auto refused = [&](const std::string& args, const std::string& message) {
        const outcome r = study(dir, args);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(message));
        CHECK_FALSE(fs::exists(dir / "out"));
    };
    refused("", "missing the study's name");
    refused("figure3 --output " + out, "unknown study 'figure3'");
    refused("technote", "missing required option --output");
    refused("technote --output " + out + " --steps 60,abc", "--steps \"abc\": is not a number");
    refused("technote --output " + out + " --steps 60,60", "listed twice");
    refused("technote --output " + out + " --methods rk4,nope", "unknown method \"nope\"");
    refused("technote --output " + out + " --population 0", "--population \"0\"");
    refused("technote --output " + out + " --days 1 --steps 100000", "longer than the duration");
    // A file where the directory should be: refused, and left as it was.
    const fs::path file = dir / "plain";
    std::ofstream(file) << "keep";
    const outcome r = study(dir, "technote --output " + file.string() + " --steps 60 --methods rk4");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("exists and is not a directory"));
    CHECK(read_text(file) == "keep");
}

TEST_CASE("study: a tiny run writes accuracy.csv, population.csv and summary.md", "[study][cli]") {
    const fs::path dir = scratch("tiny");
    const outcome r =
        study(dir, "technote --output " + (dir / "out").string() + " --population 3 --days 0.05 --methods rk4,q --steps 60,120");
    REQUIRE(r.exit_code == 0);
    const auto [header, rows] = swarmprop::test::header_and_row_count(read_text(dir / "out" / "accuracy.csv"));
    CHECK(header == swarmprop::test::technote_accuracy_header);
    CHECK(rows == 4);
    CHECK_THAT(read_text(dir / "out" / "population.csv"), Contains("\nq,120,3,3,3,0,"));
    CHECK_THAT(read_text(dir / "out" / "summary.md"), Contains("## q against rk4"));
}
