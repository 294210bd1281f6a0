// Text / CSV profile tables (y z in mm), read as a wheel and as a rail, plain and mirrored / flipped.
#include "core/profile/profile_io.h"
#include "support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railflex;
  const auto path = fuzz::writeInput(data, size, "profile.txt");
  fuzz::guarded([&] { (void)profile::readProfileFile(path, profile::ProfileSide::Wheel); });
  profile::TableOptions options;
  options.mirror_y = true;
  options.flip_z = true;
  fuzz::guarded([&] { (void)profile::readTableProfile(path, profile::ProfileSide::Rail, options); });
  return 0;
}
