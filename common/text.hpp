#pragma once
// Text that reaches a user: numbers in shortest round-trip form, and echoed input made safe to print.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace afsmc {

// The shortest decimal that reads back as the same double ("1e-320", "0.1", "-0"); "nan", "inf", "-inf".
// Unlike std::to_string, a tiny value does not print as "-0.000000".
std::string format_number(double x);

// A value taken from the input, for an error message: in double quotes, with quotes, backslashes,
// control characters, NUL and bytes >= 0x7f escaped (\n, \t, \xNN), and cut after `max_bytes` input
// bytes with the full length appended. A message built from it cannot truncate (NUL), reach the
// terminal as control codes, or grow with the input.
std::string quote_input(std::string_view text, std::size_t max_bytes = 64);

// "a, b, c" of the first `max_names` names, each as quote_input() would cut it when it is not a plain
// short name, then "... (N in all)": a list of what is defined that stays short however many there are.
std::string name_list(const std::vector<std::string>& names, std::size_t max_names = 10);

// A whole message made safe to print on one line: control characters and NUL escaped, cut at
// `max_bytes`. The last guard in main() for messages that embed text from libraries.
std::string printable_message(std::string_view text, std::size_t max_bytes = 2000);

}  // namespace afsmc
