// FE import: Harwell-Boeing matrices (ANSYS HBMAT, with the fixture .mapping) against the unit cube of fixtures/
// (make_seeds.py), through importModel, the analysis matrices and the import check.
#include "fe_import_common.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  fe::io::ImportRequest request;
  request.mesh = fuzz::fixture("cube.inp");
  request.stiffness = fuzz::writeInput(data, size, "matrix.hb");
  request.dof_map = fuzz::fixture("cube.mapping");
  return fuzz::guarded([&] { fuzz::importAndCheck(request); });
}
