#pragma once
// Reading and writing JSON documents as files: parse errors carry line and column, writes are
// atomic (temporary file, then rename) so a failed save never leaves half a file.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace railflex {

// Parses a JSON file; throws InputError ("file: line L, column C: ...") on unreadable or malformed input.
nlohmann::json readJsonFile(const std::filesystem::path& file);
// Parses JSON text; `file` only names the source in errors.
nlohmann::json parseJsonText(const std::string& text, const std::string& file);
// Writes `document` (indented) to `file` atomically; throws SystemError when it cannot.
void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& document);
// Writes any text atomically.
void writeTextFileAtomic(const std::filesystem::path& file, const std::string& text);

}  // namespace railflex
