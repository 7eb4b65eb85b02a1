// Where the shipped gravity field is (environment.hpp), and the force model's name.
#include <dlfcn.h>

#include <filesystem>
#include <system_error>

#include "environment/gravity_field.hpp"
#include "swarmprop/environment.hpp"

#ifndef SWARMPROP_DATA_INSTALL_DIR
#error "SWARMPROP_DATA_INSTALL_DIR must be defined by the build (CMakeLists.txt)"
#endif
#ifndef SWARMPROP_DATA_SOURCE_DIR
#error "SWARMPROP_DATA_SOURCE_DIR must be defined by the build (CMakeLists.txt)"
#endif

namespace swarmprop {

namespace {

constexpr const char* shipped_file = "EGM2008_90.gfc";

// ../share/swarmprop next to the directory of the binary this function is in
// (the shared library, or a program linked statically): right for an
// installation moved or installed with `cmake --install --prefix` elsewhere
// than the configured prefix. Empty when the loader cannot say.
std::filesystem::path relative_to_binary() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<const void*>(&relative_to_binary), &info) == 0 || info.dli_fname == nullptr)
        return {};
    std::error_code ec;
    const std::filesystem::path binary = std::filesystem::canonical(info.dli_fname, ec);
    if (ec) return {};
    return binary.parent_path().parent_path() / "share" / "swarmprop" / shipped_file;
}

}  // namespace

std::string default_gravity_model_path() {
    // An installed copy first (beside the binary, then the configured
    // prefix): an installed library must not read a source tree that may
    // have moved on since; a build tree has no installed copy.
    const std::filesystem::path installed = std::filesystem::path(SWARMPROP_DATA_INSTALL_DIR) / shipped_file;
    const std::filesystem::path source = std::filesystem::path(SWARMPROP_DATA_SOURCE_DIR) / shipped_file;
    std::error_code ec;
    const std::filesystem::path beside = relative_to_binary();
    if (!beside.empty() && std::filesystem::is_regular_file(beside, ec)) return beside.string();
    if (std::filesystem::is_regular_file(installed, ec)) return installed.string();
    if (std::filesystem::is_regular_file(source, ec)) return source.string();
    return installed.string();
}

gravity_model_info read_gravity_model_info(const std::string& path) {
    const detail::gravity_field field = detail::read_gravity_field(path, 0);
    return {path, field.gm, field.radius, field.file_max_degree};
}

std::string gravity_model_name(const environment_options& environment) {
    if (environment.geopotential_degree < 2) return "point mass";
    const std::string n = std::to_string(environment.geopotential_degree);
    const std::string path =
        environment.gravity_model_path.empty() ? default_gravity_model_path() : environment.gravity_model_path;
    return "geopotential " + n + "x" + n + " (" + path + ")";
}

}  // namespace swarmprop
