// A fixture that fails a test on any error the core reports that the test did not declare,
// as MuJoCo's test fixture fails on unexpected warnings.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "stride/status.h"

namespace stride::test {

class CoreTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  /// Declares that the code under test will report `status` (once per call).
  void expect_core_error(Status status) { expected_.push_back(status); }

  /// Errors reported so far, in order.
  const std::vector<Status>& reported() const;

 private:
  std::vector<Status> expected_;
};

}  // namespace stride::test
