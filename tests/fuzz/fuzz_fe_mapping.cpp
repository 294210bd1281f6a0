// FE import: ANSYS equation mappings (.mapping, with a Harwell-Boeing stiffness of the cube) against the unit cube of
// fixtures/ (make_seeds.py), through importModel, the analysis matrices and the import check.
#include "fe_import_common.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  fe::io::ImportRequest request;
  request.mesh = fuzz::fixture("cube.inp");
  request.stiffness = fuzz::fixture("cube.hb");
  request.dof_map = fuzz::writeInput(data, size, "matrix.mapping");
  return fuzz::guarded([&] { fuzz::importAndCheck(request); });
}
