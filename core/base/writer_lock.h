#pragma once
// One writer per output file: an exclusive lock on the file itself, taken before the file is truncated,
// so a second run writing the same path stops with a clear message instead of destroying the first
// run's results (docs/reliability.md). Linux open-file-description locks (F_OFD_SETLK): held as long as
// this object lives, released by the kernel when the process dies (a killed run leaves no stale lock),
// and independent of HDF5's own flock.
#include <cstdint>
#include <filesystem>

namespace railflex {

class WriterLock {
 public:
  // Opens (creating if missing, never truncating) and locks `file`; throws SystemError naming the file
  // when another process holds the lock or the file cannot be opened.
  explicit WriterLock(const std::filesystem::path& file);
  ~WriterLock();
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

  // The current size of the locked file in bytes.
  std::uintmax_t fileSize() const;
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

}  // namespace railflex
