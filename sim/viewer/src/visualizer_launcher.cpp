// bin/simbody-visualizer_d: the program Simbody's Visualizer starts (Debian's SimTKsimbody, built
// without NDEBUG, looks for this name first in the folder of the running program). It asks the
// kernel to end it with SIGTERM when the process that started it ends (PR_SET_PDEATHSIG outlives
// exec), then becomes the real simbody-visualizer with the same arguments. Simbody's own fork
// sets no such thing, so a viewer's owner ended by a signal (a bench's snapshot child on SIGTERM,
// any SIGKILL) would leave the window program running.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <sys/prctl.h>
#include <unistd.h>

// OPSPACE_VISUALIZER_PROGRAM, if set, names another program to become (tests/visual checks the
// parent-death signal with one that would otherwise outlive its parent).
int main(int argc, char** argv) {
  (void)argc;
  if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || ::getppid() == 1) return 1;  // already orphaned
  static char built_in[] = OPSPACE_SIMBODY_VISUALIZER;
  char* real = std::getenv("OPSPACE_VISUALIZER_PROGRAM");
  if (real == nullptr || *real == '\0') real = built_in;
  argv[0] = real;
  ::execv(real, argv);
  std::fprintf(stderr, "simbody-visualizer_d: cannot run %s: %s\n", real, std::strerror(errno));
  return 127;
}
