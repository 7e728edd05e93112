// libFuzzer target over the scenario reader and validator: the input is the text of a scenario
// file, handed to wallbench::load_scenario exactly as `wallbench run` hands it a file on disk.
//
// load_scenario must either return a Scenario or throw InputError (the CLI's exit 2 with a message
// naming the file, the JSON path and a fix). Anything else is a finding: another exception type
// (the CLI would report it as a failed run, exit 4, without the path), a crash, an ASan or UBSan
// report, a leak, or an input that takes longer than libFuzzer's -timeout.
//
// Built only in a clang tree configured with -DWALLBENCH_FUZZ=ON (tests/fuzz/run_scenario_fuzzer.sh,
// ctest label `fuzz`; docs/testing.md).
#include <cxxabi.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <typeinfo>

#include "wallbench/errors.hpp"
#include "wallbench/scenario.hpp"

namespace {
namespace fs = std::filesystem;

fs::path& scratch_folder() {
  static fs::path folder;
  return folder;
}

// The reader opens a path, so each input goes through a file. One folder per process (libFuzzer's
// -fork and -jobs workers run side by side), in RAM when /dev/shm exists, so an input costs one
// small write. A link `data` to experiments/data lets the seeds' relative reference paths
// ("data/martin_moyce_1952_surge_n2_2.csv") resolve, so the validation and probe readers run too
// instead of stopping at "cannot open reference data".
const fs::path& scenario_file() {
  static const fs::path file = [] {
    std::error_code ec;
    const fs::path root = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path& folder = scratch_folder();
    folder = root / ("wallbench-scenario-fuzzer-" + std::to_string(::getpid()));
    fs::remove_all(folder, ec);  // a stale folder of an earlier process with the same pid
    fs::create_directories(folder);
    fs::create_directory_symlink(fs::path(WALLBENCH_SOURCE_DIR) / "experiments" / "data", folder / "data");
    // libFuzzer ends a bounded run with exit(); a crash leaves the folder for the post-mortem.
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(scratch_folder(), ignored);
    });
    return folder / "scenario.json";
  }();
  return file;
}

std::string demangled(const char* name) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> out(abi::__cxa_demangle(name, nullptr, nullptr, &status), std::free);
  return status == 0 && out ? out.get() : name;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& file = scenario_file();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) {
      std::fprintf(stderr, "scenario_fuzzer: cannot write %s\n", file.c_str());
      std::abort();
    }
  }
  try {
    (void)wallbench::load_scenario(file, {});
  } catch (const wallbench::InputError&) {
    // The expected refusal of bad input (UnsupportedContainer included).
  } catch (const std::exception& e) {
    // abort() makes libFuzzer save the input as crash-* and print the stack of this frame.
    std::fprintf(stderr, "scenario_fuzzer: load_scenario threw %s, not wallbench::InputError: %s\n", demangled(typeid(e).name()).c_str(),
                 e.what());
    std::abort();
  } catch (...) {
    const std::type_info* type = abi::__cxa_current_exception_type();
    std::fprintf(stderr, "scenario_fuzzer: load_scenario threw %s, not a std::exception\n",
                 type ? demangled(type->name()).c_str() : "an unknown type");
    std::abort();
  }
  return 0;
}
