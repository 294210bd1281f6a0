#pragma once
// Small text helpers shared by the importers: trimming, case folding, splitting, and number parsing
// (including Fortran/NASTRAN exponents "1.5-3", "2.D+4") that names the line on failure.
#include <string>
#include <string_view>
#include <vector>

#include "core/fe/import/line_reader.h"

namespace railflex::fe::io {

std::string trimmed(std::string_view s);
std::string upperCase(std::string_view s);
// Comma-separated fields, each trimmed; a trailing empty field is kept (it matters for continuations).
std::vector<std::string> splitFields(std::string_view line, char separator);
// Whitespace-separated tokens.
std::vector<std::string> splitWhitespace(std::string_view line);
// The same into a reused buffer of views into `line` (hot loops over matrix files).
void splitWhitespace(std::string_view line, std::vector<std::string_view>& tokens);
// Fixed-width field [pos, pos + width) of `line`, trimmed; empty when the line is shorter.
std::string fixedField(std::string_view line, size_t pos, size_t width);

// Real number in C, Fortran (D exponent) or NASTRAN notation (exponent without E: "1.5-3", "-.2+1").
// Returns false if `text` is not a number.
bool parseReal(std::string_view text, double& value);
bool parseInteger(std::string_view text, long& value);

// The same, failing through the reader with "expected <what>, got "<text>"".
double realField(std::string_view text, const LineReader& in, std::string_view what);
long integerField(std::string_view text, const LineReader& in, std::string_view what);

}  // namespace railflex::fe::io
