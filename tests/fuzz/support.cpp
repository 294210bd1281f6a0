#include "support.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace railflex::fuzz {

namespace {
struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    std::string pattern = (std::filesystem::temp_directory_path() / "railflex-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a scratch folder in /tmp");
    dir = pattern;
    setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};
}  // namespace

const std::filesystem::path& scratchDir() {
  static const Scratch scratch;
  return scratch.dir;
}

std::filesystem::path writeInput(const uint8_t* data, size_t size, const std::string& name) {
  const auto path = scratchDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("cannot write the fuzz input " + path.string());
  return path;
}

std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(RAILFLEX_FUZZ_DIR) / "fixtures" / name;
}

}  // namespace railflex::fuzz
