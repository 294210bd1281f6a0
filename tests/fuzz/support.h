#pragma once
// Shared by the fuzz targets (docs/reliability.md "Fuzzing"): the readers take paths, so each input is
// written to a file of the right extension in a scratch folder of this process, and the targets accept
// only railflex::InputError as the outcome of bad input. Anything else escapes and is a finding: libFuzzer
// reports it as a crash, the replay driver (replay_main.cpp) lets it end the test.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace railflex::fuzz {

// The process's scratch folder (created on first use, removed at exit). XDG_CACHE_HOME points into it
// so that nothing a target runs writes into the user's cache.
const std::filesystem::path& scratchDir();

// Writes the input to scratchDir() / name (replacing it) and returns the path.
std::filesystem::path writeInput(const uint8_t* data, size_t size, const std::string& name);

// The input as text.
inline std::string_view text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A fixture of tests/fuzz/fixtures (meshes the matrix and mode targets read their input against).
std::filesystem::path fixture(const std::string& name);

// Runs `body`; bad input (InputError) is the expected outcome of most inputs and is swallowed (printed
// when RAILFLEX_FUZZ_VERBOSE is set: to see why a seed is refused).
template <class F>
int guarded(F&& body);

}  // namespace railflex::fuzz

#include <cstdio>
#include <cstdlib>

#include "core/base/error.h"

template <class F>
int railflex::fuzz::guarded(F&& body) {
  static const bool verbose = std::getenv("RAILFLEX_FUZZ_VERBOSE") != nullptr;
  try {
    body();
  } catch (const railflex::InputError& e) {
    if (verbose) std::fprintf(stderr, "InputError: %s\n", e.what());
  }
  return 0;
}
