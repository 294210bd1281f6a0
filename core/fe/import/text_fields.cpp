#include "core/fe/import/text_fields.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace railflex::fe::io {

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

std::string upperCase(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string> splitFields(std::string_view line, char separator) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const auto at = line.find(separator, start);
    out.push_back(trimmed(line.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start)));
    if (at == std::string_view::npos) break;
    start = at + 1;
  }
  return out;
}

std::vector<std::string> splitWhitespace(std::string_view line) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t b = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > b) out.emplace_back(line.substr(b, i - b));
  }
  return out;
}

void splitWhitespace(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t b = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > b) tokens.push_back(line.substr(b, i - b));
  }
}

std::string fixedField(std::string_view line, size_t pos, size_t width) {
  if (pos >= line.size()) return {};
  return trimmed(line.substr(pos, width));
}

bool parseReal(std::string_view text, double& value) {
  // Fast path: plain C notation without blanks (most matrix entries). NaN and infinities are no numbers of
  // a model: both paths refuse them (from_chars and strtod read "nan" and "inf").
  if (!text.empty() && text.front() != '+' && !std::isspace(static_cast<unsigned char>(text.front()))) {
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec == std::errc() && r.ptr == text.data() + text.size()) return std::isfinite(value);
  }
  std::string s = trimmed(text);
  if (s.empty()) return false;
  for (auto& c : s)
    if (c == 'D' || c == 'd') c = 'E';
  // NASTRAN: a sign after the mantissa without E starts the exponent.
  if (s.find_first_of("Ee") == std::string::npos) {
    const auto sign = s.find_first_of("+-", 1);
    if (sign != std::string::npos) s = s.substr(0, sign) + std::string(1, 'E') + s.substr(sign);
  }
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(value);
}

bool parseInteger(std::string_view text, long& value) {
  if (!text.empty() && std::isdigit(static_cast<unsigned char>(text.front()))) {  // fast path
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec == std::errc() && r.ptr == text.data() + text.size()) return true;
  }
  const std::string s = trimmed(text);
  const char* b = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(b, s.data() + s.size(), value);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

double realField(std::string_view text, const LineReader& in, std::string_view what) {
  double v = 0;
  if (!parseReal(text, v)) in.fail(fmt::format("expected a number for {}, got \"{}\"", what, trimmed(text)));
  return v;
}

long integerField(std::string_view text, const LineReader& in, std::string_view what) {
  long v = 0;
  if (!parseInteger(text, v)) in.fail(fmt::format("expected an integer for {}, got \"{}\"", what, trimmed(text)));
  return v;
}

}  // namespace railflex::fe::io
