// A DDS domain id private to this test process, so concurrent test runs do not meet.
#pragma once

#include <unistd.h>

namespace swarm::testing {

/// Domains 101..200 (0..100 are left to interactive runs), picked from the process id.
inline int PrivateDomain() { return 101 + static_cast<int>(getpid() % 100); }

}  // namespace swarm::testing
