#pragma once
// What `railflex modal` does with imported files short of the eigen-solution: read everything the
// request names, assemble the analysis matrices (with a material from the file, as the command does)
// and check the import.
#include "core/fe/import/import_model.h"

namespace railflex::fuzz {

inline void importAndCheck(const fe::io::ImportRequest& request) {
  const auto model = fe::io::importModel(request);
  fe::IsotropicMaterial material;
  if (model.material) material = *model.material;
  const auto sys = fe::io::analysisMatrices(model, material, fe::AssemblyOptions{});
  (void)fe::io::checkImport(model, sys.K, sys.M);
}

}  // namespace railflex::fuzz
