// VTK XML writers (io/vtk_writer.h): written .vtu files read back with point and cell counts,
// connectivity, positions and data arrays; interface line cells at hand-computed positions;
// the .pvd collection; an independent well-formedness check with Python's XML parser.
#include "io/vtk_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "core/stress_measures.h"
#include "io_test_support.h"

namespace femdem {
namespace {

using test::data_array_tokens;
using test::parse_double;
using test::read_text;
using test::xml_attribute;

const OutputSource kSource{"T-junction -- test", ""};

using VtkWriter = test::ThreeBlockWriterTest;

std::vector<double> numbers(const std::vector<std::string>& tokens) {
  std::vector<double> v;
  for (const std::string& t : tokens) v.push_back(parse_double(t));
  return v;
}

TEST_F(VtkWriter, BlocksFileReadsBackWithItsPointsAndCells) {
  write_blocks_vtu(dir.path() / "blocks.vtu", mesh, frame, kSource);
  const std::string xml = read_text(dir.path() / "blocks.vtu");

  ASSERT_EQ(xml_attribute(xml, "VTKFile", "type"), "UnstructuredGrid");
  EXPECT_EQ(xml_attribute(xml, "Piece", "NumberOfPoints"), "12");
  EXPECT_EQ(xml_attribute(xml, "Piece", "NumberOfCells"), "6");
  EXPECT_EQ(numbers(data_array_tokens(xml, "Name=\"TimeValue\"")), std::vector<double>{0.25});

  // Connectivity: the mesh's triangles in order; offsets 3, 6, ...; all cells VTK_TRIANGLE.
  const std::vector<double> conn = numbers(data_array_tokens(xml, "Name=\"connectivity\""));
  ASSERT_EQ(conn.size(), 18u);
  for (int t = 0; t < 6; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(conn[3 * t + k], mesh.triangles[t][k]);
  }
  const std::vector<double> offsets = numbers(data_array_tokens(xml, "Name=\"offsets\""));
  ASSERT_EQ(offsets.size(), 6u);
  for (int t = 0; t < 6; ++t) EXPECT_EQ(offsets[t], 3 * (t + 1));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"types\""), std::vector<std::string>(6, "5"));

  // Points: current positions X + u with z = 0, exact (shortest round-trip output).
  const std::vector<double> points = numbers(data_array_tokens(xml, "<DataArray", "<Points>"));
  ASSERT_EQ(points.size(), 36u);
  for (int n = 0; n < 12; ++n) {
    const Vec2 x = mesh.nodes[n] + frame.displacement[n];
    EXPECT_EQ(points[3 * n], x.x());
    EXPECT_EQ(points[3 * n + 1], x.y());
    EXPECT_EQ(points[3 * n + 2], 0.0);
  }
  EXPECT_EQ(points[3 * 2], 1.02);  // node 2: (1, 2) + (0.02, 0)

  const std::vector<double> u = numbers(data_array_tokens(xml, "Name=\"displacement\""));
  const std::vector<double> v = numbers(data_array_tokens(xml, "Name=\"velocity\""));
  ASSERT_EQ(u.size(), 36u);
  ASSERT_EQ(v.size(), 36u);
  EXPECT_EQ(u[3 * 9 + 1], 0.02);
  EXPECT_EQ(v[3 * 11], 5.5);

  // Cell data: ids and the stress measures of every triangle.
  EXPECT_EQ(data_array_tokens(xml, "Name=\"block\""), (std::vector<std::string>{"0", "0", "1", "1", "2", "2"}));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"material\""), (std::vector<std::string>{"0", "0", "0", "0", "1", "1"}));
  const std::vector<double> tresca = numbers(data_array_tokens(xml, "Name=\"tresca\""));
  const std::vector<double> von_mises = numbers(data_array_tokens(xml, "Name=\"von_mises\""));
  const std::vector<double> sxy = numbers(data_array_tokens(xml, "Name=\"sxy\""));
  ASSERT_EQ(tresca.size(), 6u);
  ASSERT_EQ(von_mises.size(), 6u);
  for (int t = 0; t < 6; ++t) {
    const StressMeasures m = stress_measures(frame.stress[t], 0.0);
    EXPECT_EQ(tresca[t], m.tresca);
    EXPECT_EQ(von_mises[t], m.von_mises);
    EXPECT_EQ(sxy[t], frame.stress[t][2]);
  }
  EXPECT_EQ(data_array_tokens(xml, "Name=\"s1_direction\"").size(), 18u);
  EXPECT_EQ(numbers(data_array_tokens(xml, "Name=\"szz\"")), std::vector<double>(6, 0.0));
}

TEST_F(VtkWriter, BlocksFileWithoutStressesOrVelocitiesOmitsThoseArrays) {
  frame.stress.clear();
  frame.velocity.clear();
  write_blocks_vtu(dir.path() / "b.vtu", mesh, frame, kSource);
  const std::string xml = read_text(dir.path() / "b.vtu");
  EXPECT_EQ(xml.find("Name=\"velocity\""), std::string::npos);
  EXPECT_EQ(xml.find("Name=\"tresca\""), std::string::npos);
  EXPECT_EQ(data_array_tokens(xml, "Name=\"block\"").size(), 6u);
}

TEST_F(VtkWriter, InterfaceLinesRunBetweenTheMidpointsOfTheMatchingPortions) {
  write_interfaces_vtu(dir.path() / "interfaces.vtu", mesh, frame, kSource);
  const std::string xml = read_text(dir.path() / "interfaces.vtu");

  EXPECT_EQ(xml_attribute(xml, "Piece", "NumberOfPoints"), "6");
  EXPECT_EQ(xml_attribute(xml, "Piece", "NumberOfCells"), "3");
  EXPECT_EQ(numbers(data_array_tokens(xml, "Name=\"connectivity\"")), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(numbers(data_array_tokens(xml, "Name=\"offsets\"")), (std::vector<double>{2, 4, 6}));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"types\""), std::vector<std::string>(3, "3"));

  // Hand values from the frame's displacements (io_test_support.h):
  //   segment 0: (1,0)|(1.01,0) -> (1.005, 0);  edge a at s = 0.5: (1.01, 1)|(1.01, 1) -> (1.01, 1)
  //   segment 1: (1.01,1)|(1.01,1.02) -> (1.01, 1.01);  (1.02,2)|(1.01,2.02) -> (1.015, 2.01)
  //   segment 2: (2.01,1)|(2.01,1.02) -> (2.01, 1.01);  (1.01,1)|(1.01,1.02) -> (1.01, 1.01)
  const double expected[6][2] = {{1.005, 0.0}, {1.01, 1.0},  {1.01, 1.01},
                                 {1.015, 2.01}, {2.01, 1.01}, {1.01, 1.01}};
  const std::vector<double> points = numbers(data_array_tokens(xml, "<DataArray", "<Points>"));
  ASSERT_EQ(points.size(), 18u);
  // Interpolation and averaging of O(1) coordinates: a few ulps of 2, far below 1e-14.
  constexpr double kRoundOff = 1e-14;
  for (int p = 0; p < 6; ++p) {
    EXPECT_NEAR(points[3 * p], expected[p][0], kRoundOff) << "point " << p;
    EXPECT_NEAR(points[3 * p + 1], expected[p][1], kRoundOff) << "point " << p;
    EXPECT_EQ(points[3 * p + 2], 0.0);
  }

  EXPECT_EQ(numbers(data_array_tokens(xml, "Name=\"damage\"")), (std::vector<double>{0.0, 1.0, 0.5}));
  EXPECT_EQ(numbers(data_array_tokens(xml, "Name=\"opening\"")), (std::vector<double>{1e-4, 2e-3, 0.0}));
  EXPECT_EQ(numbers(data_array_tokens(xml, "Name=\"tn\"")), (std::vector<double>{0.3e6, 0.0, -1e6}));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"mode\""), (std::vector<std::string>{"0", "1", "3"}));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"bonded\""), (std::vector<std::string>{"1", "0", "1"}));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"block_a\""), (std::vector<std::string>{"0", "0", "1"}));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"block_b\""), (std::vector<std::string>{"1", "2", "2"}));
  EXPECT_EQ(data_array_tokens(xml, "Name=\"interface\""), (std::vector<std::string>{"0", "0", "1"}));
}

TEST_F(VtkWriter, SeriesWritesFramesAndACollectionWithTheirTimes) {
  const auto out = dir.path() / "vtk";  // created by the writer
  VtkSeriesWriter series(out, "wall", kSource);
  series.add_frame(mesh, frame);
  // The collection is valid after every frame (a run stopped here keeps frame 0).
  EXPECT_EQ(read_text(series.pvd_path()).find("wall_000001"), std::string::npos);
  EXPECT_NE(read_text(series.pvd_path()).find("file=\"wall_000000.vtu\""), std::string::npos);
  frame.time = 0.5;
  frame.step = 8;
  series.add_frame(mesh, frame);
  series.finish();
  EXPECT_EQ(series.num_frames(), 2);
  EXPECT_THROW(series.add_frame(mesh, frame), std::logic_error);

  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(out)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"wall.pvd", "wall_000000.vtu", "wall_000000_interfaces.vtu",
                                             "wall_000001.vtu", "wall_000001_interfaces.vtu"}));

  const std::string pvd = read_text(series.pvd_path());
  EXPECT_EQ(xml_attribute(pvd, "VTKFile", "type"), "Collection");
  const std::string expected_entries[4][3] = {{"0.25", "0", "wall_000000.vtu"},
                                              {"0.25", "1", "wall_000000_interfaces.vtu"},
                                              {"0.5", "0", "wall_000001.vtu"},
                                              {"0.5", "1", "wall_000001_interfaces.vtu"}};
  size_t at = 0;
  for (const auto& e : expected_entries) {
    at = pvd.find("<DataSet", at);
    ASSERT_NE(at, std::string::npos);
    const std::string rest = pvd.substr(at);
    EXPECT_EQ(xml_attribute(rest, "DataSet", "timestep"), e[0]);
    EXPECT_EQ(xml_attribute(rest, "DataSet", "part"), e[1]);
    EXPECT_EQ(xml_attribute(rest, "DataSet", "file"), e[2]);
    ++at;
  }
  EXPECT_EQ(pvd.find("<DataSet", at), std::string::npos);  // exactly four entries
  EXPECT_EQ(numbers(data_array_tokens(read_text(out / "wall_000001.vtu"), "Name=\"TimeValue\"")),
            std::vector<double>{0.5});
}

TEST_F(VtkWriter, MeshWithoutInterfacesWritesNoInterfaceFiles) {
  mesh.interfaces.clear();
  frame.interfaces.clear();
  VtkSeriesWriter series(dir.path(), "single", kSource);
  series.add_frame(mesh, frame);
  series.finish();
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"single.pvd", "single_000000.vtu"}));
  EXPECT_EQ(read_text(series.pvd_path()).find("part=\"1\""), std::string::npos);
}

TEST_F(VtkWriter, RejectsFramesThatDoNotFitTheMeshAndBadBasenames) {
  frame.stress.pop_back();
  EXPECT_THROW(write_blocks_vtu(dir.path() / "b.vtu", mesh, frame, kSource), std::invalid_argument);
  frame = test::three_block_frame();
  frame.velocity.resize(3);
  EXPECT_THROW(write_blocks_vtu(dir.path() / "b.vtu", mesh, frame, kSource), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_THROW(VtkSeriesWriter(dir.path(), "a/b", kSource), std::invalid_argument);
  EXPECT_THROW(VtkSeriesWriter(dir.path(), "", kSource), std::invalid_argument);
}

// An independent reading with a real XML parser: every file well formed, counts consistent.
constexpr const char* kPythonCheck = R"PY(
import sys, os, xml.etree.ElementTree as ET
d = sys.argv[1]
pvd = ET.parse(os.path.join(d, "wall.pvd")).getroot()
sets = pvd.findall("./Collection/DataSet")
assert len(sets) == 4, len(sets)
expect = {"0": (12, 6, 5), "1": (6, 3, 3)}
for s in sets:
    points, cells, vtk_type = expect[s.get("part")]
    root = ET.parse(os.path.join(d, s.get("file"))).getroot()
    assert root.get("type") == "UnstructuredGrid"
    piece = root.find("./UnstructuredGrid/Piece")
    assert int(piece.get("NumberOfPoints")) == points and int(piece.get("NumberOfCells")) == cells
    def values(a): return a.text.split()
    assert len(values(piece.find("./Points/DataArray"))) == 3 * points
    cellsec = {a.get("Name"): values(a) for a in piece.findall("./Cells/DataArray")}
    assert len(cellsec["types"]) == cells and set(cellsec["types"]) == {str(vtk_type)}
    assert len(cellsec["connectivity"]) == int(cellsec["offsets"][-1]) == cells * (3 if vtk_type == 5 else 2)
    assert max(int(c) for c in cellsec["connectivity"]) < points
    for sec, n in (("PointData", points), ("CellData", cells)):
        for a in piece.findall("./" + sec + "/DataArray"):
            k = int(a.get("NumberOfComponents", "1"))
            assert len(values(a)) == n * k, (s.get("file"), a.get("Name"))
            [float(v) for v in values(a)]
    t = root.find("./UnstructuredGrid/FieldData/DataArray[@Name='TimeValue']")
    assert float(t.text) == float(s.get("timestep"))
print("ok")
)PY";

TEST_F(VtkWriter, PythonXmlParserAgrees) {
  const char* python = "/usr/bin/python3";
  if (::access(python, X_OK) != 0) GTEST_SKIP() << python << " not found";
  VtkSeriesWriter series(dir.path(), "wall", kSource);
  series.add_frame(mesh, frame);
  frame.time = 1.0;
  series.add_frame(mesh, frame);
  series.finish();
  const auto script = dir.path() / "check.py";
  std::ofstream(script) << kPythonCheck;
  const std::string command = std::string(python) + " " + script.string() + " " + dir.path().string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

}  // namespace
}  // namespace femdem
