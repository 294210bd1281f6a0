# Fuzz targets of the input readers (docs/reliability.md "Fuzzing"). Each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput; its seed corpus is corpus/<name>/.
# * Always (any compiler): fuzz_replay_<name>, the target with replay_main.cpp, which feeds every file of
#   corpus/<name> through it once; a unit test each (fuzz.<name>.ReplaysCorpus). A crash, an uncaught
#   exception other than InputError or a hang there fails the default suite.
# * RAILFLEX_FUZZ=ON (clang): fuzz_<name>, the libFuzzer program (scripts/fuzz.sh runs campaigns).
add_library(railflex_fuzz_support STATIC support.cpp)
target_link_libraries(railflex_fuzz_support PUBLIC railflex_core PRIVATE railflex_warnings)
target_compile_definitions(railflex_fuzz_support PRIVATE RAILFLEX_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

file(GLOB fuzz_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_targets})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name ${stem})
  set(libs railflex_fuzz_support railflex_warnings)
  if(name STREQUAL "rfmodal")
    list(APPEND libs railflex_hdf5)  # edits the file it reads
  endif()
  add_executable(fuzz_replay_${name} ${source} replay_main.cpp)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${libs})
  add_test(NAME fuzz.${name}.ReplaysCorpus COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name}.ReplaysCorpus PROPERTIES LABELS unit TIMEOUT 300
                       ENVIRONMENT "${RAILFLEX_TEST_ENVIRONMENT}")
  if(RAILFLEX_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_link_libraries(fuzz_${name} PRIVATE ${libs})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
