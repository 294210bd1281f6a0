#include "core/base/fftw_planner.h"

namespace railflex {

std::mutex& fftwPlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace railflex
