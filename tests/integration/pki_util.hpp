// A fresh PKI for the security tests, made by swarm_pki in a directory of its own.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swarm/app/process.hpp"

namespace swarm::testing {

/// swarm_pki init for agents 1-3 (and gs, tools) in a temporary directory named by `tag`.
inline std::string MakePki(const std::string& tag, bool faults = false) {
  namespace fs = std::filesystem;
  const std::string dir =
      fs::temp_directory_path() / ("swarm_pki_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  std::vector<std::string> argv = {
      std::string(SWARM_BIN_DIR) + "/swarm_pki", "init", "--dir", dir, "--agents", "1", "2", "3"};
  if (faults) argv.push_back("--allow-faults");
  std::string out;
  EXPECT_EQ(app::RunCommand(argv, &out), 0) << out;
  return dir;
}

}  // namespace swarm::testing
