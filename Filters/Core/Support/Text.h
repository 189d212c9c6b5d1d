// Text for messages: numbers a reader can take in, and bytes from a file made safe to print.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pqmesh
{

/// `value` with at most `digits` significant digits, as printf's %g writes it ("1e+308", not 309
/// digits; "inf", "-inf", "nan").
std::string FormatNumber(double value, int digits = 6);

/// `bytes` (say, a token read from a file) safe for a terminal and a one-line message: every
/// byte outside printable ASCII (control characters, escape sequences, NUL, non-ASCII) shown as
/// \xNN, and text beyond `maximum` bytes cut to "...".
std::string PrintableText(const std::string& bytes, std::size_t maximum = 40);

/// Parses `text` as finite numbers separated by commas ("2,0.7,1.4"; locale-independent, a
/// leading '+' allowed). False with `problem` set (naming the item) when one is missing, is not
/// a number, is not finite, or does not fit a double (too large, or too close to 0).
bool ParseNumberList(const std::string& text, std::vector<double>& numbers, std::string& problem);

/// `text` with its control characters (below 0x20, and 0x7F: escape sequences, carriage
/// returns, bells) shown as \xNN; other bytes, UTF-8 included, are kept.
std::string WithoutControlCharacters(const std::string& text);

} // namespace pqmesh
