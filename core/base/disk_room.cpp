#include "core/base/disk_room.h"

#include <sys/resource.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <limits>

namespace railflex {

namespace {
std::uintmax_t capByFileSizeLimit(std::uintmax_t room, std::uintmax_t size) {
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const auto cap = static_cast<std::uintmax_t>(limit.rlim_cur);
    room = std::min(room, cap > size ? cap - size : 0);
  }
  return room;
}
}  // namespace

std::uintmax_t roomToGrow(int fd, std::uintmax_t size) {
  std::uintmax_t room = std::numeric_limits<std::uintmax_t>::max();
  struct statvfs fs {};
  if (::fstatvfs(fd, &fs) == 0) room = static_cast<std::uintmax_t>(fs.f_bavail) * fs.f_frsize;
  return capByFileSizeLimit(room, size);
}

std::uintmax_t roomInFolder(const std::filesystem::path& folder) {
  std::uintmax_t room = std::numeric_limits<std::uintmax_t>::max();
  struct statvfs fs {};
  const auto dir = folder.empty() ? std::filesystem::path(".") : folder;
  if (::statvfs(dir.c_str(), &fs) == 0) room = static_cast<std::uintmax_t>(fs.f_bavail) * fs.f_frsize;
  return capByFileSizeLimit(room, 0);
}

}  // namespace railflex
