// The host loader of data/hal/c3024.yaml: the shipped file, both links, and one-line errors that
// name the file, the section and the key.
#include "stride/host/c3024_config.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <fstream>
#include <string>

#include "stride/host/error.h"

namespace stride::host {
namespace {

using hal::c3024::LinkKind;

std::string write_temp(const std::string& text) {
  static int counter = 0;
  const std::string path = ::testing::TempDir() + "c3024_" + std::to_string(getpid()) + "_" +
                           std::to_string(counter++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path, const std::string& link = "") {
  try {
    load_c3024_settings(path, link);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(C3024Config, ShippedFileLoadsBothLinks) {
  const std::string path = std::string(STRIDE_SOURCE_DIR) + "/data/hal/c3024.yaml";
  const C3024Settings motion = load_c3024_settings(path);
  EXPECT_EQ(motion.device, "/dev/ttyUSB0");
  EXPECT_EQ(motion.link.kind, LinkKind::kMotionCode);
  EXPECT_EQ(motion.link.baud, 9600u);
  EXPECT_EQ(motion.link.torque_on_code, hal::c3024::kNoMotionCode);
  EXPECT_EQ(motion.link.max_motion_code, 127);
  const C3024Settings streaming = load_c3024_settings(path, "streaming");
  EXPECT_EQ(streaming.link.kind, LinkKind::kStreaming);
  EXPECT_EQ(streaming.link.baud, 115200u);
  EXPECT_EQ(streaming.link.retries, 2);
  EXPECT_TRUE(hal::c3024::valid(streaming.link));
}

TEST(C3024Config, ErrorsNameFileSectionAndKey) {
  const std::string base =
      "link: streaming\nstreaming: {baud: 115200, reply_timeout_ms: 20, write_timeout_ms: 100, "
      "retries: 2}\n";
  EXPECT_EQ(error_of(write_temp(base)), "");
  std::string p = write_temp(
      "link: streaming\nstreaming: {baud: 12345, reply_timeout_ms: 20, "
      "write_timeout_ms: 100, retries: 2}\n");
  EXPECT_NE(error_of(p).find(p + ": streaming: baud 12345 is not a standard rate"),
            std::string::npos)
      << error_of(p);
  p = write_temp(
      "link: streaming\nstreaming: {baud: 115200, reply_timeout_ms: 0, "
      "write_timeout_ms: 100, retries: 2}\n");
  EXPECT_NE(error_of(p).find("'reply_timeout_ms' = 0 is outside [1, 10000]"), std::string::npos)
      << error_of(p);
  p = write_temp(
      "link: streaming\nstreaming: {baud: fast, reply_timeout_ms: 20, "
      "write_timeout_ms: 100, retries: 2}\n");
  EXPECT_NE(error_of(p).find("streaming.baud: 'fast' is not an integer"), std::string::npos)
      << error_of(p);
  p = write_temp("link: carrier_pigeon\n");
  EXPECT_NE(error_of(p).find("link 'carrier_pigeon' is neither"), std::string::npos);
  p = write_temp("link: motion_code\n");
  EXPECT_NE(error_of(p).find("missing section 'motion_code'"), std::string::npos) << error_of(p);
  p = write_temp("streaming: {}\n");
  EXPECT_NE(error_of(p).find("missing key 'link'"), std::string::npos);
  p = write_temp("link: [unclosed\n");
  EXPECT_NE(error_of(p).find("not valid YAML"), std::string::npos) << error_of(p);
  EXPECT_NE(error_of("/nonexistent/c3024.yaml").find("cannot open"), std::string::npos);
  p = write_temp(
      "link: motion_code\nmotion_code: {baud: 9600, reply_timeout_ms: 100, "
      "write_timeout_ms: 200, retries: 1, max_code: 127, torque_on_code: 300}\n");
  EXPECT_NE(error_of(p).find("'torque_on_code' = 300 is outside [0, 254]"), std::string::npos)
      << error_of(p);
}

}  // namespace
}  // namespace stride::host
