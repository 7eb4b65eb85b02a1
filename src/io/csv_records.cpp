#include "io/csv_records.hpp"

#include "io/strict_number.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::detail {

namespace {

constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";

bool is_blank_line(std::string_view line) noexcept { return trim_blanks(line).empty(); }

}  // namespace

csv_record_reader::csv_record_reader(std::string_view text, std::string_view source_name)
    : m_text(text), m_source(source_name) {
    // Spreadsheet programs put a BOM in front of "CSV UTF-8" exports; left in,
    // it would become part of the first column's name.
    if (m_text.starts_with(utf8_bom)) m_text.remove_prefix(utf8_bom.size());
}

bool csv_record_reader::next(csv_record& record) {
    while (m_pos < m_text.size()) {
        const std::size_t end = m_text.find('\n', m_pos);
        const std::size_t stop = end == std::string_view::npos ? m_text.size() : end;
        std::string_view line = m_text.substr(m_pos, stop - m_pos);
        m_pos = end == std::string_view::npos ? m_text.size() : end + 1;
        ++m_line;
        if (line.ends_with('\r')) line.remove_suffix(1);
        // A carriage return left inside a line is almost always a file with
        // CR-only line endings (classic Mac OS, some exports), which would
        // otherwise read as one enormous header row.
        if (line.find('\r') != std::string_view::npos) {
            throw input_error(
                m_source + ":" + std::to_string(m_line) +
                ": a carriage return (CR) inside the line; if the file has CR-only line endings, "
                "save it with LF or CRLF line endings");
        }
        if (is_blank_line(line)) continue;
        record.line = m_line;
        split_line(line, record);
        return true;
    }
    return false;
}

void csv_record_reader::split_line(std::string_view line, csv_record& record) const {
    // Reuse the strings' capacity: a million-row file would otherwise allocate
    // a few million small strings.
    std::size_t count = 0;
    std::size_t pos = 0;
    const auto fail = [&](std::string_view what) {
        throw input_error(m_source + ":" + std::to_string(m_line) + ": field " +
                          std::to_string(count + 1) + ": " + std::string(what));
    };
    while (true) {
        if (count == record.fields.size()) record.fields.emplace_back();
        std::string& field = record.fields[count];
        field.clear();
        while (pos < line.size() && is_blank(line[pos])) ++pos;
        if (pos < line.size() && line[pos] == '"') {
            ++pos;
            bool closed = false;
            while (pos < line.size()) {
                const char c = line[pos++];
                if (c != '"') {
                    field.push_back(c);
                } else if (pos < line.size() && line[pos] == '"') {
                    field.push_back('"');
                    ++pos;
                } else {
                    closed = true;
                    break;
                }
            }
            if (!closed) fail("quoted field is not closed on this line");
            while (pos < line.size() && is_blank(line[pos])) ++pos;
            if (pos < line.size() && line[pos] != ',') fail("text after the closing quote");
        } else {
            const std::size_t comma = line.find(',', pos);
            const std::size_t stop = comma == std::string_view::npos ? line.size() : comma;
            field.assign(trim_blanks(line.substr(pos, stop - pos)));
            pos = stop;
        }
        ++count;
        if (pos >= line.size()) break;
        ++pos;  // past the comma; after a trailing one the loop adds an empty field
    }
    record.fields.resize(count);
}

}  // namespace swarmprop::detail
