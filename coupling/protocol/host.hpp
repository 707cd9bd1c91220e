#pragma once
// This process's identity (host name, pid) and a same-host liveness test.

#include <string>

namespace rotorship::protocol {

/// gethostname(), or "unknown-host" if it fails.
std::string host_name();

/// getpid().
long process_id();

/// True unless process `pid` on this host is known to be gone: kill(pid, 0)
/// reports ESRCH, or /proc/<pid>/stat shows a zombie (state Z or X).
bool process_alive(long pid);

}  // namespace rotorship::protocol
