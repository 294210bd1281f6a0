#pragma once
// How many more bytes a file may grow by: the free space of its file system for this user and the
// process's file size limit (RLIMIT_FSIZE, `ulimit -f`), whichever is smaller. The result file's
// recorder checks it before every flush so that a full disk stops the run with a readable file
// instead of a truncated one (docs/reliability.md).
#include <cstdint>
#include <filesystem>

namespace railflex {

// `fd` is the open file, `size` its current size in bytes.
std::uintmax_t roomToGrow(int fd, std::uintmax_t size);
// The room a new file in `folder` has (free space and file size limit); the maximum when unknown.
std::uintmax_t roomInFolder(const std::filesystem::path& folder);

}  // namespace railflex
