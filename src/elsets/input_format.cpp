// The input's format by its content (swarmprop/element_sets.hpp): each
// format has a first line no other has, so one look at the first non-blank
// lines decides; where a CSV header fits two formats, the user says which.
#include <array>
#include <string>
#include <vector>

#include "io/csv_records.hpp"
#include "io/message_text.hpp"
#include "io/strict_number.hpp"
#include "swarmprop/element_sets.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop {

namespace {

struct format_name {
    input_format format;
    const char* name;
};

constexpr std::array<format_name, 6> format_names{{
    {input_format::objects_csv, "csv"},
    {input_format::tle, "tle"},
    {input_format::omm_kvn, "omm-kvn"},
    {input_format::omm_xml, "omm-xml"},
    {input_format::omm_json, "omm-json"},
    {input_format::omm_csv, "omm-csv"},
}};

// The first `count` lines that are not blank, without their line ends and
// trailing blanks.
std::vector<std::string_view> first_lines(std::string_view text, std::size_t count) {
    std::vector<std::string_view> lines;
    std::size_t pos = 0;
    while (pos < text.size() && lines.size() < count) {
        const std::size_t end = text.find('\n', pos);
        std::string_view line = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
        pos = end == std::string_view::npos ? text.size() : end + 1;
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
        if (!detail::trim_blanks(line).empty()) lines.push_back(line);
    }
    return lines;
}

// A TLE line "1 NNNNN..." / "2 NNNNN...": the line number and a blank, then
// the catalogue number's columns; the TLE reader checks the rest.
bool tle_line(std::string_view line, char number) {
    return line.size() >= 8 && line[0] == number && line[1] == ' ';
}

// The header's column names, unquoted and trimmed (a header never needs
// more than the simple split: names have no commas).
std::vector<std::string> header_names(std::string_view line) {
    std::vector<std::string> names;
    std::size_t pos = 0;
    while (true) {
        const std::size_t comma = line.find(',', pos);
        std::string_view name = detail::trim_blanks(line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
        names.emplace_back(name);
        if (comma == std::string_view::npos) break;
        pos = comma + 1;
    }
    return names;
}

}  // namespace

const char* input_format_name(input_format format) noexcept {
    for (const format_name& f : format_names) {
        if (f.format == format) return f.name;
    }
    return "unknown";
}

std::optional<input_format> parse_input_format(std::string_view name) noexcept {
    for (const format_name& f : format_names) {
        if (name == f.name) return f.format;
    }
    return std::nullopt;
}

input_format detect_input_format(std::string_view text, std::string_view source) {
    const std::string where(source);
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    detail::check_text_file(text, where, "text: CSV, TLE or OMM (KVN, XML, JSON, CSV)");
    const std::vector<std::string_view> lines = first_lines(text, 3);
    // Our CSV reader names an empty file as such.
    if (lines.empty()) return input_format::objects_csv;
    const std::string_view first = detail::trim_blanks(lines[0]);
    if (first.front() == '<') return input_format::omm_xml;
    if (first.front() == '[' || first.front() == '{') return input_format::omm_json;
    if (first.starts_with("CCSDS_OMM_VERS")) return input_format::omm_kvn;
    const auto pair_at = [&](std::size_t i) {
        return i + 1 < lines.size() && tle_line(lines[i], '1') && tle_line(lines[i + 1], '2');
    };
    if (pair_at(0) || pair_at(1)) return input_format::tle;

    bool ours = false;
    int omm_keywords = 0;
    for (const std::string& name : header_names(lines[0])) {
        // Our columns (the reader then names one that is missing).
        for (const char* column : {"id", "x", "y", "z", "vx", "vy", "vz"}) ours = ours || name == column;
        omm_keywords += name == "NORAD_CAT_ID" || name == "EPOCH" || name == "MEAN_MOTION";
    }
    const bool omm = omm_keywords == 3;
    if (ours && omm) {
        throw input_error(where + ": the header has our columns (id, x, ...) and the OMM keywords NORAD_CAT_ID, EPOCH and "
                                  "MEAN_MOTION; give --input-format csv or omm-csv");
    }
    if (ours) return input_format::objects_csv;
    if (omm) return input_format::omm_csv;
    throw input_error(where + ": cannot tell the input format from the first line " + detail::abridged(lines[0], "\"") +
                      ": expected our CSV header (our columns id, x, ...), a TLE (line 1 and line 2, a name line before them "
                      "or not), CCSDS_OMM_VERS (OMM KVN), XML (<ndm> or <omm>), JSON ([ or {) or an OMM CSV header "
                      "(NORAD_CAT_ID, EPOCH, MEAN_MOTION ...); --input-format csv|tle|omm-kvn|omm-xml|omm-json|omm-csv "
                      "names it");
}

}  // namespace swarmprop
