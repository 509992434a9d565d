// CSV writers (io/csv_writer.h): header layout, exact round trip of every number, locale
// independence, and rejection of frames that do not fit the mesh.
#include "io/csv_writer.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cfloat>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <locale>

#include "core/stress_measures.h"
#include "io_test_support.h"

namespace femdem {
namespace {

using test::parse_double;
using test::read_csv;

const OutputSource kSource{"Three blocks\nsecond line", "models/three.json"};

using CsvWriter = test::ThreeBlockWriterTest;

// True if some comment line contains `text`.
bool has_comment(const test::CsvFile& csv, const std::string& text) {
  for (const std::string& c : csv.comments) {
    if (c.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST_F(CsvWriter, NodalTableRoundTripsExactly) {
  write_nodal_csv(dir.path() / "nodes.csv", mesh, frame, kSource);
  const test::CsvFile csv = read_csv(dir.path() / "nodes.csv");

  EXPECT_TRUE(has_comment(csv, std::string("femdem ") + femdem_version())) << "no version line";
  EXPECT_TRUE(has_comment(csv, "model \"Three blocks second line\" (models/three.json)"));
  EXPECT_TRUE(has_comment(csv, "time = 0.25 s")) << "time line";
  EXPECT_TRUE(has_comment(csv, "step 7"));
  EXPECT_TRUE(has_comment(csv, "ux, uy [m]")) << "units line";
  EXPECT_EQ(csv.header, (std::vector<std::string>{"node", "block", "x", "y", "ux", "uy", "vx", "vy"}));
  ASSERT_EQ(csv.rows.size(), 12u);
  for (int n = 0; n < 12; ++n) {
    const auto& r = csv.rows[n];
    ASSERT_EQ(r.size(), 8u);
    EXPECT_EQ(r[0], std::to_string(n));
    EXPECT_EQ(r[1], std::to_string(mesh.node_block[n]));
    // Exact equality: the writer promises numbers that read back to the same double.
    EXPECT_EQ(parse_double(r[2]), mesh.nodes[n].x());
    EXPECT_EQ(parse_double(r[3]), mesh.nodes[n].y());
    EXPECT_EQ(parse_double(r[4]), frame.displacement[n].x());
    EXPECT_EQ(parse_double(r[5]), frame.displacement[n].y());
    EXPECT_EQ(parse_double(r[6]), frame.velocity[n].x());
    EXPECT_EQ(parse_double(r[7]), frame.velocity[n].y());
  }
}

TEST_F(CsvWriter, NodalTableWithoutVelocitiesHasNoVelocityColumns) {
  frame.velocity.clear();
  write_nodal_csv(dir.path() / "nodes.csv", mesh, frame, kSource);
  const test::CsvFile csv = read_csv(dir.path() / "nodes.csv");
  EXPECT_EQ(csv.header, (std::vector<std::string>{"node", "block", "x", "y", "ux", "uy"}));
  ASSERT_EQ(csv.rows.size(), 12u);
  EXPECT_EQ(csv.rows[2].size(), 6u);
  EXPECT_EQ(csv.rows[2][4], "0.02");  // shortest exact form, not 0.020000000000000000416
}

TEST_F(CsvWriter, ElementTableCarriesStressesAndTheirMeasures) {
  frame.stress_zz = {0.0, 0.0, -3e6, 0.0, 0.0, 1e6};  // triangle 2: 3D hydrostatic
  write_element_csv(dir.path() / "elements.csv", mesh, frame, kSource);
  const test::CsvFile csv = read_csv(dir.path() / "elements.csv");
  EXPECT_EQ(csv.header, (std::vector<std::string>{"triangle", "block", "material", "sxx", "syy", "sxy", "szz",
                                                  "s1", "s2", "angle", "von_mises", "tresca"}));
  EXPECT_TRUE(has_comment(csv, "[Pa]"));
  ASSERT_EQ(csv.rows.size(), 6u);
  for (int t = 0; t < 6; ++t) {
    const auto& r = csv.rows[t];
    ASSERT_EQ(r.size(), 12u);
    EXPECT_EQ(r[1], std::to_string(t / 2));
    EXPECT_EQ(r[2], t / 2 == 2 ? "1" : "0");  // block 2 has material 1
    for (int c = 0; c < 3; ++c) EXPECT_EQ(parse_double(r[3 + c]), frame.stress[t][c]);
    EXPECT_EQ(parse_double(r[6]), frame.stress_zz[t]);
    const StressMeasures m = stress_measures(frame.stress[t], frame.stress_zz[t]);
    EXPECT_EQ(parse_double(r[7]), m.s1);
    EXPECT_EQ(parse_double(r[8]), m.s2);
    EXPECT_EQ(parse_double(r[9]), m.angle);
    EXPECT_EQ(parse_double(r[10]), m.von_mises);
    EXPECT_EQ(parse_double(r[11]), m.tresca);
  }
  // Hand values (1e-14 relative: round-off of the measures, see test_stress_measures.cpp).
  EXPECT_NEAR(parse_double(csv.rows[0][11]), 1e6, 1e-8);              // uniaxial: tresca = sigma
  EXPECT_NEAR(parse_double(csv.rows[1][10]), std::sqrt(3.0) * 2e6, 1e-8);  // shear: vm = sqrt(3) tau
  EXPECT_NEAR(parse_double(csv.rows[2][10]), 0.0, 1e-8);              // hydrostatic
  EXPECT_NEAR(parse_double(csv.rows[5][11]), 4e6, 1e-8);              // {5, 1, 1} MPa: 5 - 1
}

TEST_F(CsvWriter, ElementTableWithoutOutOfPlaneStressUsesZero) {
  // The fixture frame has no stress_zz: plane stress.
  write_element_csv(dir.path() / "elements.csv", mesh, frame, kSource);
  const test::CsvFile csv = read_csv(dir.path() / "elements.csv");
  ASSERT_EQ(csv.rows.size(), 6u);
  EXPECT_EQ(csv.rows[2][6], "0");
  EXPECT_NEAR(parse_double(csv.rows[2][11]), 3e6, 1e-8);  // {-3, -3, 0} MPa: tresca = 0 - (-3)
}

TEST_F(CsvWriter, InterfaceTableRoundTripsExactly) {
  write_interface_csv(dir.path() / "interfaces.csv", mesh, frame, kSource);
  const test::CsvFile csv = read_csv(dir.path() / "interfaces.csv");
  EXPECT_EQ(csv.header, (std::vector<std::string>{"segment", "block_a", "block_b", "opening", "slip", "tn", "ts",
                                                  "damage", "mode", "bonded"}));
  EXPECT_TRUE(has_comment(csv, "mode 0 intact, 1 tension, 2 shear, 3 mixed"));
  ASSERT_EQ(csv.rows.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const auto& r = csv.rows[k];
    const InterfaceState& s = frame.interfaces[k];
    ASSERT_EQ(r.size(), 10u);
    EXPECT_EQ(r[0], std::to_string(k));
    EXPECT_EQ(r[1], std::to_string(mesh.interfaces[k].block_a));
    EXPECT_EQ(r[2], std::to_string(mesh.interfaces[k].block_b));
    EXPECT_EQ(parse_double(r[3]), s.opening);
    EXPECT_EQ(parse_double(r[4]), s.slip);
    EXPECT_EQ(parse_double(r[5]), s.normal_traction);
    EXPECT_EQ(parse_double(r[6]), s.shear_traction);
    EXPECT_EQ(parse_double(r[7]), s.damage);
    EXPECT_EQ(r[8], std::to_string(static_cast<int>(s.mode)));
    EXPECT_EQ(r[9], s.bonded ? "1" : "0");
  }
  EXPECT_EQ(csv.rows[2][8], "3");  // FailureMode::Mixed
}

TEST_F(CsvWriter, TableRoundTripsHardNumbersExactly) {
  CsvTable table;
  table.description = "energy history";
  table.columns = {"time", "kinetic_energy", "value"};
  table.units = {"s", "J", ""};
  const std::vector<double> hard = {0.1,     1.0 / 3.0, -0.0,    1e-300, DBL_TRUE_MIN, DBL_MIN, DBL_MAX,
                                    -DBL_MAX, 3.141592653589793,      1e21,    123456789.125, -2.5e-8, 1.0,    0.0};
  for (size_t i = 0; i < hard.size(); ++i) table.rows.push_back({0.5 * static_cast<double>(i), hard[i], -hard[i]});
  write_table_csv(dir.path() / "history.csv", table, kSource);
  const test::CsvFile csv = read_csv(dir.path() / "history.csv");
  ASSERT_GE(csv.comments.size(), 3u);
  EXPECT_EQ(csv.comments[0], "energy history");
  EXPECT_TRUE(has_comment(csv, "units: time [s], kinetic_energy [J], value")) << csv.comments[2];
  EXPECT_EQ(csv.header, table.columns);
  ASSERT_EQ(csv.rows.size(), hard.size());
  for (size_t i = 0; i < hard.size(); ++i) {
    ASSERT_EQ(csv.rows[i].size(), 3u);
    for (size_t j = 0; j < 3; ++j) {
      const double back = parse_double(csv.rows[i][j]);
      EXPECT_EQ(back, table.rows[i][j]) << csv.rows[i][j];
      EXPECT_EQ(std::signbit(back), std::signbit(table.rows[i][j])) << csv.rows[i][j];  // -0 stays -0
    }
  }
}

TEST_F(CsvWriter, TableRejectsRaggedRowsAndBadNames) {
  CsvTable table;
  table.columns = {"a", "b"};
  table.rows = {{1.0, 2.0}, {3.0}};
  EXPECT_THROW(write_table_csv(dir.path() / "t.csv", table, kSource), std::invalid_argument);
  table.rows = {{1.0, 2.0}};
  table.units = {"s"};
  EXPECT_THROW(write_table_csv(dir.path() / "t.csv", table, kSource), std::invalid_argument);
  table.units.clear();
  table.columns = {"a", "b,c"};
  EXPECT_THROW(write_table_csv(dir.path() / "t.csv", table, kSource), std::invalid_argument);
  table.columns.clear();
  table.rows.clear();
  EXPECT_THROW(write_table_csv(dir.path() / "t.csv", table, kSource), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());  // nothing written for bad input
}

TEST_F(CsvWriter, FramesThatDoNotFitTheMeshAreRejected) {
  frame.displacement.pop_back();
  EXPECT_THROW(write_nodal_csv(dir.path() / "n.csv", mesh, frame, kSource), std::invalid_argument);
  frame = test::three_block_frame();
  frame.stress.clear();
  EXPECT_THROW(write_element_csv(dir.path() / "e.csv", mesh, frame, kSource), std::invalid_argument);
  frame = test::three_block_frame();
  frame.stress_zz = {1.0};
  EXPECT_THROW(write_element_csv(dir.path() / "e.csv", mesh, frame, kSource), std::invalid_argument);
  frame = test::three_block_frame();
  frame.interfaces.clear();
  EXPECT_THROW(write_interface_csv(dir.path() / "i.csv", mesh, frame, kSource), std::invalid_argument);
  frame.interfaces.resize(2);
  EXPECT_THROW(write_interface_csv(dir.path() / "i.csv", mesh, frame, kSource), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

// A numpunct with a decimal comma and digit grouping by threes, like many European locales.
struct CommaNumpunct : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

// Sets the global C++ locale (and the C locale if one with a decimal comma is installed)
// for the scope of a test.
class ScopedCommaLocale {
 public:
  ScopedCommaLocale() : old_(std::locale::global(std::locale(std::locale::classic(), new CommaNumpunct))) {
    old_c_ = std::setlocale(LC_ALL, nullptr);
    for (const char* name : {"de_DE.UTF-8", "fr_FR.UTF-8", "es_ES.UTF-8"}) {
      if (std::setlocale(LC_ALL, name) != nullptr) break;
    }
  }
  ~ScopedCommaLocale() {
    std::locale::global(old_);
    std::setlocale(LC_ALL, old_c_.c_str());
  }

 private:
  std::locale old_;
  std::string old_c_;
};

// "" if a == b, else the first line where they differ, as "<line of a> | <line of b>".
std::string first_different_line(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (ga != gb || la != lb) return (ga ? la : "<end>") + " | " + (gb ? lb : "<end>");
  }
}

TEST_F(CsvWriter, OutputDoesNotDependOnTheGlobalLocale) {
  // A mesh with more than 1000 nodes, so that node ids would show digit grouping.
  Mesh wide;
  wide.blocks.resize(1);
  wide.blocks[0].material = 0;
  OutputFrame wide_frame;
  for (int n = 0; n < 1500; ++n) {
    wide.nodes.emplace_back(1234.5 + n, 0.25);
    wide.node_block.push_back(0);
    wide_frame.displacement.emplace_back(n / 1000.0, 0.5);
  }
  CsvTable table;
  table.columns = {"t", "e"};
  table.rows = {{1234567.5, 0.125}};

  write_nodal_csv(dir.path() / "classic.csv", wide, wide_frame, kSource);
  write_table_csv(dir.path() / "classic_table.csv", table, kSource);
  {
    ScopedCommaLocale comma;
    std::ostringstream probe;  // the locale really is in effect for a default stream
    probe << 1234.5;
    ASSERT_EQ(probe.str(), "1.234,5");
    write_nodal_csv(dir.path() / "comma.csv", wide, wide_frame, kSource);
    write_table_csv(dir.path() / "comma_table.csv", table, kSource);
  }
  const std::string classic = test::read_text(dir.path() / "classic.csv");
  EXPECT_EQ(first_different_line(test::read_text(dir.path() / "comma.csv"), classic), "");
  EXPECT_EQ(first_different_line(test::read_text(dir.path() / "comma_table.csv"),
                                 test::read_text(dir.path() / "classic_table.csv")),
            "");
  EXPECT_NE(classic.find("\n1499,0,2733.5,0.25,1.499,0.5\n"), std::string::npos);
  EXPECT_NE(test::read_text(dir.path() / "classic_table.csv").find("\n1234567.5,0.125\n"), std::string::npos);
}

// The reading recipe of csv_writer.h and docs/output_format.md, run with numpy.
constexpr const char* kNumpyRecipe = R"PY(
import sys
try:
    import numpy as np
except ImportError:
    sys.exit(77)
path = sys.argv[1]
t = np.genfromtxt([l for l in open(path) if not l.startswith("#")], delimiter=",", names=True)
assert t.dtype.names == ("triangle", "block", "material", "sxx", "syy", "sxy", "szz",
                         "s1", "s2", "angle", "von_mises", "tresca"), t.dtype.names
assert t.shape == (6,), t.shape
assert t["tresca"][0] == 1e6 and t["sxy"][1] == 2e6 and t["material"][5] == 1
print("ok")
)PY";

TEST_F(CsvWriter, NumpyReadsTheTablesWithTheDocumentedRecipe) {
  const char* python = "/usr/bin/python3";
  if (::access(python, X_OK) != 0) GTEST_SKIP() << python << " not found";
  write_element_csv(dir.path() / "elements.csv", mesh, frame, kSource);
  const auto script = dir.path() / "read.py";
  std::ofstream(script) << kNumpyRecipe;
  const std::string command = std::string(python) + " " + script.string() + " " + (dir.path() / "elements.csv").string();
  const int status = std::system(command.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 77) GTEST_SKIP() << "numpy not installed";
  EXPECT_EQ(status, 0) << command;
}

}  // namespace
}  // namespace femdem
