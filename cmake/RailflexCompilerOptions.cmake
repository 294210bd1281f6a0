# Warnings, strict mode, sanitizers and ccache for every RailFlex target.

find_program(RAILFLEX_CCACHE ccache)
if(RAILFLEX_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RAILFLEX_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${RAILFLEX_CCACHE})
endif()

add_library(railflex_warnings INTERFACE)
target_compile_options(railflex_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual)
if(RAILFLEX_STRICT)
  target_compile_options(railflex_warnings INTERFACE -Werror)
endif()

# Fuzzing (tests/fuzz, docs/reliability.md): libFuzzer is clang's. Every target gets the coverage
# instrumentation libFuzzer steers by, and ASan + UBSan unless another sanitizer is asked for.
if(RAILFLEX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RAILFLEX_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 "
                        "-DCMAKE_C_COMPILER=clang-14 (scripts/fuzz.sh does this)")
  endif()
  if(NOT RAILFLEX_SANITIZER)
    set(RAILFLEX_SANITIZER "address,undefined")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(RAILFLEX_SANITIZER)
  # address,undefined is one build with both (what scripts/sanitize.sh address builds); thread stands alone.
  if(NOT RAILFLEX_SANITIZER MATCHES "^(address|undefined|address,undefined|thread)$")
    message(FATAL_ERROR
      "RAILFLEX_SANITIZER must be address, undefined, address,undefined or thread, got '${RAILFLEX_SANITIZER}'")
  endif()
  add_compile_options(-fsanitize=${RAILFLEX_SANITIZER} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RAILFLEX_SANITIZER})
  if(RAILFLEX_SANITIZER MATCHES "undefined")
    # A finding stops the test (a failing exit code) instead of a line in the log that nobody reads.
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

# Adds the sources of a target found under DIR (recursive) so that modules can grow by adding files.
function(railflex_glob_sources out dir)
  file(GLOB_RECURSE found CONFIGURE_DEPENDS ${dir}/*.cpp)
  set(${out} ${found} PARENT_SCOPE)
endfunction()
