#pragma once

// What the ROS 1 tests share: the real roscore every test of a process runs against, as a
// fixture, and the bounded wait (tests/support/wait_for.hpp) for what arrives through it.

#include <gtest/gtest.h>

#include "tests/ros1/roscore_process.hpp"
#include "tests/support/wait_for.hpp"

namespace cellguard::test {

/// A test against the process's roscore (RosCore::instance()), started if it does not run.
/// A fixture deriving from it calls RosCoreTest::SetUp() first and returns on a fatal failure.
class RosCoreTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(RosCore::instance().start()) << "roscore did not start"; }
};

}  // namespace cellguard::test
