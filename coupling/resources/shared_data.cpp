#include "coupling/resources/shared_data.hpp"

#include <stdexcept>
#include <system_error>

namespace rotorship::resources {

std::filesystem::path program_path() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the running program's path (/proc/self/exe): " + ec.message());
  return p;
}

std::filesystem::path shared_data_from(const std::filesystem::path& start, const std::string& relative) {
  std::string looked;
  for (std::filesystem::path dir = start;; dir = dir.parent_path()) {
    const std::filesystem::path candidate = dir / "share" / "rotorship" / relative;
    if (std::filesystem::exists(candidate)) return candidate;
    looked += "\n  " + candidate.string();
    if (dir == dir.parent_path() || dir.empty()) break;
  }
  throw std::runtime_error("shared data '" + relative + "' not found; looked in:" + looked +
                           "\n(an installed tree keeps it in <prefix>/share/rotorship; a build tree in <build>/share/rotorship)");
}

std::filesystem::path shared_data(const std::string& relative) {
  return shared_data_from(program_path().parent_path(), relative);
}

}  // namespace rotorship::resources
