#include "coupling/protocol/host.hpp"

#include <cerrno>
#include <csignal>
#include <fstream>
#include <string>

#include <sys/types.h>
#include <unistd.h>

namespace rotorship::protocol {

std::string host_name() {
  // Read once per process: it is part of every temporary file name.
  static const std::string name = [] {
    char buffer[256] = {};
    if (gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return std::string("unknown-host");
    return std::string(buffer);
  }();
  return name;
}

long process_id() { return static_cast<long>(getpid()); }

bool process_alive(long pid) {
  if (pid <= 0) return true;  // unknown: only the peer timeout can tell
  if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  // A killed child that its parent has not reaped yet still answers kill(); its
  // state in /proc/<pid>/stat (the field after the parenthesised name) is Z.
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return true;
  const auto close = text.rfind(')');
  if (close == std::string::npos || close + 2 >= text.size()) return true;
  const char state = text[close + 2];
  return state != 'Z' && state != 'X';
}

}  // namespace rotorship::protocol
