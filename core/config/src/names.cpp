#include "opspace/config/names.hpp"

namespace opspace {

const char* nameRule() {
  return "a name of 1 to 64 letters, digits, '.', '_' or '-', not starting with '.'";
}

bool isSafeName(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name[0] == '.') return false;
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

std::string checkedName(const YamlNode& n) {
  const std::string name = n.asString();
  if (!isSafeName(name)) {
    std::string shown = name.size() > 70 ? name.substr(0, 67) + "..." : name;
    n.fail(nameRule(), name.empty() ? std::string("an empty string") : "'" + shown + "'");
  }
  return name;
}

}  // namespace opspace
