#pragma once

// What the ROS 1 tests share: the real roscore every test of a process runs against, as a
// fixture, and a bounded wait for what arrives through it.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/ros1/roscore_process.hpp"

namespace cellguard::test {

/// Polls `done` every 10 ms until it holds or `seconds` have passed; returns its last value.
template <class Predicate>
bool waitFor(Predicate done, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

/// A test against the process's roscore (RosCore::instance()), started if it does not run.
/// A fixture deriving from it calls RosCoreTest::SetUp() first and returns on a fatal failure.
class RosCoreTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(RosCore::instance().start()) << "roscore did not start"; }
};

}  // namespace cellguard::test
