#pragma once
// The case hash in `session`: both programs compare it with the hash of the
// case file they read, so that a run never couples two different cases.

#include <filesystem>
#include <string>

namespace rotorship::protocol {

/// "crc32:<8 hex digits>:<size in bytes>" of the file's bytes: an identity
/// check between the launcher and the two programs, not a security hash.
/// Throws ProtocolError naming the file if it cannot be read.
std::string case_file_hash(const std::filesystem::path& file);

}  // namespace rotorship::protocol
