#include "io/read_text_file.hpp"

#include <cerrno>
#include <fstream>
#include <system_error>

#include "swarmprop/errors.hpp"

namespace swarmprop::detail {

std::string read_text_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw input_error("cannot read '" + path.string() + "': it is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int error = errno;
        throw input_error("cannot open '" + path.string() + "': " + std::generic_category().message(error));
    }
    // Read with istream::read, which catches a read error of the file buffer
    // (libstdc++'s throws one, e.g. on EIO) and sets badbit, on every
    // standard library; errno then tells why (it may be 0 on other systems).
    std::string text;
    std::error_code size_ec;
    const auto size = std::filesystem::file_size(path, size_ec);
    if (!size_ec) text.reserve(std::size_t(size));
    errno = 0;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, std::size_t(in.gcount()));
        if (!in) break;
    }
    if (in.bad()) {
        const int error = errno;
        throw input_error("reading '" + path.string() + "' failed" +
                          (error != 0 ? ": " + std::generic_category().message(error) : std::string()));
    }
    return text;
}

}  // namespace swarmprop::detail
