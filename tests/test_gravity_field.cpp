// The ICGEM .gfc reader (SPEC section 8): a small hand-written file read
// exactly, every malformed input refused with file, line and value, and the
// shipped EGM2008 file carrying SPEC's leading coefficients bit for bit.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "environment/gravity_field.hpp"
#include "swarmprop/errors.hpp"

using namespace swarmprop;
using Catch::Matchers::Contains;
using detail::parse_gravity_field;

namespace {

const std::string head =
    "A hand-written test model (free text before the keys is allowed)\n"
    "begin_of_head ====\n"
    "modelname              tiny\n"
    "earth_gravity_constant 0.3986004415E+15\n"
    "radius                 0.63781363E+07\n"
    "max_degree             4\n"
    "norm                   fully_normalized\n"
    "tide_system            tide_free\n"
    "key  L  M  C  S  sigmaC sigmaS\n"
    "end_of_head ======\n";

// The message of the input_error that parsing `text` throws ("" if none).
std::string error_of(const std::string& text, int degree = 4) {
    try {
        (void)parse_gravity_field(text, "model.gfc", degree);
    } catch (const input_error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("gfc: a small file is read exactly; degrees 0 and 1 and absent terms are zero", "[gravity]") {
    const std::string text = head +
                             "gfc 0 0 1.0 0.0\n"
                             "gfc 1 1 0.5 0.5 0 0\n"
                             "gfc 2 0 -0.484165143790815e-03 0.0 1e-11 0\n"
                             "\n"
                             "gfc\t2\t2\t0.243938357328313e-05\t-0.140027370385934e-05\r\n"
                             "gfc 3 1 0.203046201047864D-05 0.248200415856872d-06\n"
                             "gfc 4 4 1e-7 -2e-7\n";
    const auto field = parse_gravity_field(text, "model.gfc", 3);
    CHECK(field.gm == 3.986004415e14);
    CHECK(field.radius == 6378136.3);
    CHECK(field.degree == 3);
    CHECK(field.file_max_degree == 4);
    CHECK(field.c.size() == detail::gravity_field::index(4, 0));
    CHECK(field.cbar(0, 0) == 0.0);
    CHECK(field.cbar(1, 1) == 0.0);
    CHECK(field.sbar(1, 1) == 0.0);
    CHECK(field.cbar(2, 0) == -0.484165143790815e-03);
    CHECK(field.cbar(2, 1) == 0.0);  // absent
    CHECK(field.cbar(2, 2) == 0.243938357328313e-05);
    CHECK(field.sbar(2, 2) == -0.140027370385934e-05);
    CHECK(field.cbar(3, 1) == 0.203046201047864e-05);  // Fortran exponent
    CHECK(field.sbar(3, 1) == 0.248200415856872e-06);
    CHECK(field.cbar(3, 3) == 0.0);
    // Without `norm` the ICGEM default (fully normalised) applies.
    std::string no_norm = text;
    no_norm.erase(no_norm.find("norm "), no_norm.find('\n', no_norm.find("norm ")) - no_norm.find("norm ") + 1);
    CHECK(parse_gravity_field(no_norm, "x", 4).cbar(4, 4) == 1e-7);
}

TEST_CASE("gfc: every malformed input is refused naming the file, the line and the value", "[gravity]") {
    const std::string body = "gfc 2 0 -4.8e-4 0\n";
    auto without = [&](const std::string& key) {
        std::string t = head;
        const auto at = t.find(key);
        t.erase(at, t.find('\n', at) - at + 1);
        return t + body;
    };
    CHECK_THAT(error_of(without("earth_gravity_constant")),
               Contains("model.gfc:9:") && Contains("earth_gravity_constant"));
    CHECK_THAT(error_of(without("radius")), Contains("model.gfc:9:") && Contains("radius"));
    CHECK_THAT(error_of(without("max_degree")), Contains("max_degree"));
    CHECK_THAT(error_of(head.substr(0, head.find("end_of_head")) + body),
               Contains("model.gfc:") && Contains("end_of_head"));
    std::string unnormalised = head;
    unnormalised.replace(unnormalised.find("fully_normalized"), 16, "unnormalized");
    CHECK_THAT(error_of(unnormalised + body),
               Contains("model.gfc:7:") && Contains("\"unnormalized\""));
    std::string bad_gm = head;
    bad_gm.replace(bad_gm.find("0.3986004415E+15"), 16, "0.39860.04415");
    CHECK_THAT(error_of(bad_gm + body), Contains("model.gfc:4:") && Contains("\"0.39860.04415\""));
    std::string negative_radius = head;
    negative_radius.replace(negative_radius.find("0.63781363E+07"), 14, "-1");
    CHECK_THAT(error_of(negative_radius + body), Contains("model.gfc:5:") && Contains("positive"));
    // Data lines: head is 10 lines, so the first data line is line 11.
    CHECK_THAT(error_of(head + "gfc 2 0 -4.8e-4x 0\n"),
               Contains("model.gfc:11:") && Contains("\"-4.8e-4x\""));
    CHECK_THAT(error_of(head + "gfc 2 0 nan 0\n"), Contains("model.gfc:11:") && Contains("\"nan\""));
    CHECK_THAT(error_of(head + body + "gfc 5 0 1e-7 0\n"),
               Contains("model.gfc:12:") && Contains("\"5\"") && Contains("max_degree 4"));
    CHECK_THAT(error_of(head + "gfc 3 4 1e-7 0\n"),
               Contains("model.gfc:11:") && Contains("m = 4 exceeds degree n = 3"));
    CHECK_THAT(error_of(head + "gfc -2 0 1e-7 0\n"), Contains("model.gfc:11:") && Contains("\"-2\""));
    CHECK_THAT(error_of(head + "gfc 2 0 1e-7\n"), Contains("model.gfc:11:") && Contains("found 4"));
    CHECK_THAT(error_of(head + body + body), Contains("model.gfc:12:") && Contains("twice"));
    CHECK_THAT(error_of(head + "gfct 2 0 1e-7 0 0 0 20000101\n"),
               Contains("model.gfc:11:") && Contains("time-variable"));
    CHECK_THAT(error_of(head + "hello world\n"),
               Contains("model.gfc:11:") && Contains("\"hello world\""));
    CHECK_THAT(error_of(head + body, 5), Contains("model.gfc: degree 5") && Contains("max_degree is 4"));
    std::string nul = "gfc 2 0 1e-7 0\n";
    nul[9] = '\0';
    CHECK_THAT(error_of(head + nul), Contains("model.gfc:11:") && Contains("NUL"));
    // An unreadable file: the path and the system's reason.
    try {
        (void)detail::read_gravity_field("/nonexistent/egm.gfc", 2);
        FAIL("no error");
    } catch (const input_error& e) {
        CHECK_THAT(e.what(), Contains("'/nonexistent/egm.gfc'") && Contains("No such file"));
    }
}

TEST_CASE("gfc: the shipped EGM2008 file carries SPEC section 8's values to the bit", "[gravity]") {
    const auto path = std::filesystem::path(SWARMPROP_SOURCE_DIR) / "data" / "EGM2008_90.gfc";
    const auto field = detail::read_gravity_field(path, 90);
    CHECK(field.file_max_degree == 90);
    CHECK(field.gm == 3.986004415e14);
    CHECK(field.radius == 6378136.3);
    CHECK(field.cbar(2, 0) == -4.84165143790815e-4);
    CHECK(field.cbar(3, 0) == 9.57161207093473e-7);
    CHECK(field.cbar(4, 0) == 5.39965866638991e-7);
    CHECK(field.cbar(5, 0) == 6.86702913736681e-8);
    CHECK(field.cbar(6, 0) == -1.49953927978527e-7);
    CHECK(field.cbar(2, 1) == -2.06615509074176e-10);
    CHECK(field.sbar(2, 1) == 1.38441389137979e-9);
    CHECK(field.cbar(2, 2) == 2.43938357328313e-6);
    CHECK(field.sbar(2, 2) == -1.40027370385934e-6);
    CHECK(field.cbar(90, 90) == 0.733188520723327e-09);  // the last line
    // Every term of degree 2..90 is present (none zero in EGM2008 but S_n0).
    int zeros = 0;
    for (int n = 2; n <= 90; ++n)
        for (int m = 0; m <= n; ++m) zeros += field.cbar(n, m) == 0.0 || (m > 0 && field.sbar(n, m) == 0.0);
    CHECK(zeros == 0);
}
