// Shared helpers of the io tests: a hand-built three-block mesh with a T-junction, a frame on
// it with hand-checkable values, a scratch directory, the fixture of the writer tests that
// combines them, and small CSV / XML text readers.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/output_frame.h"
#include "mesh/mesh.h"

namespace femdem::test {

// Block 0 = [0,1] x [0,2] (nodes 0-3), block 1 = [1,2] x [0,1] (nodes 4-7),
// block 2 = [1,2] x [1,2] (nodes 8-11), two triangles each. Block 0's right edge (1,0)-(1,2)
// meets block 1 on its lower half and block 2 on its upper half (a T-junction at (1,1));
// blocks 1 and 2 share the edge y = 1.
inline Mesh three_block_mesh() {
  Mesh m;
  const double corners[3][4][2] = {{{0, 0}, {1, 0}, {1, 2}, {0, 2}},
                                   {{1, 0}, {2, 0}, {2, 1}, {1, 1}},
                                   {{1, 1}, {2, 1}, {2, 2}, {1, 2}}};
  for (int b = 0; b < 3; ++b) {
    BlockMesh bm;
    bm.first_node = 4 * b;
    bm.num_nodes = 4;
    bm.first_triangle = 2 * b;
    bm.num_triangles = 2;
    bm.material = b == 2 ? 1 : 0;
    for (int k = 0; k < 4; ++k) {
      m.nodes.emplace_back(corners[b][k][0], corners[b][k][1]);
      m.node_block.push_back(b);
      bm.boundary_edges.push_back({4 * b + k, 4 * b + (k + 1) % 4});
      bm.boundary_edge_source.push_back(k);
    }
    m.triangles.push_back({4 * b, 4 * b + 1, 4 * b + 2});
    m.triangles.push_back({4 * b, 4 * b + 2, 4 * b + 3});
    m.triangle_block.push_back(b);
    m.triangle_block.push_back(b);
    m.blocks.push_back(bm);
  }
  // Edge parameters: 0 at the edge's first node, 1 at its second.
  InterfaceSegment s0;  // block 0 edge 1 (1,0)->(1,2) on [0, 0.5]; block 1 edge 3 (1,1)->(1,0)
  s0.block_a = 0, s0.block_b = 1, s0.edge_a = 1, s0.edge_b = 3;
  s0.a0 = 1, s0.a1 = 2, s0.b0 = 7, s0.b1 = 4;
  s0.sa0 = 0.0, s0.sa1 = 0.5, s0.sb0 = 1.0, s0.sb1 = 0.0, s0.length = 1.0, s0.interface = 0;
  InterfaceSegment s1;  // block 0 edge 1 on [0.5, 1]; block 2 edge 3 (1,2)->(1,1)
  s1.block_a = 0, s1.block_b = 2, s1.edge_a = 1, s1.edge_b = 3;
  s1.a0 = 1, s1.a1 = 2, s1.b0 = 11, s1.b1 = 8;
  s1.sa0 = 0.5, s1.sa1 = 1.0, s1.sb0 = 1.0, s1.sb1 = 0.0, s1.length = 1.0, s1.interface = 0;
  InterfaceSegment s2;  // block 1 edge 2 (2,1)->(1,1); block 2 edge 0 (1,1)->(2,1)
  s2.block_a = 1, s2.block_b = 2, s2.edge_a = 2, s2.edge_b = 0;
  s2.a0 = 6, s2.a1 = 7, s2.b0 = 8, s2.b1 = 9;
  s2.sa0 = 0.0, s2.sa1 = 1.0, s2.sb0 = 1.0, s2.sb1 = 0.0, s2.length = 1.0, s2.interface = 1;
  m.interfaces = {s0, s1, s2};
  return m;
}

// Block 0 fixed except its top-right node 2, moved by (0.02, 0); block 1 translated by
// (0.01, 0); block 2 by (0.01, 0.02). Stresses: a textbook state per triangle.
inline OutputFrame three_block_frame() {
  OutputFrame f;
  f.time = 0.25;
  f.step = 7;
  f.displacement.assign(12, Vec2::Zero());
  f.displacement[2] = Vec2(0.02, 0.0);
  for (int n = 4; n < 8; ++n) f.displacement[n] = Vec2(0.01, 0.0);
  for (int n = 8; n < 12; ++n) f.displacement[n] = Vec2(0.01, 0.02);
  for (int n = 0; n < 12; ++n) f.velocity.emplace_back(0.5 * n, -0.25 * n);
  f.stress = {{1e6, 0, 0},      // uniaxial x
              {0, 0, 2e6},      // pure shear
              {-3e6, -3e6, 0},  // in-plane hydrostatic
              {0, 4e6, 0},      // uniaxial y
              {0.1, 1.0 / 3.0, -2.5e-300},
              {5e6, 1e6, 0}};
  f.interfaces.resize(3);
  f.interfaces[0] = {1e-4, -2e-5, 0.3e6, -0.1e6, 0.0, FailureMode::Intact, true};
  f.interfaces[1] = {2e-3, 1e-3, 0.0, 0.0, 1.0, FailureMode::Tension, false};
  f.interfaces[2] = {0.0, 5e-4, -1e6, 0.6e6, 0.5, FailureMode::Mixed, true};
  return f;
}

// A fresh empty directory under the build tree, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(FEMDEM_BINARY_DIR) / "test_scratch" /
            (std::string(info->test_suite_name()) + "." + info->name() + "." + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  // Names of the entries of the directory, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

// The setting of most writer tests: a scratch directory, the three-block mesh and its frame.
// A test suite uses it as `using CsvWriter = test::ThreeBlockWriterTest;` and TEST_F.
class ThreeBlockWriterTest : public ::testing::Test {
 protected:
  ScratchDir dir;
  Mesh mesh = three_block_mesh();
  OutputFrame frame = three_block_frame();
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Exact, locale-independent parse of a number written by the writers; fails the test on junk.
inline double parse_double(const std::string& s) {
  double v = 0.0;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(r.ec == std::errc() && r.ptr == s.data() + s.size()) << "not a number: \"" << s << "\"";
  return v;
}

struct CsvFile {
  std::vector<std::string> comments;  // comment lines without the leading "# "
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.push_back("");
  return out;
}

inline CsvFile read_csv(const std::filesystem::path& p) {
  CsvFile csv;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      EXPECT_TRUE(csv.header.empty()) << "comment after the header: " << line;
      csv.comments.push_back(line.substr(2));
    } else if (csv.header.empty()) {
      csv.header = split(line, ',');
    } else {
      csv.rows.push_back(split(line, ','));
    }
  }
  return csv;
}

// Tiny readers of the writers' own XML layout (not a general XML parser; the Python test
// checks well-formedness with a real one).
// Value of attribute `name` in the first element starting with `<tag`.
inline std::string xml_attribute(const std::string& xml, const std::string& tag, const std::string& name) {
  const size_t start = xml.find("<" + tag);
  if (start == std::string::npos) return "";
  const size_t end = xml.find('>', start);
  const size_t at = xml.find(" " + name + "=\"", start);
  if (at == std::string::npos || at > end) return "";
  const size_t v = at + name.size() + 3;
  return xml.substr(v, xml.find('"', v) - v);
}

// Whitespace-separated tokens of the DataArray whose opening tag is found by `key` (e.g.
// Name="connectivity"), searched from the first occurrence of `after` ("" = the start).
inline std::vector<std::string> data_array_tokens(const std::string& xml, const std::string& key,
                                                  const std::string& after = "") {
  const size_t from = after.empty() ? 0 : xml.find(after);
  if (from == std::string::npos) return {};
  const size_t at = xml.find(key, from);
  if (at == std::string::npos) return {};
  const size_t open_end = xml.find('>', at) + 1;
  const size_t close = xml.find("</DataArray>", open_end);
  std::istringstream ss(xml.substr(open_end, close - open_end));
  std::vector<std::string> tokens;
  std::string t;
  while (ss >> t) tokens.push_back(t);
  return tokens;
}

}  // namespace femdem::test
