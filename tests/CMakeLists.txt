# Test executables by convention: in each folder under tests/, files named
#   *_test.cpp -> label unit, *_validation.cpp -> validation, *_long.cpp -> long,
#   *_render.cpp -> render, *_gui.cpp -> gui.
# One executable per folder and label; every GoogleTest case becomes one ctest test.
include(GoogleTest)

add_library(railflex_test_support INTERFACE)
target_include_directories(railflex_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(railflex_test_support INTERFACE
  RAILFLEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAILFLEX_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  RAILFLEX_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Leaks inside third-party libraries are not ours to fix (tests/lsan.supp).
set(RAILFLEX_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
# The GUI's runs go to the build tree, not beside the examples in the source tree (docs/gui.md "Results").
list(APPEND RAILFLEX_TEST_ENVIRONMENT "RAILFLEX_RESULTS_ROOT=${PROJECT_BINARY_DIR}/test-runs")

function(railflex_add_test_folder folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  string(REPLACE "/" "_" stem ${folder})
  foreach(pair "test;unit" "validation;validation" "long;long" "render;render" "gui;gui")
    list(GET pair 0 suffix)
    list(GET pair 1 label)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_${suffix}.cpp)
    if(sources)
      set(exe test_${stem}_${label})
      add_executable(${exe} ${sources})
      target_link_libraries(${exe} PRIVATE ${ARG_LIBS} railflex_test_support GTest::gtest GTest::gtest_main
                                            railflex_warnings)
      set(timeout 600)
      if(label STREQUAL "long")
        set(timeout 7200)
      endif()
      # Some tests run the command-line program as a user would.
      add_dependencies(${exe} railflex)
      gtest_discover_tests(${exe} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                           PROPERTIES LABELS ${label} TIMEOUT ${timeout} ENVIRONMENT "${RAILFLEX_TEST_ENVIRONMENT}"
                           DISCOVERY_TIMEOUT 60)
    endif()
  endforeach()
endfunction()

# Every folder under tests/core and tests/app (recursively) is a core-level test folder.
file(GLOB_RECURSE core_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/* ${CMAKE_CURRENT_SOURCE_DIR}/app/*)
list(APPEND core_folders app)
foreach(folder ${core_folders})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    railflex_add_test_folder(${folder} LIBS railflex_core)
  endif()
endforeach()

# The static-correction test edits an .rfmodal with HDF5 to make a file of the format before its record.
target_link_libraries(test_core_fe_unit PRIVATE railflex_hdf5)

if(RAILFLEX_GUI)
  file(GLOB_RECURSE ui_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/ui/*)
  foreach(folder ${ui_folders})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
      railflex_add_test_folder(${folder} LIBS railflex_widgets Qt6::Test)
    endif()
  endforeach()
  # The playback test removes /run/scenario from a result file with HDF5 (a file of an older tool).
  target_link_libraries(test_ui_widgets_gui PRIVATE railflex_hdf5)
endif()

# Fuzz targets of the input readers and the replay of their corpora (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# The layer order (docs/development.md): every include of core/, ui/ and app/ follows it, and the check
# itself catches a violation.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.IncludesFollowTheLayerOrder
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.CheckCatchesAViolation
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py --self-test)
set_tests_properties(layers.IncludesFollowTheLayerOrder layers.CheckCatchesAViolation PROPERTIES LABELS unit)

# The Debian package as a user gets it (docs/development.md "Install and package"): built by CPack,
# unpacked into a scratch root, its programs run an installed example and render a snapshot.
add_test(NAME package.DebianPackageInstallsAndRuns COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-package.sh
                                                           ${PROJECT_BINARY_DIR})
set_tests_properties(package.DebianPackageInstallsAndRuns PROPERTIES LABELS package TIMEOUT 600)
