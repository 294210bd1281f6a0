// MiniProf .ban profiles, read as a rail and as a wheel.
#include "core/profile/profile_io.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  const auto path = fuzz::writeInput(data, size, "profile.ban");
  for (const auto side : {profile::ProfileSide::Rail, profile::ProfileSide::Wheel})
    fuzz::guarded([&] { (void)profile::readMiniProfProfile(path, side); });
  return 0;
}
