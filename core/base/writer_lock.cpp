#include "core/base/writer_lock.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex {

WriterLock::WriterLock(const std::filesystem::path& file) {
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw SystemError(fmt::format("{}: cannot create the result file ({}; folder missing or not writable)",
                                  file.string(), std::strerror(errno)));
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;  // l_start = l_len = 0: the whole file
  if (::fcntl(fd_, F_OFD_SETLK, &lock) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EAGAIN || error == EACCES)
      throw SystemError(fmt::format(
          "{}: another run is writing this result file; it is left as it is (wait for that run, or give this "
          "one another output folder or output.file)",
          file.string()));
    throw SystemError(fmt::format("{}: cannot lock the result file ({})", file.string(), std::strerror(error)));
  }
}

WriterLock::~WriterLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

std::uintmax_t WriterLock::fileSize() const {
  struct stat st {};
  return ::fstat(fd_, &st) == 0 ? static_cast<std::uintmax_t>(st.st_size) : 0;
}

}  // namespace railflex
