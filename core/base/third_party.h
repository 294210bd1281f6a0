#pragma once
// The libraries the core links, with their versions (as built) and licences: shown in the GUI's About box
// and by `railflex --version`.
#include <string>
#include <vector>

namespace railflex {

struct ThirdPartyLibrary {
  std::string name;
  std::string version;  // empty when the library does not say
  std::string licence;  // SPDX identifier(s)
};

std::vector<ThirdPartyLibrary> coreLibraries();

}  // namespace railflex
