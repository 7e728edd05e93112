#include "run_checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "wallbench/errors.hpp"

namespace wallbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// step_<N>.cbor or kept_step_<N>.cbor → N (−1 for anything else).
std::int64_t step_of(const fs::path& file, bool* kept = nullptr) {
  const std::string name = file.filename().string();
  if (file.extension() != ".cbor") return -1;
  const bool is_kept = name.rfind("kept_step_", 0) == 0;
  const std::size_t start = is_kept ? 10 : name.rfind("step_", 0) == 0 ? 5 : std::string::npos;
  if (start == std::string::npos) return -1;
  const std::string digits = name.substr(start, name.size() - start - 5);
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return -1;
  if (kept) *kept = is_kept;
  return std::stoll(digits);
}

// Temporary file, fsync, rename: the checkpoint survives a kill at any moment, and a crash of the
// machine after the rename (a checkpoint is what a lost job is resumed from).
void write_durably(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError(tmp.string(), std::string("cannot write a checkpoint: ") + std::strerror(errno),
                     "check that the output folder is writable");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fs::remove(tmp);
      throw InputError(tmp.string(), std::string("cannot write a checkpoint: ") + std::strerror(err),
                       "free disk space or choose another --out");
    }
    done += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  fs::rename(tmp, path);
}

std::vector<fs::path> checkpoints_newest_first(const fs::path& folder) {
  std::vector<std::pair<std::int64_t, fs::path>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::int64_t step = step_of(e.path());
    if (step >= 0) found.emplace_back(step, e.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<fs::path> files;
  for (auto& f : found) files.push_back(std::move(f.second));
  return files;
}

json parse(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open the checkpoint", "check the path");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json j;
  try {
    j = json::from_cbor(bytes);
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("is not a readable checkpoint: ") + e.what(),
                     "pass a checkpoint written by `wallbench run` (time.checkpoint_every), or its run folder");
  }
  if (!j.is_object() || j.value("format", "") != kRunCheckpointFormat)
    throw InputError(
        file.string(),
        "is not a wallbench run checkpoint (format " + (j.is_object() ? j.value("format", std::string("?")) : std::string("?")) + ")",
        "pass a checkpoint written by `wallbench run`, or its run folder");
  return j;
}

}  // namespace

CheckpointFolder::CheckpointFolder(const fs::path& run_folder) : folder_(run_folder / "checkpoints") {
  fs::create_directories(folder_);
  for (const auto& e : fs::directory_iterator(folder_))
    if (e.path().extension() == ".tmp") fs::remove(e.path());  // left by a kill during a write
}

fs::path CheckpointFolder::write(std::int64_t step, const json& state, bool keep) {
  char name[64];
  std::snprintf(name, sizeof name, "%sstep_%012lld.cbor", keep ? "kept_" : "", static_cast<long long>(step));
  const fs::path file = folder_ / name;
  write_durably(file, json::to_cbor(state));
  int periodic = 0;
  for (const auto& f : checkpoints_newest_first(folder_)) {
    bool kept = false;
    step_of(f, &kept);
    if (!kept && ++periodic > 2) fs::remove(f);
  }
  return file;
}

json read_run_checkpoint(const fs::path& path, fs::path& file) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    file = path;
    return parse(path);
  }
  if (!fs::is_directory(path, ec))
    throw InputError(path.string(), "does not exist", "pass a checkpoint file or the output folder of the run to resume");
  const fs::path folder = fs::is_directory(path / "checkpoints") ? path / "checkpoints" : path;
  const auto files = checkpoints_newest_first(folder);
  if (files.empty())
    throw InputError(folder.string(), "holds no checkpoint (step_<N>.cbor)",
                     "set time.checkpoint_every for runs you may need to resume; this one must start again");
  for (const auto& f : files) {
    try {
      file = f;
      return parse(f);
    } catch (const InputError& e) {
      std::fprintf(stderr, "wallbench: warning: %s; trying the checkpoint before it\n", e.what());
    }
  }
  throw InputError(folder.string(), "holds no readable checkpoint", "the run must start again");
}

fs::path run_folder_of(const fs::path& checkpoint_file) { return checkpoint_file.parent_path().parent_path(); }

// A checkpoint resumes only the run that wrote it: same scenario (every resolved key), plugin and
// parameters. The first difference is named.
void check_checkpoint_matches(const json& cp, const Scenario& scenario, const ParameterSet& params, const std::string& plugin,
                              const fs::path& file) {
  const auto differ = [&](const json& was, const json& now, const std::string& what) {
    if (was == now) return;
    const json patch = json::diff(was, now);
    const std::string path = patch.empty() ? "" : patch[0].value("path", "");
    throw InputError(file.string(),
                     "was written by a run with another " + what + " (first difference at " + (path.empty() ? "/" : path) + ")",
                     "resume with the scenario, --set overrides and --boundary the run was started with (its run.json lists them)");
  };
  differ(cp.at("scenario"), scenario.resolved, "scenario");
  differ(cp.at("plugin").at("name"), json(plugin), "boundary plugin");
  differ(cp.at("plugin").at("parameters"), params.values(), "set of plugin parameters");
}

}  // namespace wallbench
