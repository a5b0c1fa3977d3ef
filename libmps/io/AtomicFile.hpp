#pragma once
// Files that appear whole or not at all: written beside their destination
// under a temporary name, then renamed over it.

#include <filesystem>
#include <string>

namespace mps {

// The temporary name a writer should fill before commitFile().
std::filesystem::path temporaryPath(const std::filesystem::path& destination);
// Renames temporaryPath(destination) onto destination; throws on failure.
void commitFile(const std::filesystem::path& destination);
// Writes `contents` atomically.
void writeFileAtomically(const std::filesystem::path& destination, const std::string& contents);

}  // namespace mps
