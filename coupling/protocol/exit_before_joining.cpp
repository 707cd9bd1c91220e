#include "coupling/protocol/exit_before_joining.hpp"

#include "coupling/protocol/atomic_file.hpp"
#include "coupling/protocol/exchange_access.hpp"
#include "coupling/protocol/host.hpp"
#include "coupling/protocol/peer_files.hpp"
#include "coupling/protocol/session.hpp"

namespace rotorship::protocol {

bool report_exit_before_joining(Side side, const std::filesystem::path& exchange_dir, const std::string& reason) {
  try {
    // Owner-only: a side that failed before reading its case does not know
    // coupling.shared_group; a directory it may not trust gets nothing.
    const ExchangeAccess& access = ExchangeAccess::owner_only();
    std::error_code ec;
    if (exchange_dir.empty() || !std::filesystem::exists(exchange_dir / "session", ec)) return false;
    access.check_directory(exchange_dir);
    const SessionInfo session = read_session(exchange_dir, access);
    if (read_file_if_exists(exchange_dir / file_name_hello(side), access)) return false;
    ExitRecord r;
    r.side = side;
    r.run = session.run;
    r.status = ExitStatus::error;
    r.host = host_name();
    r.pid = process_id();
    r.step = k_no_step;
    r.reason = reason;
    return create_file_exclusive(exchange_dir, file_name_exit(side), format_exit(r), access);
  } catch (...) {
    return false;
  }
}

}  // namespace rotorship::protocol
