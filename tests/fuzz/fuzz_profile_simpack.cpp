// SIMPACK profiles: the input read as a wheel (.prw) and as a rail (.prr) profile.
#include "core/profile/profile_io.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  for (const char* name : {"profile.prw", "profile.prr"}) {
    const auto path = fuzz::writeInput(data, size, name);
    fuzz::guarded([&] { (void)profile::readProfileFile(path, profile::ProfileSide::Rail); });
  }
  return 0;
}
