// A DDS domain id private to this test process, so concurrent test runs do not meet.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

namespace swarm::testing {

/// One of domains 101..200 (0..100 are left to interactive runs) that no other test process
/// holds: each domain has a lock file, and this process keeps the lock of the one it takes until
/// it exits. The search starts at a place picked from the process id; a domain from the pid
/// alone met another test's once in a hundred pairs of concurrent tests, and two secured tests
/// with different authorities then handshook with each other's participants.
inline int PrivateDomain() {
  static const int domain = [] {
    const int start = static_cast<int>(getpid() % 100);
    for (int k = 0; k < 100; ++k) {
      const int d = 101 + (start + k) % 100;
      const std::string path = "/tmp/swarm-test-domain-" + std::to_string(d) + ".lock";
      const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock is held
      close(fd);
    }
    return 101 + start;  // every domain held: share one rather than fail
  }();
  return domain;
}

}  // namespace swarm::testing
