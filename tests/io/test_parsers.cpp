// The parsers on the fuzzers' seed corpus and on every fuzz finding (fuzz/regressions/): each input ends
// in a valid result or one InputError, and the strict-YAML rules on small cases.
#include <filesystem>

#include <gtest/gtest.h>

#include "armtraj/cell/collision_model.hpp"
#include "armtraj/io/cell_file.hpp"
#include "armtraj/io/error.hpp"
#include "armtraj/io/robot_file.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/io/urdf_file.hpp"
#include "io/yaml_reader.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;

namespace {
std::vector<fs::path> inputs(const std::string& harness) {
  std::vector<fs::path> out;
  for (const char* d : {"fuzz/corpus", "fuzz/regressions"}) {
    const auto dir = fs::path(ARMTRAJ_SOURCE_DIR) / d / harness;
    if (fs::exists(dir))
      for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  }
  return out;
}

/// "ok", or the InputError's message (anything else propagates and fails the test).
template <class F>
std::string outcome(F&& f) {
  try {
    f();
    return "ok";
  } catch (const io::InputError& e) {
    return e.what();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

std::string yaml_error(const std::string& text) {
  return outcome([&] { (void)io::YamlReader::from_text(text, "t.yaml"); });
}
}  // namespace

TEST(FuzzRegressions, TaskInputsEndInATaskOrAnInputError) {
  const auto files = inputs("task_file");
  ASSERT_GE(files.size(), 4u);
  for (const auto& f : files) {
    const auto r = outcome([&] {
      auto t = io::load_task_text(test::slurp(f), (fs::path(ARMTRAJ_SOURCE_DIR) / "examples" / f.filename()).string());
      if (t.cartesian.empty()) t.validate();
    });
    if (f.parent_path().parent_path().filename() == "corpus") {
      EXPECT_EQ(r, "ok") << f;  // the seeds are valid tasks
    }
  }
}

TEST(FuzzRegressions, RobotInputsEndInARobotOrAnInputError) {
  const auto files = inputs("robot_file");
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    const auto r = outcome([&] { io::load_robot_text(test::slurp(f), f.string()).validate(); });
    if (f.parent_path().parent_path().filename() == "regressions") {
      EXPECT_NE(r, "ok") << f << " is malformed";
    } else {
      EXPECT_EQ(r, "ok") << f;
    }
  }
}

TEST(FuzzRegressions, UrdfInputsEndInARobotOrAnInputError) {
  const auto files = inputs("urdf_file");
  ASSERT_GE(files.size(), 4u);
  for (const auto& f : files) {
    const auto r = outcome([&] { io::load_urdf_text(test::slurp(f), f.string()).validate(); });
    if (f.parent_path().parent_path().filename() == "regressions") {
      EXPECT_NE(r, "ok") << f << " is malformed";
    } else {
      EXPECT_EQ(r, "ok") << f;
    }
  }
}

TEST(FuzzRegressions, CellInputsEndInACellOrAnInputError) {
  const auto files = inputs("cell_file");
  ASSERT_GE(files.size(), 2u);
  const robot::Robot arm = robot::paper_robot();
  for (const auto& f : files) {
    const auto r = outcome([&] {
      const auto c = io::load_cell_text(test::slurp(f), f.string(), arm);
      const cell::CollisionModel model(arm, c, 1);
      EXPECT_FALSE(std::isnan(model.min_distance(robot::JointVector::Zero(6)).first));
    });
    if (f.parent_path().parent_path().filename() == "regressions") {
      EXPECT_NE(r, "ok") << f << " is malformed";
    } else {
      EXPECT_EQ(r, "ok") << f;
    }
  }
}

TEST(StrictYaml, RejectsWhatAPermissiveReaderWouldSilentlyAccept) {
  EXPECT_NE(yaml_error("a: 1\nb: 2\na: 3\n").find("t.yaml:3:1: a: duplicate key 'a' (first given at line 1)"),
            std::string::npos);
  EXPECT_NE(yaml_error("x: {v: 1, w: {v: 2, v: 3}}\n").find("duplicate key 'v'"), std::string::npos)
      << "nested maps too";
  EXPECT_NE(yaml_error("a: 1\n---\na: 2\n").find("second YAML document"), std::string::npos);
  EXPECT_NE(yaml_error("[1, 2]: x\n").find("plain string"), std::string::npos);
  EXPECT_NE(yaml_error("").find("empty file"), std::string::npos);
  EXPECT_NE(yaml_error(",").find("malformed YAML"), std::string::npos);
  EXPECT_NE(yaml_error("name: caf\xc3").find("not UTF-8"), std::string::npos) << "truncated sequence";
  EXPECT_NE(yaml_error("name: \xc0\xaf").find("not UTF-8"), std::string::npos) << "overlong encoding";
  EXPECT_NE(yaml_error("name: \xed\xa0\x80").find("not UTF-8"), std::string::npos) << "surrogate";
  EXPECT_NE(yaml_error(std::string("a: 1\0", 5)).find("NUL"), std::string::npos);
  EXPECT_EQ(yaml_error("name: caf\xc3\xa9 \xe2\x86\x92 \xf0\x9f\xa4\x96\n"), "ok") << "well-formed UTF-8 is fine";
  EXPECT_EQ(yaml_error("a: &x {b: 1}\nc: *x\nd: *x\n"), "ok") << "an alias is not a duplicate";
}

TEST(StrictYaml, BooleansAreTrueOrFalseOnly) {
  const auto r = io::YamlReader::from_text("a: true\nb: false\nc: yes\nd: on\ne: True\n", "t.yaml");
  EXPECT_TRUE(r.boolean(r.root()["a"], "a"));
  EXPECT_FALSE(r.boolean(r.root()["b"], "b"));
  for (const char* k : {"c", "d", "e"}) EXPECT_THROW((void)r.boolean(r.root()[k], k), io::InputError) << k;
}
