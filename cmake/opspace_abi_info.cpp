// Build helper of the CMake package (cmake/OpspacePackage.cmake): writes the interface version
// and ABI tag compiled into libopspace_plugin as opspaceAbi.cmake, which the installed package
// compares with what opspace_add_plugin would build (cmake/OpspacePlugin.cmake).
#include <cstdio>

#include "opspace/plugin/plugin_info.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: opspace_abi_info OUT.cmake\n");
    return 2;
  }
  std::FILE* f = std::fopen(argv[1], "w");
  if (!f) {
    std::perror(argv[1]);
    return 1;
  }
  std::fprintf(f,
               "# Written at build time by opspace_abi_info from the built libopspace_plugin.\n"
               "set(OPSPACE_HOST_INTERFACE_VERSION %d)\n"
               "set(OPSPACE_HOST_ABI_TAG \"%s\")\n",
               opspace::hostInterfaceVersion(), opspace::hostAbiTag());
  return std::fclose(f) == 0 ? 0 : 1;
}
