// `swarmprop COMMAND [OPTIONS]`: dispatch to the subcommands and turn their
// exceptions into messages and exit statuses.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "cli/cli_error.hpp"
#include "cli/commands.hpp"
#include "cli/interrupts.hpp"

namespace {

using namespace swarmprop::cli;

struct command {
    std::string_view name;
    std::string_view summary;
    int (*run)(arguments);
};

constexpr command commands[] = {
    {"propagate", "propagate the objects of a CSV file and write their final states", run_propagate},
    {"methods", "list the integration methods", run_methods},
    {"isas", "list the SIMD instruction sets and which this CPU supports", run_isas},
    {"models", "list the gravity model(s) for propagate --geopotential", run_models},
    {"scenario", "write the default scenario (constellation + debris cloud) as CSV", run_scenario},
    {"study", "reproduce the technote's accuracy study (study technote --output DIR)", run_study},
};

void print_overview(std::FILE* out) {
    std::fprintf(out,
                 "usage: swarmprop COMMAND [OPTIONS]\n\n"
                 "Batch orbit propagation of many objects.\n\ncommands:\n");
    for (const command& c : commands) {
        std::fprintf(out, "  %-10.*s %.*s\n", int(c.name.size()), c.name.data(), int(c.summary.size()),
                     c.summary.data());
    }
    std::fprintf(out, "\nRun 'swarmprop COMMAND --help' for the options of a command.\n");
}

// `status`, or exit_failure when what the command wrote to stdout (the
// summary a script reads, a listing) did not all get there, e.g. stdout on a
// full disk: exit() would flush it and drop the error.
int with_stdout_checked(int status, const char* who) {
    errno = 0;
    const bool flushed = std::fflush(stdout) == 0;
    const int error = errno;
    if (flushed && !std::ferror(stdout)) return status;
    std::fprintf(stderr, "%s: failed: writing to standard output failed%s%s\n", who, error != 0 ? ": " : "",
                 error != 0 ? std::strerror(error) : "");
    return exit_failure;
}

}  // namespace

int main(int argc, char** argv) {
    install_interrupt_handlers();
    const std::vector<std::string_view> all(argv + 1, argv + argc);
    if (all.empty()) {
        print_overview(stderr);
        return exit_usage;
    }
    if (all.front() == "-h" || all.front() == "--help" || all.front() == "help") {
        print_overview(stdout);
        return with_stdout_checked(exit_ok, "swarmprop");
    }
    const std::string name(all.front());
    const command* chosen = nullptr;
    for (const command& c : commands) {
        if (c.name == name) chosen = &c;
    }
    if (chosen == nullptr) {
        std::fprintf(stderr, "swarmprop: unknown command '%s'\n\n", name.c_str());
        print_overview(stderr);
        return exit_usage;
    }
    try {
        const int status = chosen->run(arguments(all).subspan(1));
        if (interrupt_in_progress()) await_interrupt_end();
        return with_stdout_checked(status, ("swarmprop " + name).c_str());
    } catch (const usage_error& e) {
        std::fprintf(stderr, "swarmprop %s: error: %s\nRun 'swarmprop %s --help' for usage.\n", name.c_str(),
                     e.what(), name.c_str());
        return exit_usage;
    } catch (const swarmprop::input_error& e) {
        std::fprintf(stderr, "swarmprop %s: error: %s\n", name.c_str(), e.what());
        return exit_usage;
    } catch (const std::exception& e) {
        // A write cut short by the interrupt handler fails too: the handler
        // reports it, and the process is to die of the signal, not exit 1.
        if (interrupt_in_progress()) await_interrupt_end();
        std::fprintf(stderr, "swarmprop %s: failed: %s\n", name.c_str(), e.what());
        return exit_failure;
    }
}
