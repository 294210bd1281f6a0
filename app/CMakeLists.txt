# railflex: command line. Each subcommand is one file cli/cmd_*.cpp that registers itself.
file(GLOB RAILFLEX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(NOT RAILFLEX_GUI)
  # Commands that render need the VTK scene layer.
  list(FILTER RAILFLEX_CLI_SOURCES EXCLUDE REGEX "cmd_snapshot\\.cpp$|cmd_plot\\.cpp$|_scene\\.cpp$")
endif()
add_executable(railflex ${RAILFLEX_CLI_SOURCES})
target_link_libraries(railflex PRIVATE railflex_core CLI11::CLI11 railflex_warnings)
if(RAILFLEX_GUI)
  target_link_libraries(railflex PRIVATE railflex_scene)
  target_compile_definitions(railflex PRIVATE RAILFLEX_HAVE_SCENE=1)
  vtk_module_autoinit(TARGETS railflex MODULES ${VTK_LIBRARIES})

  set(CMAKE_AUTOMOC ON)
  add_executable(railflex-gui gui/main.cpp)
  # The window icon is compiled into railflex_widgets (ui/widgets/CMakeLists.txt); the launcher's comes from
  # the installed hicolor theme (cmake/RailflexInstall.cmake).
  target_link_libraries(railflex-gui PRIVATE railflex_widgets railflex_warnings)
  vtk_module_autoinit(TARGETS railflex-gui MODULES ${VTK_LIBRARIES})
endif()
