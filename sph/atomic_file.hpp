// Whole-file writes that are never observed half-done.
//
// Output files (summary, .pvd, .vtp) are read by ParaView, plotting scripts and tests while a run
// is going or after it was killed; writing to a sibling temporary and renaming it over the target
// means a reader sees either the old complete file or the new complete file.
#pragma once

#include <filesystem>
#include <string_view>

namespace sph {

// Writes `content` to `path` + ".tmp" in the same directory, then renames it onto `path` (rename
// is atomic within one file system). Creates missing parent directories. No fsync: we protect
// against crashes of the program, not of the machine. Throws std::runtime_error naming the path
// and the errno text on failure; the temporary is removed in that case.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace sph
