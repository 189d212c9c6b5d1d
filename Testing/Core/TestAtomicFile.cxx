// Atomic output: the target appears complete or not at all; an existing file survives a failure.
#include "BadMeshes.h"
#include "Support/AtomicFile.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace pqmesh
{
namespace
{

TEST(AtomicFile, WritesAndReplaces)
{
  const testing::TemporaryFolder folder;
  const std::string target = folder.File("out.txt");
  WriteFileAtomically(target, "first");
  EXPECT_EQ(testing::ReadBytes(target), "first");
  WriteFileAtomically(target, "second");
  EXPECT_EQ(testing::ReadBytes(target), "second");
  // Nothing else is left in the folder.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.Path()),
              std::filesystem::directory_iterator()),
    1);
}

TEST(AtomicFile, UncommittedWritesLeaveNoTrace)
{
  const testing::TemporaryFolder folder;
  const std::string target = folder.File("kept.txt");
  testing::WriteBytes(target, "original");
  std::string temporary;
  {
    AtomicFile file(target);
    temporary = file.TemporaryPath();
    EXPECT_EQ(std::filesystem::path(temporary).parent_path(), std::filesystem::path(folder.Path()));
    EXPECT_EQ(std::filesystem::path(temporary).filename().string()[0], '.');
    std::ofstream(temporary) << "partial";
    // Destroyed without Commit(), as when writing fails half way.
  }
  EXPECT_FALSE(std::filesystem::exists(temporary));
  EXPECT_EQ(testing::ReadBytes(target), "original");
}

TEST(AtomicFile, ClearErrors)
{
  const testing::TemporaryFolder folder;
  EXPECT_THROW(AtomicFile(folder.File("no/such/folder/x.txt")), FileError);
  EXPECT_THROW(AtomicFile{ folder.Path() }, FileError);
  AtomicFile nothing(folder.File("never.txt"));
  EXPECT_THROW(nothing.Commit(), FileError); // nothing was written
  EXPECT_FALSE(std::filesystem::exists(folder.File("never.txt")));
}

} // namespace
} // namespace pqmesh
