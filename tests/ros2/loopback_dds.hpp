#pragma once

// A loopback-only Cyclone DDS configuration for the ROS 2 tests: by default Cyclone picks the
// first real interface and discovers peers by multicast there, which a test must not do. This
// one uses interface `lo`, no multicast, the unicast peer 127.0.0.1, and a domain of its own per
// test process (so that two test runs on one machine do not see each other).

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace cellguard::test {

/// Writes the configuration into `dir` and returns the environment assignments for a child
/// process: "CYCLONEDDS_URI=file://... ROS_DOMAIN_ID=N ".
inline std::string loopbackDdsEnv(const std::filesystem::path& dir, int domain) {
  const std::filesystem::path file = dir / "cyclonedds_loopback.xml";
  std::ofstream(file) << "<CycloneDDS><Domain Id=\"any\">"
                         "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
                         "<AllowMulticast>false</AllowMulticast></General>"
                         "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
                         "<MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>"
                         "<Peers><Peer Address=\"127.0.0.1\"/></Peers></Discovery>"
                         "</Domain></CycloneDDS>\n";
  return "CYCLONEDDS_URI=file://" + file.string() + " ROS_DOMAIN_ID=" + std::to_string(domain) +
         " ";
}

/// A domain id for this process, 100..199 (ROS 2 allows 0..232).
inline int testDomain() { return 100 + static_cast<int>(::getpid() % 100); }

/// Sets the loopback configuration in this process's environment, before its first participant.
inline void useLoopbackDds(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "cyclonedds_loopback.xml";
  loopbackDdsEnv(dir, testDomain());
  ::setenv("CYCLONEDDS_URI", ("file://" + file.string()).c_str(), 1);
  ::setenv("ROS_DOMAIN_ID", std::to_string(testDomain()).c_str(), 1);
}

}  // namespace cellguard::test
