#pragma once
// FFTW's planner is not thread-safe (fftw_plan_*, fftw_destroy_plan; fftw_execute is): every plan in
// RailFlex is made and destroyed under this one lock, so a synthesis on a GUI worker and one on the engine
// thread may run at once.
#include <mutex>

namespace railflex {

std::mutex& fftwPlannerMutex();

}  // namespace railflex
