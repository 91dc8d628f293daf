// The termios back-end's error paths that need no hardware (a missing device, a file that is not
// a tty, a baud rate termios lacks, calls on a closed port), and the monotonic clock.
#include "stride/hal/linux/termios_serial_port.h"

#include <errno.h>
#include <gtest/gtest.h>

#include "core_errors.h"
#include "stride/hal/linux/monotonic_clock.h"

namespace stride::hal {
namespace {

class LinuxBackendTest : public stride::test::CoreTest {};

TEST_F(LinuxBackendTest, MissingSerialDeviceIsAnIoError) {
  TermiosSerialPort port;
  expect_core_error(Status::kIoError);
  EXPECT_EQ(port.open("/dev/stride-no-such-tty", 9600), Status::kIoError);
  EXPECT_EQ(port.last_errno(), ENOENT);
  EXPECT_FALSE(port.is_open());
}

TEST_F(LinuxBackendTest, NonTtyIsRefused) {
  TermiosSerialPort port;
  expect_core_error(Status::kIoError);
  EXPECT_EQ(port.open("/dev/null", 9600), Status::kIoError);
  EXPECT_EQ(port.last_errno(), ENOTTY);
  EXPECT_FALSE(port.is_open());
}

TEST_F(LinuxBackendTest, OddBaudRateIsNotSupported) {
  TermiosSerialPort port;
  expect_core_error(Status::kNotSupported);
  EXPECT_EQ(port.open("/dev/null", 12345), Status::kNotSupported);
  EXPECT_TRUE(termios_supports_baud(9600));
  EXPECT_TRUE(termios_supports_baud(115200));
  EXPECT_FALSE(termios_supports_baud(14400));
}

TEST_F(LinuxBackendTest, ClosedPortReportsIoError) {
  TermiosSerialPort port;
  std::uint8_t byte = 0;
  std::size_t got = 7;
  expect_core_error(Status::kIoError);
  expect_core_error(Status::kIoError);
  EXPECT_EQ(port.write(&byte, 1, 10), Status::kIoError);
  EXPECT_EQ(port.read(&byte, 1, got, 10), Status::kIoError);
  EXPECT_EQ(got, 0u);
  EXPECT_EQ(port.discard_input(), 0u);
}

TEST_F(LinuxBackendTest, MonotonicClockNeverGoesBackwards) {
  MonotonicClock clock;
  std::uint64_t last = clock.now_us();
  for (int n = 0; n < 1000; ++n) {
    const std::uint64_t now = clock.now_us();
    ASSERT_GE(now, last);
    last = now;
  }
  EXPECT_GT(last, 0u);
}

}  // namespace
}  // namespace stride::hal
