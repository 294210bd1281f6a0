// The About box names every library RailFlex links, with its version where the library states one and its
// licence (issue 16 item 1): the GPL ones (FFTW, Gmsh, UMFPACK) decide how the binary may be passed on.
#include <gtest/gtest.h>

#include <QtGlobal>

#include "ui/widgets/about_text.h"

namespace railflex::widgets {
namespace {

TEST(AboutText, NamesTheLinkedLibrariesWithVersionsAndLicences) {
  const QString text = aboutText();
  for (const char* expected : {"RailFlex", "Qt", "VTK", "Eigen", "SUNDIALS", "HDF5", "FFTW", "Gmsh", "SuiteSparse",
                               "GPL-2.0-or-later", "LGPL-3.0-only", "BSD-3-Clause", "MPL-2.0"})
    EXPECT_TRUE(text.contains(expected)) << expected;
  EXPECT_TRUE(text.contains(qVersion()));
  EXPECT_TRUE(text.contains("6.4.1")) << "the SUNDIALS of Debian 12";
}

}  // namespace
}  // namespace railflex::widgets
