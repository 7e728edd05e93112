// The particle files as a real reader sees them: VTK's own XML readers (python3-vtk9, through
// tests/readers/read_back_vtk.py) open particles.pvd and every .vtu of a run and check counts,
// fields, finiteness and times. Run for a wall of fixed particles (`dynamic`) and one regenerated
// every step (`ghost_tangent`); a frame with a misnamed field must be caught.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "test_support.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {
constexpr int kReaderMissing = 77;

test::CommandResult read_back(const fs::path& run) {
  return test::run_command("/usr/bin/python3 " + test::source_dir() + "/tests/readers/read_back_vtk.py " + run.string());
}
}  // namespace

class VtkReadBack : public ::testing::TestWithParam<std::string> {};

TEST_P(VtkReadBack, VtkReadsEveryFrameWithItsCountsFieldsAndTime) {
  const auto dir = test::temp_dir("vtk_read_back_" + GetParam());
  const auto run = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/dam_break.json --boundary " +
                                     GetParam() + " --threads 1 --quiet --out " + (dir / "run").string() +
                                     " --set resolution.dx=0.05 time.end=0.3 time.output_interval=0.1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto r = read_back(dir / "run");
  if (r.exit_code == kReaderMissing) GTEST_SKIP() << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 frames x 2 parts read by VTK clean"), std::string::npos) << r.output;

  // The same run with one field misnamed in one frame: the reader must notice.
  fs::copy(dir / "run", dir / "broken", fs::copy_options::recursive);
  const auto frame = dir / "broken" / "vtk" / "fluid_00002.vtu";
  std::ifstream in(frame);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("Name=\"density\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "Name=\"densty\"");
  std::ofstream(frame, std::ios::trunc) << text;
  const auto broken = read_back(dir / "broken");
  EXPECT_EQ(broken.exit_code, 1) << broken.output;
  EXPECT_NE(broken.output.find("fluid_00002.vtu"), std::string::npos) << broken.output;
}

INSTANTIATE_TEST_SUITE_P(FixedAndRegeneratedWalls, VtkReadBack, ::testing::Values("dynamic", "ghost_tangent"));
