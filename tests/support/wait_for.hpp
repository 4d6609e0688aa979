#pragma once

#include <chrono>
#include <thread>

namespace cellguard::test {

/// Polls `done` every 5 ms until it holds or `seconds` have passed; returns its last value:
/// the bounded wait of the tests that watch another thread or process.
template <class Predicate>
bool waitFor(Predicate done, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace cellguard::test
