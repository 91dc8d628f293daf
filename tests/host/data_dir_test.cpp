// Where the tools' default data comes from: $STRIDE_DATA_DIR first; an install's
// share/stride/data beside the binary's bin/; else the build tree's source data/. The install
// case runs a copy of this test binary from a fake prefix.
#include "stride/host/data_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace stride::host {
namespace {

namespace fs = std::filesystem;

class DataDir : public ::testing::Test {
 protected:
  void SetUp() override { ::unsetenv("STRIDE_DATA_DIR"); }
};

TEST_F(DataDir, TheEnvironmentWins) {
  ::setenv("STRIDE_DATA_DIR", "/opt/team/data", 1);
  EXPECT_EQ(data_dir(), "/opt/team/data");
  EXPECT_EQ(data_path("robots/hit2.urdf"), "/opt/team/data/robots/hit2.urdf");
  ::unsetenv("STRIDE_DATA_DIR");
}

TEST_F(DataDir, ABuildTreeUsesTheSourceData) {
  EXPECT_TRUE(fs::exists(data_path("robots/hit2.urdf"))) << data_dir();
  EXPECT_EQ(fs::canonical(data_dir()), fs::canonical(STRIDE_SOURCE_DIR "/data"));
}

// Run by InstalledBinaryUsesItsPrefixsShare in the copy: writes what data_dir() says.
TEST_F(DataDir, ReportsItself) {
  const char* report = std::getenv("STRIDE_DATA_DIR_REPORT");
  if (report == nullptr) GTEST_SKIP() << "only run from InstalledBinaryUsesItsPrefixsShare";
  std::ofstream(report) << data_dir();
}

TEST_F(DataDir, AnInstalledBinaryUsesItsPrefixsShare) {
  const fs::path prefix =
      fs::path(::testing::TempDir()) / ("stride_data_dir_" + std::to_string(::getpid()));
  fs::remove_all(prefix);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share/stride/data");
  const fs::path copy = prefix / "bin/data_dir_test";
  fs::copy_file(fs::read_symlink("/proc/self/exe"), copy);
  const fs::path report = prefix / "report.txt";
  const std::string command = "STRIDE_DATA_DIR_REPORT=" + report.string() + " " + copy.string() +
                              " --gtest_filter=DataDir.ReportsItself > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(report);
  std::stringstream said;
  said << in.rdbuf();
  EXPECT_EQ(fs::canonical(said.str()), fs::canonical(prefix / "share/stride/data"));
  fs::remove_all(prefix);
}

}  // namespace
}  // namespace stride::host
