# Third-party packages, all from Debian 12 (see scripts/install-deps.sh).

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(SUNDIALS REQUIRED COMPONENTS cvode ida arkode nvecserial sunmatrixdense sunmatrixsparse
                                          sunlinsoldense sunlinsolklu)
find_package(TBB QUIET)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

# SuiteSparse 5.12 ships no CMake config: one INTERFACE target over its libraries.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_ss_libs)
foreach(lib cholmod klu umfpack amd colamd camd ccolamd btf suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND _ss_libs ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
add_library(railflex_suitesparse INTERFACE IMPORTED)
target_include_directories(railflex_suitesparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(railflex_suitesparse INTERFACE ${_ss_libs})

find_package(Spectra REQUIRED)
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)

# Gmsh C++ API (2D meshing of wheelset sections).
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(railflex_gmsh INTERFACE IMPORTED)
target_include_directories(railflex_gmsh INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(railflex_gmsh INTERFACE ${GMSH_LIBRARY})

# HDF5 as one target (FindHDF5 gives variables).
add_library(railflex_hdf5 INTERFACE IMPORTED)
target_include_directories(railflex_hdf5 INTERFACE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(railflex_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(railflex_hdf5 INTERFACE ${HDF5_C_DEFINITIONS})

if(RAILFLEX_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor CommonTransforms FiltersCore FiltersSources FiltersGeneral
    FiltersModeling IOImage IOGeometry IOXML ImagingCore InteractionStyle RenderingCore RenderingOpenGL2
    RenderingFreeType RenderingAnnotation RenderingContext2D RenderingContextOpenGL2 ChartsCore
    ViewsContext2D)
  # Visual meshes of bodies (STL, OBJ, glTF, ...) for the 3D view.
  find_package(assimp 5.2 REQUIRED)
endif()

if(RAILFLEX_TESTS)
  find_package(GTest REQUIRED)
endif()
if(RAILFLEX_BENCH)
  find_package(benchmark QUIET)
endif()
