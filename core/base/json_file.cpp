#include "core/base/json_file.h"

#include <algorithm>

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex {

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Byte offset -> line and column for the message.
    const size_t offset = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    if (auto p = what.find("parse error"); p != std::string::npos) {
      if (auto colon = what.find(": ", p); colon != std::string::npos) what = what.substr(colon + 2);
    }
    throw InputError(file, fmt::format("line {}, column {}", line, column), "malformed JSON: " + what);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the range of a double ("number overflow parsing '1e999'"): the parser gives no offset,
    // so the line is where the number's text first appears.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::string token = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    const std::string location =
        at == std::string::npos ? "" : fmt::format("line {}", 1 + std::count(text.begin(), text.begin() + at, '\n'));
    throw InputError(file, location,
                     fmt::format("number {} is beyond the range of a double: expected a finite number", token));
  }
}

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const char* why = std::filesystem::exists(file) ? "cannot be read" : "does not exist";
    throw InputError(file.string(), "", fmt::format("file {}", why));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseJsonText(buffer.str(), file.string());
}

void writeTextFileAtomic(const std::filesystem::path& file, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw SystemError(fmt::format("{}: cannot write (folder missing or not writable)", file.string()));
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw SystemError(fmt::format("{}: write failed (disk full?)", file.string()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw SystemError(fmt::format("{}: cannot replace file: {}", file.string(), ec.message()));
  }
}

void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& document) {
  writeTextFileAtomic(file, document.dump(2) + "\n");
}

}  // namespace railflex
