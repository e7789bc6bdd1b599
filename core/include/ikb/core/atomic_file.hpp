#pragma once
// The one file writer of ikbench: a file another tool or a later run reads is written under a
// temporary name and renamed into place, so that a failed or killed write leaves the old file or
// none, never half of one.
#include <filesystem>
#include <string>

namespace ikb {

// Writes `content` to `file` through `file`.tmp + rename; throws OutputError ("<file>: cannot open
// for writing", "... write failed (disk full?)", "... cannot rename into place: <why>").
void write_file_atomic(const std::filesystem::path& file, const std::string& content);

}  // namespace ikb
