// host::write_file_atomically and host::PendingFile: the whole file or the old one, through a
// temporary that no planted file or symlink can redirect.
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "stride/host/cli.h"
#include "test_files.h"

namespace {

// A fresh empty folder of this test's own.
std::string fresh_dir(const std::string& name) {
  const std::string dir = testing::TempDir() + "/file_write_test_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  EXPECT_EQ(::mkdir(dir.c_str(), 0755), 0) << dir;
  return dir;
}

TEST(WriteFileAtomically, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const std::string dir = fresh_dir("replace");
  const std::string path = dir + "/out.json";
  stride::host::write_file_atomically(path, "first\n");
  stride::host::write_file_atomically(path, "second\n");
  EXPECT_EQ(stride::test::read_text_file(path), "second\n");
  DIR* d = ::opendir(dir.c_str());
  int files = 0;
  while (dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") {
      ++files;
      EXPECT_EQ(name, "out.json");
    }
  }
  ::closedir(d);
  EXPECT_EQ(files, 1);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);  // as a plain create, not mkstemp's 0600
}

TEST(WriteFileAtomically, NeverWritesThroughAPlantedSymlink) {
  const std::string dir = fresh_dir("symlink");
  const std::string victim = dir + "/victim.txt";
  { std::ofstream(victim) << "someone else's file\n"; }
  const std::string path = dir + "/out.json";
  ASSERT_EQ(::symlink(victim.c_str(), (path + ".tmp").c_str()), 0);
  stride::host::write_file_atomically(path, "ours\n");
  EXPECT_EQ(stride::test::read_text_file(path), "ours\n");
  EXPECT_EQ(stride::test::read_text_file(victim), "someone else's file\n");
}

TEST(WriteFileAtomically, AMissingFolderIsAnErrorNamingThePath) {
  const std::string path = testing::TempDir() + "/no/such/folder/out.json";
  try {
    stride::host::write_file_atomically(path, "x");
    FAIL() << "no error";
  } catch (const stride::host::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open for writing", 0), 0u) << e.what();
  }
}

int entries(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  int n = 0;
  while (dirent* e = ::readdir(d))
    n += std::string(e->d_name) != "." && std::string(e->d_name) != "..";
  ::closedir(d);
  return n;
}

// A writer that opens by name (a video) writes the temporary, which keeps the extension; only
// commit() puts it in place, and a pending file given up leaves the old file and no temporary.
TEST(PendingFile, ReplacesOnlyWhenCommitted) {
  const std::string dir = fresh_dir("pending");
  const std::string path = dir + "/run.avi";
  { std::ofstream(path) << "the earlier run\n"; }
  {
    stride::host::PendingFile file(path);
    EXPECT_EQ(file.temporary_path().substr(file.temporary_path().size() - 4), ".avi");
    EXPECT_TRUE(file.close());
    { std::ofstream(file.temporary_path()) << "half a run"; }
  }  // an error on the way: never committed
  EXPECT_EQ(stride::test::read_text_file(path), "the earlier run\n");
  EXPECT_EQ(entries(dir), 1);
  {
    stride::host::PendingFile file(path);
    ASSERT_EQ(::write(file.fd(), "new run\n", 8), 8);
    file.commit();
  }
  EXPECT_EQ(stride::test::read_text_file(path), "new run\n");
  EXPECT_EQ(entries(dir), 1);
}

}  // namespace
