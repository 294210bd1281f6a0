#include "app/cli/image_size.h"

#include <regex>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex::cli {

std::pair<int, int> parseImageSize(const std::string& text) {
  static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
  std::smatch m;
  if (std::regex_match(text, m, pattern)) {
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    if (w >= 16 && h >= 16 && w <= 8192 && h <= 8192) return {w, h};
  }
  throw InputError("", "--size",
                   fmt::format("expected WIDTHxHEIGHT in pixels, each 16..8192 (e.g. 1280x720), got \"{}\"", text));
}

}  // namespace railflex::cli
