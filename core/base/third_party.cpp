#include "core/base/third_party.h"

#include <string>

#include <H5public.h>
#include <Spectra/Util/Version.h>
#include <SuiteSparse_config.h>
#include <fftw3.h>
#include <fmt/format.h>
#include <gmsh.h>
#include <sundials/sundials_config.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#if __has_include(<oneapi/tbb/version.h>)
#include <oneapi/tbb/version.h>
#define RAILFLEX_HAVE_TBB_VERSION 1
#endif

namespace railflex {

std::vector<ThirdPartyLibrary> coreLibraries() {
  auto dotted = [](int a, int b, int c) { return fmt::format("{}.{}.{}", a, b, c); };
  std::vector<ThirdPartyLibrary> out = {
      {"Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION), "MPL-2.0"},
      {"Spectra", dotted(SPECTRA_MAJOR_VERSION, SPECTRA_MINOR_VERSION, SPECTRA_PATCH_VERSION), "MPL-2.0"},
      {"SuiteSparse (CHOLMOD, UMFPACK, KLU)",
       dotted(SUITESPARSE_MAIN_VERSION, SUITESPARSE_SUB_VERSION, SUITESPARSE_SUBSUB_VERSION),
       "LGPL-2.1-or-later AND GPL-2.0-or-later"},
      {"SUNDIALS (CVODE, IDA)", SUNDIALS_VERSION, "BSD-3-Clause"},
      {"ARPACK-NG", "", "BSD-3-Clause"},
      {"HDF5", dotted(H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE), "BSD-3-Clause"},
      {"FFTW", fftw_version, "GPL-2.0-or-later"},
      {"Gmsh", GMSH_API_VERSION, "GPL-2.0-or-later"},
      {"fmt", dotted(FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100), "MIT"},
      {"nlohmann/json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH),
       "MIT"},
  };
#ifdef RAILFLEX_HAVE_TBB_VERSION
  out.push_back({"oneTBB", TBB_VERSION_STRING, "Apache-2.0"});
#endif
  return out;
}

}  // namespace railflex
