// FE import: NASTRAN punch files (.pch eigenvectors) against the unit cube of fixtures/ (make_seeds.py), through
// importModel, the analysis matrices and the import check.
#include "fe_import_common.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  fe::io::ImportRequest request;
  request.mesh = fuzz::fixture("cube.bdf");
  request.shapes = fuzz::writeInput(data, size, "modes.pch");
  return fuzz::guarded([&] { fuzz::importAndCheck(request); });
}
