// The interface version, ABI tag and fingerprint as compiled into the host (core), for checking
// plugins.
#include "opspace/plugin/plugin_info.hpp"

namespace opspace {

int hostInterfaceVersion() {
  return OPSPACE_INTERFACE_VERSION;
}
const char* hostAbiTag() {
  return OPSPACE_ABI_TAG;
}
const char* hostFingerprint() {
  return OPSPACE_FINGERPRINT;
}

}  // namespace opspace
