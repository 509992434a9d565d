// `femdem build` end to end: each structure's file is written and reads back; bad options are
// usage errors (exit 2) that write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/cli_test_support.h"
#include "model/model_reader.h"

namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() { return test::cli_scratch_dir("builders"); }
int run(const std::string& args) { return test::run_cli(args); }

TEST(BuildCommand, WritesEveryStructure) {
  for (const std::string s : {"bridge", "wall", "vault"}) {
    const fs::path out = scratch_dir() / (s + ".json");
    fs::remove(out);
    ASSERT_EQ(run("build " + s + " -o " + out.string()), 0) << s;
    const femdem::Model m = femdem::read_model_file(out.string());
    EXPECT_EQ(m.blocks.size(), s == "bridge" ? 212u : s == "wall" ? 81u : 16u) << s;
    EXPECT_EQ(run("check " + out.string()), 0) << s;  // validates, meshes, evaluates every selector
  }
}

TEST(BuildCommand, BridgeVariantsAndReadings) {
  const fs::path out = scratch_dir() / "bridge_authors.json";
  ASSERT_EQ(run("build bridge --variant authors --joint-params authors --analysis dynamic --time-step auto -o " +
                out.string()),
            0);
  const femdem::Model m = femdem::read_model_file(out.string());
  EXPECT_EQ(m.nodal_loads.size(), 21u);
  EXPECT_EQ(m.analysis.dynamics.time_step, 0.0);  // "auto"
}

TEST(BuildCommand, BadOptionsAreUsageErrorsAndWriteNothing) {
  const fs::path out = scratch_dir() / "never.json";
  fs::remove(out);
  EXPECT_EQ(run("build bridge --lenght 20 -o " + out.string()), 2);            // unknown option
  EXPECT_EQ(run("build bridge --length abc -o " + out.string()), 2);           // not a number
  EXPECT_EQ(run("build bridge --height 6.2 -o " + out.string()), 2);           // inconsistent geometry
  EXPECT_EQ(run("build vault --dimensions middle -o " + out.string()), 2);     // unknown choice
  EXPECT_EQ(run("build tower -o " + out.string()), 2);                         // unknown structure
  EXPECT_EQ(run("build wall"), 2);                                              // no output file
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("build bridge --help"), 0);
  EXPECT_EQ(run("build --help"), 0);
}

}  // namespace
