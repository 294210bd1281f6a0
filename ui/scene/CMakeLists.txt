# railflex_scene: VTK pipelines from core data and offscreen snapshots. No Qt.
railflex_glob_sources(RAILFLEX_SCENE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR})
add_library(railflex_scene STATIC ${RAILFLEX_SCENE_SOURCES})
target_link_libraries(railflex_scene PUBLIC railflex_core ${VTK_LIBRARIES} PRIVATE assimp::assimp railflex_warnings)
vtk_module_autoinit(TARGETS railflex_scene MODULES ${VTK_LIBRARIES})
