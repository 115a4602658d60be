// Process plumbing: a teardown that hangs (a middleware deadlock) still ends the process.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "swarm/app/process.hpp"

namespace swarm::app {
namespace {

TEST(ExitIfTeardownHangs, AHungTeardownEndsWithTheGivenCode) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ExitIfTeardownHangs(0.2, 7);
    for (;;) pause();  // a teardown that never returns
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST(ExitIfTeardownHangs, AQuickExitIsNotDisturbed) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ExitIfTeardownHangs(5.0, 7);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

}  // namespace
}  // namespace swarm::app
