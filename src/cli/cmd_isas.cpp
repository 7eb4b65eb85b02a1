// `swarmprop isas`: which kernel instruction sets exist and which run here.
#include <cstdio>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/text_table.hpp"
#include "swarmprop/errors.hpp"
#include "swarmprop/isa.hpp"

namespace swarmprop::cli {

int run_isas(arguments args) {
    // No options besides --help; parse anyway so that a stray argument is an error.
    const std::span<const option_spec> no_options{};
    const parsed_options options = parse_options(args, no_options);
    if (options.help_requested()) {
        std::fputs(
            format_help("swarmprop isas",
                        "Lists the instruction sets of the kernels, whether this build has them (CMake\n"
                        "option SWARMPROP_ISAS), whether this CPU can run them, and the default (the\n"
                        "widest supported one, unless the environment variable SWARMPROP_FORCE_ISA\n"
                        "names another). `propagate --isa NAME` picks one.",
                        no_options)
                .c_str(),
            stdout);
        return 0;
    }
    // A bad SWARMPROP_FORCE_ISA should not hide the list that helps fix it:
    // print the table first, the error after.
    std::optional<isa> chosen;
    std::string default_error;
    try {
        chosen = default_isa();
    } catch (const input_error& e) {
        default_error = e.what();
    }
    text_table table({"isa", "built", "supported", "default"});
    for (int i = 0; i < isa_count; ++i) {
        const isa which = static_cast<isa>(i);
        table.add_row({std::string(isa_name(which)), isa_built(which) ? "yes" : "no",
                       isa_supported(which) ? "yes" : "no", chosen == which ? "*" : ""});
    }
    std::fputs(table.render().c_str(), stdout);
    if (!default_error.empty()) throw input_error(default_error);
    return 0;
}

}  // namespace swarmprop::cli
