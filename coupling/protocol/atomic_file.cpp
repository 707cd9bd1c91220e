#include "coupling/protocol/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "coupling/protocol/errors.hpp"
#include "coupling/protocol/host.hpp"

namespace rotorship::protocol {
namespace {

std::string errno_text(int err) { return std::string(std::strerror(err)); }

// Writes bytes to a fresh file at `path` (truncating any stale temporary).
void write_all(const std::string& path, std::string_view bytes, const std::string& what) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw ProtocolError(what + ": cannot create temporary " + path + ": " + errno_text(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(path.c_str());
      throw ProtocolError(what + ": cannot write temporary " + path + ": " + errno_text(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(path.c_str());
    throw ProtocolError(what + ": cannot close temporary " + path + ": " + errno_text(err));
  }
}

}  // namespace

std::string temporary_name(std::string_view name) {
  std::string temp;
  temp.reserve(name.size() + 64);
  temp.append(".").append(name).append(".").append(host_name()).append(".");
  // The thread id keeps two threads of one process (the heartbeat, or both
  // sides in one test process) off each other's temporaries.
  temp.append(std::to_string(process_id())).append(".").append(std::to_string(static_cast<long>(::gettid())));
  temp.append(".tmp");
  return temp;
}

void write_file_atomic(const std::filesystem::path& dir, std::string_view name, std::string_view bytes,
                       std::vector<std::string>* deferred_unlinks) {
  const std::string final_path = (dir / std::string(name)).string();
  const std::string temp_path = (dir / temporary_name(name)).string();
  write_all(temp_path, bytes, final_path);
  // Exchange first: on ext4, rename(2) over an existing file triggers the
  // auto_da_alloc "replace via rename" heuristic, which starts writeback of the
  // new data and costs ~1 ms per file on this project's VMs; an atomic
  // exchange of the two names (then unlinking the old content, now under the
  // temporary name) costs ~50 us. Where the target does not exist yet (ENOENT)
  // or the file system lacks RENAME_EXCHANGE (NFS, Lustre: EINVAL), plain
  // rename(2) does the same job.
  if (::renameat2(AT_FDCWD, temp_path.c_str(), AT_FDCWD, final_path.c_str(), RENAME_EXCHANGE) == 0) {
    if (deferred_unlinks) deferred_unlinks->push_back(temp_path);
    else ::unlink(temp_path.c_str());
    return;
  }
  if (::rename(temp_path.c_str(), final_path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_path.c_str());
    throw ProtocolError(final_path + ": cannot rename " + temp_path + " over it: " + errno_text(err));
  }
}

void unlink_all(std::vector<std::string>& paths) {
  for (const std::string& p : paths) ::unlink(p.c_str());
  paths.clear();
}

std::optional<std::string> read_file_if_exists(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return std::nullopt;
    throw ProtocolError(path.string() + ": cannot open: " + errno_text(errno));
  }
  struct stat st {};
  std::string text;
  if (::fstat(fd, &st) == 0 && st.st_size > 0) text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw ProtocolError(path.string() + ": cannot read: " + errno_text(err));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

bool create_file_exclusive(const std::filesystem::path& dir, std::string_view name, std::string_view bytes) {
  const std::string final_path = (dir / std::string(name)).string();
  const std::string temp_path = (dir / temporary_name(name)).string();
  write_all(temp_path, bytes, final_path);
  const int rc = ::link(temp_path.c_str(), final_path.c_str());
  const int err = errno;
  ::unlink(temp_path.c_str());
  if (rc == 0) return true;
  if (err == EEXIST) return false;
  throw ProtocolError(final_path + ": cannot create exclusively (link from " + temp_path + "): " + errno_text(err));
}

}  // namespace rotorship::protocol
