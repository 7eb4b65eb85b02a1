// parse_gravity_field / read_gravity_field: the ICGEM .gfc reader.
//
// Format: ICGEM, "Format of gravity field models" (Barthelmes & Foerste,
// GFZ Potsdam, ICGEM-Format-2023.pdf); SPEC section 8 states what swarmprop
// takes from it.
#include "environment/gravity_field.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "io/message_text.hpp"
#include "io/read_text_file.hpp"
#include "io/strict_number.hpp"
#include "swarmprop/errors.hpp"

namespace swarmprop::detail {

namespace {

// The blank-separated words of one line (spaces and tabs; ICGEM files align
// their columns with either).
std::vector<std::string_view> words_of(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_blank(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !is_blank(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

class gfc_parser {
public:
    gfc_parser(std::string_view source, int degree) : m_source(source), m_degree(degree) {}

    gravity_field parse(std::string_view text) {
        if (m_degree < 0) fail_file("degree " + std::to_string(m_degree) + " is negative");
        std::size_t pos = 0;
        bool in_header = true;
        while (pos < text.size()) {
            std::size_t end = text.find('\n', pos);
            if (end == std::string_view::npos) end = text.size();
            std::string_view line = text.substr(pos, end - pos);
            pos = end + 1;
            ++m_line;
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            if (line.find('\0') != std::string_view::npos) {
                fail("a NUL byte: this is not a text file");
            }
            if (in_header) {
                in_header = !header_line(line);
            } else {
                data_line(line);
            }
        }
        if (in_header) {
            fail_file("no line 'end_of_head': not an ICGEM .gfc file (or a truncated one)");
        }
        return std::move(m_field);
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw input_error(m_source + ":" + std::to_string(m_line) + ": " + what);
    }
    [[noreturn]] void fail_file(const std::string& what) const { throw input_error(m_source + ": " + what); }

    // A finite number, also in Fortran's 1.0D-06 form.
    double number(std::string_view word, const char* what) const {
        std::string text(word);
        for (char& c : text)
            if (c == 'D' || c == 'd') c = 'e';
        double value = 0.0;
        const number_status status = parse_double(text, value);
        if (status != number_status::ok || !std::isfinite(value)) {
            fail(std::string(what) + " " + shown(word) + " is not a finite number");
        }
        return value;
    }

    // Returns true at end_of_head (after checking the header).
    bool header_line(std::string_view line) {
        const auto words = words_of(line);
        if (words.empty()) return false;
        const std::string_view key = words[0];
        if (key == "end_of_head") {
            finish_header();
            return true;
        }
        const bool known = key == "earth_gravity_constant" || key == "radius" || key == "max_degree" || key == "norm";
        if (!known) return false;  // free text, modelname, tide_system, ...
        if (words.size() != 2) {
            fail("header key " + named(key) + " needs exactly one value, found " +
                 std::to_string(words.size() - 1));
        }
        const std::string_view value = words[1];
        if (key == "earth_gravity_constant") {
            once(m_gm.has_value(), key);
            m_gm = number(value, "earth_gravity_constant");
            if (!(*m_gm > 0.0)) fail("earth_gravity_constant " + shown(value) + " must be positive");
        } else if (key == "radius") {
            once(m_radius.has_value(), key);
            m_radius = number(value, "radius");
            if (!(*m_radius > 0.0)) fail("radius " + shown(value) + " must be positive");
        } else if (key == "max_degree") {
            once(m_max_degree.has_value(), key);
            std::uint64_t n = 0;
            if (parse_unsigned(value, n) != number_status::ok || n > 1'000'000) {
                fail("max_degree " + shown(value) + " is not a degree (an integer 0..1000000)");
            }
            m_max_degree = int(n);
        } else {
            once(m_norm_seen, key);
            m_norm_seen = true;
            if (value != "fully_normalized") {
                fail("norm " + shown(value) +
                     ": only fully_normalized coefficients are supported (SPEC section 8)");
            }
        }
        return false;
    }

    void once(bool seen, std::string_view key) const {
        if (seen) fail("header key " + named(key) + " appears twice");
    }

    void finish_header() {
        std::string missing;
        if (!m_gm) missing += " earth_gravity_constant";
        if (!m_radius) missing += " radius";
        if (!m_max_degree) missing += " max_degree";
        if (!missing.empty()) fail("the header (ending here) lacks the key(s)" + missing);
        if (m_degree > *m_max_degree) {
            fail_file("degree " + std::to_string(m_degree) + " requested, but the model's max_degree is " +
                      std::to_string(*m_max_degree));
        }
        m_field.gm = *m_gm;
        m_field.radius = *m_radius;
        m_field.degree = m_degree;
        m_field.file_max_degree = *m_max_degree;
        const std::size_t count = gravity_field::index(m_degree + 1, 0);
        m_field.c.assign(count, 0.0);
        m_field.s.assign(count, 0.0);
        m_seen.assign(count, false);
    }

    int degree_or_order(std::string_view word, const char* what) const {
        std::uint64_t n = 0;
        if (parse_unsigned(word, n) != number_status::ok) {
            fail(std::string(what) + " " + shown(word) + " is not a non-negative integer");
        }
        if (n > std::uint64_t(*m_max_degree)) {
            fail(std::string(what) + " " + shown(word) + " is beyond the header's max_degree " +
                 std::to_string(*m_max_degree));
        }
        return int(n);
    }

    void data_line(std::string_view line) {
        const auto words = words_of(line);
        if (words.empty()) return;
        const std::string_view key = words[0];
        if (key == "gfct" || key == "trnd" || key == "asin" || key == "acos") {
            fail(named(key) +
                 ": time-variable terms (ICGEM format 2.0) are not supported; use a static model "
                 "(gfc lines only)");
        }
        if (key != "gfc") fail("expected a 'gfc n m C S' line, found " + shown(line));
        if (words.size() < 5 || words.size() > 7) {
            fail("a gfc line has 5 to 7 fields (gfc n m C S [sigmaC sigmaS]), found " +
                 std::to_string(words.size()) + " in " + shown(line));
        }
        const int n = degree_or_order(words[1], "degree n");
        const int m = degree_or_order(words[2], "order m");
        if (m > n) fail("order m = " + std::to_string(m) + " exceeds degree n = " + std::to_string(n));
        const double c = number(words[3], "C");
        const double s = number(words[4], "S");
        for (std::size_t k = 5; k < words.size(); ++k) (void)number(words[k], "sigma");
        if (n > m_degree) return;  // beyond the requested degree: read (checked), not kept
        const std::size_t i = gravity_field::index(n, m);
        if (m_seen[i]) fail("the term n = " + std::to_string(n) + ", m = " + std::to_string(m) + " appears twice");
        m_seen[i] = true;
        if (n < 2) return;  // degree 0 and 1: not part of the non-central field
        m_field.c[i] = c;
        m_field.s[i] = m == 0 ? 0.0 : s;  // sin(0 lambda) = 0: S_n0 has no meaning
    }

    std::string m_source;
    int m_degree;
    std::size_t m_line = 0;
    std::optional<double> m_gm, m_radius;
    std::optional<int> m_max_degree;
    bool m_norm_seen = false;
    std::vector<bool> m_seen;
    gravity_field m_field;
};

}  // namespace

gravity_field parse_gravity_field(std::string_view text, std::string_view source, int degree) {
    return gfc_parser(source, degree).parse(text);
}

gravity_field read_gravity_field(const std::filesystem::path& path, int degree) {
    return parse_gravity_field(read_text_file(path), path.string(), degree);
}

}  // namespace swarmprop::detail
