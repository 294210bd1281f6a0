#include "core/fe/import/imported_model.h"

#include <algorithm>

namespace railflex::fe::io {

int ImportedModel::fixedCount() const {
  return static_cast<int>(std::count(fixed.begin(), fixed.end(), true));
}

}  // namespace railflex::fe::io
