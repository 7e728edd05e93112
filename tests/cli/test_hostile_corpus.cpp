// The hostile corpus (tests/bad_input/): every file there is bad input and must be refused the one
// way bad input is refused — exit code 2, one message naming the file and the JSON path, what is
// wrong and how to fix it, no summary.json — never a crash, a hang, or a result. expected.json says
// what each file is and what its message must contain; a file it does not list fails the test, so
// an added file cannot be skipped silently.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>

#include "test_support.hpp"

using namespace wallbench;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kCorpus = fs::path(WALLBENCH_SOURCE_DIR) / "tests" / "bad_input";

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

const json& manifest() {
  static const json m = [] {
    std::ifstream in(kCorpus / "expected.json");
    return in ? json::parse(in, nullptr, false) : json();
  }();
  return m;
}

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  if (manifest().is_object() && manifest().contains("cases"))
    for (const auto& [name, spec] : manifest()["cases"].items()) names.push_back(name);
  return names;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

// The copy the runs read: placeholders filled in, the generated libraries made. Once per process
// (ctest runs each case in a process of its own), removed when the process ends.
struct CorpusCopy {
  fs::path dir = test::temp_dir("hostile_corpus");
  std::string fill(std::string text) const {
    text = replace_all(std::move(text), "@FIXTURE_DIR@", WALLBENCH_FIXTURE_DIR);
    text = replace_all(std::move(text), "@PLUGIN_DIR@", WALLBENCH_PLUGIN_DIR);
    return replace_all(std::move(text), "@CORPUS_DIR@", dir.string());
  }
  CorpusCopy() {
    for (const auto& entry : fs::directory_iterator(kCorpus))
      if (entry.is_regular_file()) write_bytes(dir / entry.path().filename(), fill(read_bytes(entry.path())));
    for (const auto& [name, spec] : manifest()["generated"].items()) {
      // A library of another architecture: a built plugin with its ELF e_machine (16 bits,
      // little-endian, at byte 18) changed; dlopen would refuse it with a terse message.
      std::string lib = read_bytes(fill(spec["copy_of"].get<std::string>()));
      if (lib.size() < 20) continue;  // the test of that case then fails on its missing file
      const int machine = spec["elf_machine"].get<int>();
      lib[18] = static_cast<char>(machine & 0xFF);
      lib[19] = static_cast<char>((machine >> 8) & 0xFF);
      write_bytes(dir / name, lib);
    }
  }
  ~CorpusCopy() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const CorpusCopy& corpus() {
  static const CorpusCopy copy;
  return copy;
}

std::string quoted(const std::string& s) { return "'" + replace_all(s, "'", "'\\''") + "'"; }

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// A run bounded in time: `timeout` kills a hang after 60 s (exit 124) so that it fails here instead
// of blocking the suite; the largest case is refused in well under a second. `compare` reads the
// keys that are the driver's own (the scenario's "compare" object).
test::CommandResult run(const fs::path& scenario, const fs::path& out, const std::vector<std::string>& args,
                        const std::string& subcommand = "run") {
  const std::string options = subcommand == "compare" ? " --no-plots --out " : " --quiet --out ";
  std::string command = "timeout -k 5 60 " + quoted(test::wallbench_cli()) + " " + subcommand + " " + quoted(scenario.string()) + options +
                        quoted(out.string());
  for (const auto& a : args) command += " " + quoted(a);
  return test::run_command(command);
}

class HostileCorpus : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(HostileCorpusManifest, ListsEveryFileOfTheFolderAndNothingElse) {
  ASSERT_TRUE(manifest().is_object()) << "tests/bad_input/expected.json is missing or not valid JSON";
  const auto& cases = manifest()["cases"];
  const auto& support = manifest()["support"];
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    const std::string name = entry.path().filename().string();
    if (name == "expected.json") continue;
    ++files;
    EXPECT_TRUE(cases.contains(name) || support.contains(name))
        << "tests/bad_input/" << name << " is not in expected.json: add it under \"cases\" (or \"support\")";
  }
  for (const auto& [name, spec] : cases.items()) {
    EXPECT_TRUE(fs::is_regular_file(kCorpus / name)) << "expected.json lists " << name << ", which tests/bad_input lacks";
    EXPECT_TRUE(spec.contains("path") && spec.contains("expect") && !spec["expect"].empty()) << name << ": needs path and expect";
  }
  EXPECT_EQ(files, cases.size() + support.size());
  EXPECT_GE(cases.size(), 40u);
}

// The corpus mutates one small valid case; that case itself runs, so each refusal below is due to
// its file's one defect. (plugin_path_missing.json is that case unchanged: its defect is an option.)
TEST(HostileCorpusManifest, TheUnchangedCaseRuns) {
  const auto& c = corpus();
  const fs::path out = c.dir / "out_control";
  const auto r = run(c.dir / "plugin_path_missing.json", out, {"--no-vtk"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.json")) << r.output;
}

TEST_P(HostileCorpus, IsRefusedWithOneMessageNamingThePathAndExitCode2) {
  const std::string name = GetParam();
  const json& spec = manifest()["cases"][name];
  const auto& c = corpus();
  const fs::path file = c.dir / name, out = c.dir / ("out_" + fs::path(name).stem().string());
  ASSERT_TRUE(fs::exists(file)) << file;
  std::vector<std::string> args;
  for (const auto& a : spec.value("args", json::array())) args.push_back(c.fill(a.get<std::string>()));

  const std::string subcommand = spec.value("command", "run");
  const auto r = run(file, out, args, subcommand);
  const std::string why = name + " (" + spec.value("why", "") + "): ";
  ASSERT_NE(r.exit_code, 124) << why << "hung: killed after 60 s\n" << r.output;
  ASSERT_LT(r.exit_code, 128) << why << "crashed with signal " << r.exit_code - 128 << "\n" << r.output;
  EXPECT_EQ(r.exit_code, 2) << why << r.output;

  const std::string path = spec["path"].get<std::string>();
  const std::string where =
      spec.contains("where") ? c.fill(spec["where"].get<std::string>()) : file.string() + ":" + (path.empty() ? "" : " " + path);
  EXPECT_NE(r.output.find(where), std::string::npos) << why << "does not name '" << where << "':\n" << r.output;
  for (const auto& fragment : spec["expect"])
    EXPECT_NE(r.output.find(fragment.get<std::string>()), std::string::npos) << why << "lacks '" << fragment.get<std::string>() << "':\n"
                                                                             << r.output;
  EXPECT_NE(r.output.find("(fix: "), std::string::npos) << why << "says no fix:\n" << r.output;

  // One message, one line, the host's own words (no exception text of a library leaking through).
  // (`run` says "wallbench: error: ...", `compare` "wallbench compare: ...")
  EXPECT_EQ(count_of(r.output, subcommand == "compare" ? "wallbench compare: " : "error:"), 1u) << why << r.output;
  EXPECT_EQ(count_of(r.output, "\n"), 1u) << why << r.output;
  EXPECT_EQ(r.output.find("json.exception"), std::string::npos) << why << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << why << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json")) << why << "wrote a summary for input it should have refused";
}

INSTANTIATE_TEST_SUITE_P(BadInput, HostileCorpus, ::testing::ValuesIn(case_names()), [](const ::testing::TestParamInfo<std::string>& info) {
  std::string id = fs::path(info.param).stem().string();
  std::replace_if(
      id.begin(), id.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return id;
});
