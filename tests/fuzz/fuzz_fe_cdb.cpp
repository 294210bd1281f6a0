// FE mesh import: ANSYS archives (.cdb) through importModel, the analysis matrices and the import check.
#include "fe_import_common.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  fe::io::ImportRequest request;
  request.mesh = fuzz::writeInput(data, size, "mesh.cdb");
  return fuzz::guarded([&] { fuzz::importAndCheck(request); });
}
