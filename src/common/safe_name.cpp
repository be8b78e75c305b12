#include "lc3sim/common/safe_name.h"

#include <cctype>

namespace lc3sim {

bool IsSafeName(const std::string& name, size_t max_length) {
  if (name.empty() || name.size() > max_length || name[0] == '.') return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  }
  return true;
}

const char* SafeNameRule() {
  return "names may hold letters, digits, '_', '-', '.', do not start with '.' and have at "
         "most 100 characters";
}

}  // namespace lc3sim
