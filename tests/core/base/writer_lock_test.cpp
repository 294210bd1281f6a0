// One writer per result file (issue 15 item 4): a second lock on the same file fails with a message naming
// it, also within one process, and the lock is gone with the object that held it.
#include "core/base/writer_lock.h"

#include <sys/resource.h>

#include <fstream>

#include <gtest/gtest.h>

#include "core/base/disk_room.h"
#include "core/base/error.h"
#include "test_support.h"

using railflex::WriterLock;

TEST(WriterLock, ASecondWriterIsRefusedUntilTheFirstIsGone) {
  const auto file = railflex::testing::scratchDir() / "results.h5";
  std::ofstream(file) << "earlier results";
  {
    const WriterLock first(file);
    EXPECT_EQ(first.fileSize(), 15u);  // taking the lock does not truncate
    try {
      const WriterLock second(file);
      ADD_FAILURE() << "a second writer got the lock";
    } catch (const railflex::SystemError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string() + ": another run is writing"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(WriterLock{file});
}

TEST(WriterLock, AMissingFolderIsNamed) {
  const auto file = railflex::testing::scratchDir() / "missing" / "results.h5";
  try {
    const WriterLock lock(file);
    ADD_FAILURE() << "locked a file in a missing folder";
  } catch (const railflex::SystemError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": cannot create the result file"), std::string::npos)
        << e.what();
  }
}

TEST(DiskRoom, TheFileSizeLimitBoundsTheRoom) {
  const auto file = railflex::testing::scratchDir() / "results.h5";
  const WriterLock lock(file);
  EXPECT_GT(railflex::roomToGrow(lock.fd(), 0), 0u);
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit limited = saved;
  limited.rlim_cur = 1 << 20;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  EXPECT_EQ(railflex::roomToGrow(lock.fd(), 1000), (1u << 20) - 1000);
  EXPECT_EQ(railflex::roomToGrow(lock.fd(), 2 << 20), 0u);
  setrlimit(RLIMIT_FSIZE, &saved);
}
