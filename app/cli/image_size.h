#pragma once
// The --size option of the commands that render (WIDTHxHEIGHT in pixels).
#include <string>
#include <utility>

namespace railflex::cli {

// Throws InputError (option --size) unless `text` is WIDTHxHEIGHT with each in 16..8192.
std::pair<int, int> parseImageSize(const std::string& text);

}  // namespace railflex::cli
