// opspace_process: a child gets its arguments as given (no shell), the streams and folder asked
// for, and the descriptors kept; a fed child reads what we send; waitChildFor ends one that
// overstays; pollChild frees the slot of each child it reaps.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "opspace/process/children.hpp"
#include "opspace/process/find_program.hpp"

namespace opspace {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Children : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/opspace_children_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    sh_ = findProgram("sh");
    ASSERT_FALSE(sh_.empty());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_, sh_;
};

TEST_F(Children, ArgumentsReachTheProgramAsGivenWithoutAShell) {
  ChildIo io;
  io.output_file = dir_ + "/out.txt";
  // $0 is the first argument after -c's script: printed as it is, not expanded or split.
  EXPECT_EQ(runChild({sh_, "-c", "printf '%s|' \"$0\" \"$1\"", "a; echo b", "$HOME *"}, io), 0);
  EXPECT_EQ(readAll(io.output_file), "a; echo b|$HOME *|");
}

TEST_F(Children, StreamsFolderAndExitCode) {
  std::ofstream(dir_ + "/in.txt") << "from stdin\n";
  ChildIo io;
  io.input_file = dir_ + "/in.txt";
  io.output_file = dir_ + "/out.txt";
  io.error_file = dir_ + "/err.txt";
  io.cwd = dir_;
  EXPECT_EQ(runChild({sh_, "-c", "cat; pwd; echo oops >&2; exit 3"}, io), 3);
  char real[4096];
  ASSERT_NE(::realpath(dir_.c_str(), real), nullptr);
  EXPECT_EQ(readAll(io.output_file), "from stdin\n" + std::string(real) + "\n");
  EXPECT_EQ(readAll(io.error_file), "oops\n");
}

// spawnFedChild: what we send is the child's input, closing the feed ends it, the feed is not
// inherited by a later child, and a send after the child ended returns an error, no SIGPIPE.
TEST_F(Children, AFedChildReadsWhatWeSendUntilWeClose) {
  ChildIo io;
  io.output_file = dir_ + "/out.txt";
  const FedChild c = spawnFedChild({sh_, "-c", "cat; echo end"}, io);
  ASSERT_GT(c.pid, 0);
  const std::string line = "go\n";
  ASSERT_EQ(::send(c.feed, line.data(), line.size(), MSG_NOSIGNAL),
            static_cast<ssize_t>(line.size()));
  ChildIo later;  // a child started meanwhile does not hold the feed open: were it inherited,
  later.output_file = dir_ + "/later.txt";  // cat would wait for this one, and be killed below
  const pid_t other = spawnChild({sh_, "-c", "sleep 60"}, later);
  ::close(c.feed);
  const int status = waitChildFor(c.pid, std::chrono::seconds(20));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(readAll(io.output_file), "go\nend\n");
  waitChildFor(other, std::chrono::milliseconds(0), SIGTERM);

  const FedChild gone = spawnFedChild({sh_, "-c", "exit 0"});
  int st = 0;
  ASSERT_EQ(waitChild(gone.pid, st), gone.pid);
  EXPECT_LT(::send(gone.feed, line.data(), line.size(), MSG_NOSIGNAL), 0);  // EPIPE, no signal
  ::close(gone.feed);
}

TEST_F(Children, OutputAndErrorTogetherWithoutErrorFile) {
  ChildIo io;
  io.output_file = dir_ + "/log.txt";
  EXPECT_EQ(runChild({sh_, "-c", "echo one; echo two >&2"}, io), 0);
  EXPECT_EQ(readAll(io.output_file), "one\ntwo\n");
}

TEST_F(Children, AProgramThatCannotRunExitsWith127) {
  EXPECT_EQ(runChild({dir_ + "/no-such-program"}), 127);
  EXPECT_EQ(findProgram("no-such-program-opspace"), "");
  EXPECT_EQ(findProgram(dir_ + "/no-such-program"), "");
}

TEST_F(Children, KeptDescriptorIsInheritedOthersAreNot) {
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
  int other[2];
  ASSERT_EQ(::pipe2(other, O_CLOEXEC), 0);
  ChildIo io;
  io.keep_fds = {fds[1]};
  const std::string script = "echo kept >&" + std::to_string(fds[1]) + " && ! (echo x >&" +
                             std::to_string(other[1]) + ") 2>/dev/null";
  EXPECT_EQ(runChild({sh_, "-c", script}, io), 0);
  ::close(fds[1]);
  char buf[16] = {};
  EXPECT_EQ(::read(fds[0], buf, sizeof buf - 1), 5);
  EXPECT_STREQ(buf, "kept\n");
  for (const int fd : {fds[0], other[0], other[1]}) ::close(fd);
}

TEST_F(Children, WaitChildForEndsAChildPastItsTime) {
  const pid_t quick = spawnChild({sh_, "-c", "exit 4"});
  const int status = waitChildFor(quick, std::chrono::seconds(10));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t slow = spawnChild({sh_, "-c", "exec sleep 30"});
  EXPECT_EQ(waitChildFor(slow, std::chrono::milliseconds(100)), -1);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
  EXPECT_EQ(::kill(slow, 0), -1);  // reaped: no such process
}

// The sweep supervisor reaps its workers with pollChild: more children in turn than the registry
// holds at once (1024) must still start.
TEST_F(Children, PollChildReapsAndFreesTheSlot) {
  int status = 0;
  EXPECT_EQ(pollChild(status), -1);  // no child
  const std::string t = findProgram("true");
  ASSERT_FALSE(t.empty());
  for (int i = 0; i < 1100; ++i) {
    const pid_t pid = spawnChild({t});
    pid_t r = 0;
    while ((r = pollChild(status)) == 0) ::usleep(100);
    ASSERT_EQ(r, pid) << "child " << i;
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
}

}  // namespace
}  // namespace opspace
