#pragma once
// Where a program finds the files it ships with (the UH-60A data, the plot
// scripts): share/rotorship/<relative> in the nearest folder above the running
// program. An installed program (P/bin/x) finds P/share/rotorship; a program in
// the build tree finds <build>/share/rotorship, which the configure step fills
// with links to the sources. No source path is compiled in, so an installed
// tree runs from any directory and can be moved.

#include <filesystem>
#include <string>

namespace rotorship::resources {

/// The running program's own path (/proc/self/exe).
std::filesystem::path program_path();

/// share/rotorship/<relative> above the running program; throws std::runtime_error
/// naming the places it looked if none holds it.
std::filesystem::path shared_data(const std::string& relative);

/// As shared_data, searching upward from `start` (a folder) instead of the program's folder.
std::filesystem::path shared_data_from(const std::filesystem::path& start, const std::string& relative);

}  // namespace rotorship::resources
