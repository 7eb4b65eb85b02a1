// Runs the `swarmprop` executable from a test: spawned without a shell,
// stdout and stderr captured, exit status or signal reported (internal to the
// tests that drive the CLI).
#pragma once

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "scratch_files.hpp"

extern char** environ;

namespace swarmprop::test {

struct run_result {
    int exit_code = -1;  // -1: killed by a signal
    int signal = 0;      // the signal that killed it; 0: it exited
    std::string out;
    std::string err;
};

// How start_cli spawns the CLI, beyond the defaults of run_cli.
struct spawn_settings {
    // The child starts with SIGINT, SIGTERM, SIGHUP and SIGXFSZ at their
    // default action and no signal blocked, as from an interactive shell,
    // whatever this process does with them (a test runner under nohup,
    // file_size_limit's SIG_IGN).
    bool default_signals = false;
    // Where its stdout goes instead of a capture file (run_result::out empty).
    std::string stdout_path;
};

struct cli_process {
    pid_t pid = 0;
    std::filesystem::path out_file;  // empty: stdout not captured
    std::filesystem::path err_file;
};

// Starts the CLI with `args` in `dir` (stdout and stderr captured in files
// there). posix_spawn rather than system(): no shell, so no quoting issues.
inline cli_process start_cli(const std::filesystem::path& dir, const std::vector<std::string>& args,
                             const spawn_settings& settings = {}) {
    cli_process process;
    process.out_file = settings.stdout_path.empty() ? dir / "cli.stdout" : std::filesystem::path();
    process.err_file = dir / "cli.stderr";
    std::vector<std::string> storage = {SWARMPROP_CLI_PATH};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    const std::string out_path =
        settings.stdout_path.empty() ? process.out_file.string() : settings.stdout_path;
    posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, process.err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    if (settings.default_signals) {
        sigset_t defaults, none;
        sigemptyset(&defaults);
        for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ}) sigaddset(&defaults, sig);
        sigemptyset(&none);
        posix_spawnattr_setsigdefault(&attributes, &defaults);
        posix_spawnattr_setsigmask(&attributes, &none);
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    }
    const std::string cwd = std::filesystem::current_path().string();
    // Relative paths in `args` are relative to `dir`: change there for the
    // spawn only (posix_spawn_file_actions_addchdir_np is glibc-only).
    std::filesystem::current_path(dir);
    const int spawned = posix_spawn(&process.pid, argv[0], &actions, &attributes, argv.data(), environ);
    std::filesystem::current_path(cwd);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE(spawned == 0);
    return process;
}

// Waits for the process and collects what it wrote.
inline run_result finish_cli(const cli_process& process) {
    int status = 0;
    REQUIRE(waitpid(process.pid, &status, 0) == process.pid);
    run_result result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    if (!process.out_file.empty()) {
        result.out = file_bytes(process.out_file);
        std::filesystem::remove(process.out_file);
    }
    result.err = file_bytes(process.err_file);
    std::filesystem::remove(process.err_file);
    return result;
}

// Runs the CLI with `args` in `dir` to its end.
inline run_result run_cli(const std::filesystem::path& dir, const std::vector<std::string>& args,
                          const spawn_settings& settings = {}) {
    return finish_cli(start_cli(dir, args, settings));
}

// Whether `dir` holds a temporary of the output `name` (".NAME.tmp-PID-N").
inline bool has_temporary(const std::filesystem::path& dir, const std::string& name) {
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().filename().string().starts_with("." + name + ".tmp-")) return true;
    return false;
}

// Whether the process has ended (without reaping it).
inline bool has_ended(pid_t pid) {
    siginfo_t info{};
    return waitid(P_PID, id_t(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

}  // namespace swarmprop::test
