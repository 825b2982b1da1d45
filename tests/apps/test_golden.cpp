// The paper task's outputs against files committed before the architecture refactor (tests/golden/): the
// trajectory CSVs, ROS YAML and the viewer's scene documents byte for byte (by SHA-256), summary.json field for field
// without its wall-clock fields (runtime_ms). Regenerate only for an intended change of results, and say so.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;
using test::slurp;

namespace {
nlohmann::json without_runtimes(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("runtime_ms");
    for (auto& [k, v] : j.items()) v = without_runtimes(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_runtimes(v);
  }
  return j;
}
}  // namespace

TEST(Golden, PaperTaskOutputsAreUnchanged) {
  test::Sandbox sb;
  const auto golden = fs::path(ARMTRAJ_SOURCE_DIR) / "tests/golden/paper_task";
  ASSERT_EQ(test::run(sb, {"plan", "--quiet", "--no-plots", "--out", "spline"}).code, 0);
  ASSERT_EQ(test::run(sb, {"plan", "--quiet", "--no-plots", "--method", "smooth", "--out", "smooth"}).code, 0);
  for (const std::string run : {"spline", "smooth"}) {
    const auto got = without_runtimes(nlohmann::json::parse(slurp(sb.work() / run / "summary.json")));
    const auto want = nlohmann::json::parse(slurp(golden / ("summary_" + run + ".json")));
    EXPECT_EQ(got, want) << run << ": summary.json differs:\n" << nlohmann::json::diff(want, got).dump(1);
  }
  std::istringstream digests(slurp(golden / "sha256.txt"));
  std::string hash, file;
  int files = 0;
  while (digests >> hash >> file) {
    EXPECT_EQ(test::sha256_of(sb, sb.work() / file), hash) << file;
    ++files;
  }
  EXPECT_EQ(files, 14);
}
