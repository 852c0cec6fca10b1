#pragma once
// Deterministic text for reports: numbers, Markdown and XML escaping, anchors. Every number in a
// report goes through fmt_num so that the same value is always the same characters (printf's %g in the
// "C" locale: glibc prints correctly rounded digits).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/fnv1a.hpp"  // fnv1a64_hex, which reports print beside files
#include "common/scalar.hpp"

namespace afsmc {

// `digits` significant digits, "%g" style; "n/a" for NaN, "inf"/"-inf"; -0 prints as 0.
std::string fmt_num(double x, int digits = 4);
// A list of numbers as "[a, b, c]".
std::string fmt_vec(const std::vector<double>& v, int digits = 4);
// A 3-vector as the list fmt_vec takes, and printed as fmt_vec prints it.
std::vector<double> std_vector(const Vec3<double>& v);
std::string fmt_vec3(const Vec3<double>& v, int digits = 4);
// Full precision (17 significant digits) for counterexamples meant to be replayed.
std::string fmt_exact(double x);

// Text safe inside a Markdown paragraph or table cell: escapes \ ` * _ [ ] < > | # and turns newlines
// into spaces (a table row is one line).
std::string md_escape(std::string_view text);
// Inline code: `text`, with a longer fence when the text itself contains backticks; '|' escaped so
// that it survives inside a table cell.
std::string md_code(std::string_view text);
// The anchor a code host (GitHub, GitLab) derives from a heading: lower case, spaces to '-', every
// character other than letters, digits, '-' and '_' dropped.
std::string md_anchor(std::string_view heading);

// Text safe inside XML attributes and element content: & < > " ' escaped, control characters other
// than tab/newline dropped (XML 1.0 forbids them), invalid UTF-8 bytes replaced by '?'.
std::string xml_escape(std::string_view text);

}  // namespace afsmc
