# railflex_widgets: the Qt6 main window, editors and the Qt6 <-> VTK view widget.
set(CMAKE_AUTOMOC ON)
railflex_glob_sources(RAILFLEX_WIDGETS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB_RECURSE RAILFLEX_WIDGETS_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(railflex_widgets STATIC ${RAILFLEX_WIDGETS_SOURCES} ${RAILFLEX_WIDGETS_HEADERS})
target_link_libraries(railflex_widgets
  PUBLIC railflex_scene Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE railflex_warnings)
vtk_module_autoinit(TARGETS railflex_widgets MODULES ${VTK_LIBRARIES})

# Pictures compiled in (Qt's resource system, docs/gui.md): the application icon (:/icons/railflex-<size>.png),
# the toolbar icons (:/icons/actions/<name>-<size>.png, scripts/render-icons.sh) and the welcome page's
# pictures of the examples (:/examples/<example>.png, scripts/render-example-pictures.sh).
set(resources ${PROJECT_SOURCE_DIR}/resources)
file(GLOB app_icons CONFIGURE_DEPENDS ${resources}/icons/railflex-*.png)
file(GLOB action_icons CONFIGURE_DEPENDS ${resources}/icons/actions/*.png)
file(GLOB example_pictures CONFIGURE_DEPENDS ${resources}/examples/*.png)
qt_add_resources(railflex_widgets icons PREFIX /icons BASE ${resources}/icons FILES ${app_icons} ${action_icons})
qt_add_resources(railflex_widgets example_pictures PREFIX /examples BASE ${resources}/examples
                 FILES ${example_pictures})
