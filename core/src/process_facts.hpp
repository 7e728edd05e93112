#pragma once
// Facts of this process and machine that run.json and summary.json record.
#include <filesystem>
#include <string>

namespace wallbench {

std::string now_iso();  // UTC, ISO 8601: YYYY-MM-DDThh:mm:ssZ
std::string hostname();
// FNV-1a 64 of a file: identifies the exact plugin binary a run used.
std::string file_hash(const std::filesystem::path& file);
// This process's own peak resident set, in MB.
double peak_memory_mb();

}  // namespace wallbench
