#include "core/track/fftw_planner.h"

namespace railflex::track {

std::mutex& fftwPlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace railflex::track
