#pragma once
// The case hash in `session`: both programs compare it with the hash of the
// case file they read, so that a run never couples two different cases.
// Same convention as casefile::CaseFile::content_hash() and tools/runner's
// case_hash(): FNV-1a over the file's bytes with prime 1099511628211 and
// offset basis 1469598103934665603, as 16 lowercase hex digits. (That basis is
// the project's, one digit short of the standard FNV-1a 64 basis
// 14695981039346656037; what matters is that launcher and programs agree.)

#include <filesystem>
#include <string>
#include <string_view>

namespace rotorship::protocol {

/// The project's FNV-1a 64 variant of `bytes` (see above), 16 lowercase hex digits.
std::string fnv1a64_hex(std::string_view bytes);

/// fnv1a64_hex of the file's bytes: an identity check between the launcher
/// and the two programs, not a security hash. Throws ProtocolError naming the
/// file if it cannot be read.
std::string case_file_hash(const std::filesystem::path& file);

}  // namespace rotorship::protocol
