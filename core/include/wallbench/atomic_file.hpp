#pragma once
// Whole-file outputs of `wallbench run` (summary.json, run.json, probe CSVs, VTK frames).
#include <filesystem>
#include <string>

namespace wallbench {

// Writes `text` to `path` atomically (temporary file + rename): a reader never sees half a file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace wallbench
