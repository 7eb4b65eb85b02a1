// The subcommands of `swarmprop`. Each takes the arguments after its name,
// writes its results to stdout and returns the exit status; errors are thrown
// (see cli_error.hpp) and reported by main().
#pragma once

#include <span>
#include <string_view>

namespace swarmprop::cli {

using arguments = std::span<const std::string_view>;

int run_propagate(arguments args);
int run_methods(arguments args);
int run_isas(arguments args);
int run_models(arguments args);
int run_scenario(arguments args);
int run_study(arguments args);
int run_study_environment(arguments args);  // `swarmprop study environment`

}  // namespace swarmprop::cli
