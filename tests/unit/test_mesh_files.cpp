// Scanned shoes from PLY and STL files: every encoding round-trips a closed box, and every kind
// of broken file is refused with a message naming the file, the line where there is one, and
// what is wrong.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "mesh_bytes.hpp"
#include "shoe/mesh_files.hpp"

namespace capek {
namespace {

// A 10 × 6 × 4 cm box: shoe-sized, closed, outward.
TriangleMesh box() {
  return test::closed_box({0.05, 0.03, 0.02}, {0.01, 0, 0.02});
}

std::optional<TriangleMesh> load(const std::string& bytes, std::string* error, const std::string& label = "scan.ply",
                                 double scale = 1) {
  return load_mesh_bytes(bytes, label, error, scale);
}

// Loads bytes that must fail and returns the message.
std::string refusal(const std::string& bytes, const std::string& label = "scan.ply", double scale = 1) {
  std::string error;
  const auto m = load(bytes, &error, label, scale);
  EXPECT_FALSE(m.has_value()) << "loaded what should have been refused";
  EXPECT_FALSE(error.empty());
  return error;
}

void expect_same_box(const std::optional<TriangleMesh>& m, const std::string& error, double tolerance) {
  ASSERT_TRUE(m.has_value()) << error;
  const TriangleMesh b = box();
  ASSERT_EQ(m->vertices.size(), b.vertices.size()) << "STL corners welded back into 8 vertices";
  ASSERT_EQ(m->triangles.size(), b.triangles.size());
  EXPECT_TRUE(m->regions.empty()) << "regions are assign_regions' job";
  EXPECT_NEAR(m->total_area(), b.total_area(), 1e-6);
  // Triangle by triangle the same corners in the same order, so the same outward normals.
  for (std::size_t t = 0; t < b.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      ASSERT_LT((m->vertices[m->triangles[t][k]] - b.vertices[b.triangles[t][k]]).norm(), tolerance) << t;
  EXPECT_TRUE(mesh_problems(*m).empty());
}

std::string ply(const std::string& format, const std::string& elements, const std::string& data) {
  return "ply\nformat " + format + " 1.0\n" + elements + "end_header\n" + data;
}

// A box in ascii PLY, its data from line kFirstDataLine on: 8 vertex lines, then 12 faces.
const std::string kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
constexpr int kFirstDataLine = 10;

std::string ascii_box_with_face(int face, const std::string& line) {
  const TriangleMesh b = box();
  std::string s = kAsciiHeader;
  for (const auto& v : b.vertices)
    s += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (int t = 0; t < 12; ++t) {
    const auto& f = b.triangles[t];
    s += t == face ? line + "\n"
                   : "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  }
  return s;
}

TEST(MeshFiles, EveryEncodingRoundTripsAClosedBox) {
  const TriangleMesh b = box();
  std::string e;
  expect_same_box(load(test::ply_ascii(b), &e), e, 1e-12);
  expect_same_box(load(test::ply_binary(b, false), &e), e, 1e-7);
  expect_same_box(load(test::ply_binary(b, true), &e), e, 1e-7);
  expect_same_box(load(test::stl_ascii(b), &e, "scan.stl"), e, 1e-7);
  expect_same_box(load(test::stl_binary(b), &e, "scan.stl"), e, 1e-7);
  // Binary STL that starts like an ascii one, as many exporters write it; no .stl name to help.
  const std::string solid = test::stl_binary(b, "solid exported by a CAD program");
  ASSERT_EQ(solid.substr(0, 5), "solid");
  expect_same_box(load(solid, &e, "scan.bin"), e, 1e-7);
}

TEST(MeshFiles, BigEndianBytesAreReadInTheirOrder) {
  // One float written by hand in big-endian order: 0x3DCCCCCD is 0.1f.
  std::string data;
  const unsigned char tenth[4] = {0x3D, 0xCC, 0xCC, 0xCD};
  const TriangleMesh b = box();
  const std::string be = test::ply_binary(b, true);
  const std::size_t start = be.find("end_header\n") + 11;
  EXPECT_NE(std::memcmp(be.data() + start, tenth, 4), 0);
  std::string edited = be;
  std::memcpy(edited.data() + start, tenth, 4);  // vertex 0's x
  std::string e;
  const auto m = load(edited, &e);
  ASSERT_TRUE(m.has_value()) << e;
  EXPECT_FLOAT_EQ(static_cast<float>(m->vertices[0].x()), 0.1f);
  // The same bytes read as little-endian would be a tiny negative number, not 0.1.
  std::string little = edited;
  little.replace(little.find("binary_big_endian"), 17, "binary_little_endian");
  const auto wrong = load(little, &e);
  EXPECT_TRUE(!wrong || std::abs(wrong->vertices[0].x() - 0.1) > 0.01);
}

TEST(MeshFiles, PlyExtrasAreSkippedAndPolygonsFanned) {
  // Normals, colours, a texture-coordinate list, an edge element, double coordinates, quads
  // with ushort counts and uint indices named vertex_index, a comment anywhere.
  const std::string header =
      "ply\nformat ascii 1.0\ncomment scanner v2\nobj_info rig 3\nelement vertex 8\nproperty double x\n"
      "property float nx\nproperty double y\nproperty double z\nproperty uchar red\n"
      "element face 6\nproperty list ushort uint vertex_index\nproperty list uchar float texcoord\n"
      "element edge 2\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const TriangleMesh b = box();
  std::string s = header;
  for (const auto& v : b.vertices)
    s += std::to_string(v.x()) + " 0.5 " + std::to_string(v.y()) + " " + std::to_string(v.z()) + " 255\n";
  // The box's faces as quads, corners in the triangles' order.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads)
    s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
         std::to_string(q[3]) + " 2 0.1 0.2\n";
  s += "0 1\n1 2\n";
  std::string e;
  const auto m = load(s, &e);
  ASSERT_TRUE(m.has_value()) << e;
  EXPECT_EQ(m->vertices.size(), 8u);
  EXPECT_EQ(m->triangles.size(), 12u) << "each quad as two triangles";
  EXPECT_NEAR(m->total_area(), b.total_area(), 1e-9);
  EXPECT_TRUE(mesh_problems(*m).empty());

  // Binary: an element before the vertices with a list in it, skipped by what it declares.
  std::string bin = ply("binary_little_endian",
                        "element camera 1\nproperty list uchar short view\nproperty double focal\n"
                        "element vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 12\nproperty list uchar int vertex_indices\n",
                        "");
  bin += '\x02';
  bin.append("\x01\x00\x02\x00", 4);
  const double focal = 0.035;
  bin.append(reinterpret_cast<const char*>(&focal), 8);
  const std::string plain = test::ply_binary(b, false);
  bin += plain.substr(plain.find("end_header\n") + 11);
  expect_same_box(load(bin, &e), e, 1e-7);
}

TEST(MeshFiles, ScaleTurnsMillimetresIntoMetres) {
  TriangleMesh mm = box();
  for (auto& v : mm.vertices) v *= 1000;
  std::string e;
  EXPECT_FALSE(load(test::ply_ascii(mm), &e).has_value());
  EXPECT_NE(e.find("scale: 0.001"), std::string::npos) << e;
  expect_same_box(load(test::ply_ascii(mm), &e, "scan.ply", 0.001), e, 1e-12);
  EXPECT_NE(refusal(test::ply_ascii(box()), "scan.ply", 0).find("scale must be a positive number"), std::string::npos);
}

TEST(MeshFiles, FilesAreReadFromDiskAndMissingOnesNamed) {
  const auto dir = std::filesystem::temp_directory_path() / ("capek_mesh_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "scan.stl").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << test::stl_binary(box());
  }
  std::string e;
  expect_same_box(load_mesh_file(path, &e), e, 1e-7);
  EXPECT_FALSE(load_mesh_file((dir / "nowhere.ply").string(), &e).has_value());
  EXPECT_EQ(e, (dir / "nowhere.ply").string() + ": file not found");
  EXPECT_FALSE(load_mesh_file(dir.string(), &e).has_value());
  EXPECT_NE(e.find("folder"), std::string::npos) << e;
  { std::ofstream out(path, std::ios::binary | std::ios::trunc); }
  EXPECT_FALSE(load_mesh_file(path, &e).has_value());
  EXPECT_EQ(e, path + ": empty file");
  std::filesystem::remove_all(dir);
}

TEST(MeshFiles, UnknownFormatsAreNamedAsSuch) {
  EXPECT_EQ(refusal("", "scan.ply"), "scan.ply: empty file");
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string e = refusal(obj, "scan.obj");
  EXPECT_EQ(e.rfind("scan.obj: unknown format", 0), 0u) << e;
  EXPECT_NE(refusal("plywood\n", "a.ply").find("unknown format"), std::string::npos) << "'ply' must be the whole line";
}

TEST(MeshFiles, BadPlyHeadersSayWhichLine) {
  auto header_error = [](const std::string& bytes) { return refusal(bytes); };
  EXPECT_EQ(header_error("ply\nformat ascii 1.0\nelement vertex 3\n"), "scan.ply: bad header: no end_header line");
  EXPECT_EQ(
      header_error("ply\nformat utf8 1.0\nend_header\n"),
      "scan.ply:2: bad header: unknown format 'utf8' (expected ascii, binary_little_endian or binary_big_endian)");
  EXPECT_EQ(header_error("ply\nelement vertex 1\nproperty float x\nend_header\n"),
            "scan.ply: bad header: no format line");
  EXPECT_EQ(header_error(ply("ascii", "element vertex 8\nproperty float32 x\nproperty real y\n", "")),
            "scan.ply:5: bad header: unknown property type 'real'");
  EXPECT_EQ(header_error(ply("ascii", "property float x\n", "")),
            "scan.ply:3: bad header: a property before any element");
  EXPECT_EQ(header_error(ply("ascii", "element vertex many\n", "")),
            "scan.ply:3: bad header: element vertex's count 'many' is not a whole number");
  EXPECT_EQ(header_error(ply("ascii", "element vertex 1\nproperty float x\nproperty float y\n", "")),
            "scan.ply:3: bad header: the vertex element has no scalar property 'z'");
  EXPECT_EQ(header_error(ply("ascii",
                             "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty int vertex_indices\n",
                             "")),
            "scan.ply:7: bad header: the face element has no list property vertex_indices (or vertex_index)");
  EXPECT_EQ(header_error(ply("ascii",
                             "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list float int vertex_indices\n",
                             "")),
            "scan.ply:8: bad header: a list's count type must be an integer type, got 'float'");
  EXPECT_EQ(header_error(ply("ascii", "elephant 3\n", "")), "scan.ply:3: bad header: unexpected line 'elephant 3'");
}

TEST(MeshFiles, BadPlyDataSaysWhereAndWhat) {
  // Face 3 is on line kFirstDataLine + 8 + 3.
  const int face3 = kFirstDataLine + 8 + 3;
  EXPECT_EQ(refusal(ascii_box_with_face(3, "3 0 9 1")),
            "scan.ply:" + std::to_string(face3) + ": face 3 has index 9 but there are 8 vertices");
  EXPECT_EQ(refusal(ascii_box_with_face(3, "3 0 -1 1")),
            "scan.ply:" + std::to_string(face3) + ": face 3 has index -1 but there are 8 vertices");
  EXPECT_EQ(refusal(ascii_box_with_face(3, "2 0 1")),
            "scan.ply:" + std::to_string(face3) + ": face 3 has 2 vertices: a face needs at least 3");
  EXPECT_EQ(refusal(ascii_box_with_face(3, "3 0 1")),
            "scan.ply:" + std::to_string(face3) + ": face 3 has no value for 'vertex_indices' (the line ends)");
  EXPECT_EQ(refusal(ascii_box_with_face(3, "3 0 1 2 7")),
            "scan.ply:" + std::to_string(face3) + ": face 3 has more values than the header declares");
  EXPECT_EQ(refusal(ascii_box_with_face(3, "3 0 x 2")),
            "scan.ply:" + std::to_string(face3) + ": face 3: 'x' is not a number (vertex_indices)");

  // A vertex with a NaN, on its own line.
  std::string nan = test::ply_ascii(box());
  const std::size_t v2 = nan.find('\n', nan.find('\n', nan.find("end_header\n") + 11) + 1) + 1;
  nan.replace(v2, nan.find(' ', v2) - v2, "nan");
  const int nan_line =
      1 + static_cast<int>(std::count(nan.begin(), nan.begin() + static_cast<std::ptrdiff_t>(v2), '\n'));
  EXPECT_EQ(
      refusal(nan).rfind("scan.ply:" + std::to_string(nan_line) + ": vertex 2 has a non-finite coordinate (nan, ", 0),
      0u)
      << refusal(nan);

  // Truncation, ascii and binary.
  const std::string ascii = test::ply_ascii(box());
  EXPECT_EQ(refusal(ascii.substr(0, ascii.rfind("3 ", ascii.size() - 2))),
            "scan.ply: truncated data: the file ends after 11 of 12 face lines");
  const std::string binary = test::ply_binary(box(), false);
  EXPECT_EQ(refusal(binary.substr(0, binary.size() - 13)),  // just before the last face's count
            "scan.ply: truncated data: the file ends inside face 11 of 12 (" + std::to_string(binary.size() - 13) +
                " bytes)");
  EXPECT_EQ(refusal(binary.substr(0, binary.size() - 3)),  // inside its indices
            "scan.ply: truncated data: the file ends inside face 11 of 12 (its vertex_indices lists 3 entries)");
  const std::string be = test::ply_binary(box(), true);
  const std::size_t data = be.find("end_header\n") + 11;
  EXPECT_EQ(refusal(be.substr(0, data + 12 * 5 + 6)),
            "scan.ply: truncated data: the file ends inside vertex 5 of 8 (" + std::to_string(data + 66) + " bytes)");
  // A binary face whose count runs past the end of the file.
  std::string runaway = binary;
  runaway[binary.size() - 13] = static_cast<char>(200);  // face 11's count
  EXPECT_EQ(refusal(runaway),
            "scan.ply: truncated data: the file ends inside face 11 of 12 (its vertex_indices lists 200 entries)");

  // No faces at all, or an empty face element.
  EXPECT_EQ(
      refusal(ply("ascii", "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n", "0 0 0\n")),
      "scan.ply: no triangles: there is no face element (a point cloud is not a surface)");
  EXPECT_EQ(refusal(ply("ascii",
                        "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 0\nproperty list uchar int vertex_indices\n",
                        "0 0 0\n")),
            "scan.ply:7: no triangles: the face element is empty");
}

TEST(MeshFiles, BadStlSaysWhereAndWhat) {
  const std::string good = test::stl_ascii(box());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // Line 4 holds the first facet's first vertex.
  EXPECT_EQ(refusal(with("vertex", "vertx"), "scan.stl"), "scan.stl:4: expected 'vertex' or 'endloop', got 'vertx'");
  EXPECT_EQ(refusal(with("outer loop", "outer lope"), "scan.stl"),
            "scan.stl:3: expected 'loop' after 'outer', got 'lope'");
  const std::string v =
      good.substr(good.find("vertex") + 7, good.find('\n', good.find("vertex")) - good.find("vertex") - 7);
  EXPECT_EQ(refusal(with(v, "0 inf 0"), "scan.stl"), "scan.stl:4: facet 0 has a non-finite corner (0, inf, 0)");
  EXPECT_EQ(refusal(with(v, "0 zero 0"), "scan.stl"),
            "scan.stl:4: expected a number for a vertex coordinate, got 'zero'");
  EXPECT_EQ(refusal(good.substr(0, good.find("endsolid")), "scan.stl"),
            "scan.stl: truncated data: the file ends after 12 facets with no 'endsolid'");
  EXPECT_EQ(refusal(good.substr(0, good.find("endloop")), "scan.stl"),
            "scan.stl: truncated data: the file ends inside facet 0");
  EXPECT_EQ(refusal("solid empty\nendsolid empty\n", "scan.stl"), "scan.stl: no triangles: the solid has no facets");

  const std::string binary = test::stl_binary(box());
  // Cut short: the size no longer fits the count, and the name says STL.
  EXPECT_EQ(refusal(binary.substr(0, binary.size() - 10), "scan.stl"),
            "scan.stl: truncated data: the binary STL's header says 12 triangles, which take 84 + 50 × 12 bytes, "
            "but the file has " +
                std::to_string(binary.size() - 10));
  // The same cut short file starting with "solid" is not taken for ascii: it holds binary zeros.
  const std::string solid = test::stl_binary(box(), "solid cad");
  EXPECT_NE(refusal(solid.substr(0, solid.size() - 10), "scan.bin").find("binary STL's header says 12 triangles"),
            std::string::npos);
  EXPECT_EQ(refusal(binary.substr(0, 40), "scan.stl"),
            "scan.stl: truncated data: 40 bytes is shorter than a binary STL's 84-byte header");
  std::string inf = binary;
  const float infinity = INFINITY;
  std::memcpy(inf.data() + 84 + 50 * 2 + 12 + 4, &infinity, 4);  // triangle 2, corner 0, y
  EXPECT_EQ(refusal(inf, "scan.stl").rfind("scan.stl: triangle 2 (byte 196) has a non-finite corner (", 0), 0u)
      << refusal(inf, "scan.stl");
  std::string none(84, '\0');
  EXPECT_EQ(refusal(none, "scan.stl"), "scan.stl: no triangles: the binary STL's header says 0 triangles");
}

TEST(MeshProblems, ABrokenSurfaceIsRefusedWithItsCounts) {
  TriangleMesh doubled = box();
  doubled.triangles.push_back(doubled.triangles[0]);  // a stray copy: its 3 edges now carry 3 triangles
  auto problems = mesh_problems(doubled);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "3 edges are shared by more than 2 triangles (non-manifold: duplicated or stray faces)");
  std::string e;
  EXPECT_FALSE(load(test::ply_ascii(doubled), &e).has_value());
  EXPECT_EQ(e, "scan.ply: not usable as a shoe: " + problems[0]);

  TriangleMesh flipped = box();
  std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
  problems = mesh_problems(flipped);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "3 edges join triangles wound opposite ways (inconsistent orientation: some normals point inwards)");

  // Degenerate triangles: one in 13 is more than 1 %; one in 200 is tolerated.
  TriangleMesh flat = box();
  flat.triangles.push_back({0, 0, 1});
  problems = mesh_problems(flat);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "1 of 13 triangles are degenerate (zero area), more than 1 %");
  const TriangleMesh cube = test::closed_box({0.01, 0.01, 0.01}, {0, 0, 0});
  TriangleMesh big;  // 20 separate 2 cm cubes in a 0.5 m column: 240 triangles, then 2 degenerate
  for (int i = 0; i < 20; ++i) {
    const int base = static_cast<int>(big.vertices.size());
    for (const auto& v : cube.vertices) big.vertices.push_back(v + Eigen::Vector3d(0, 0, 0.025 * i));
    for (const auto& t : cube.triangles) big.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  big.triangles.push_back({0, 1, 1});
  big.triangles.push_back({2, 2, 2});
  EXPECT_TRUE(mesh_problems(big).empty()) << mesh_problems(big)[0];

  EXPECT_EQ(mesh_problems(TriangleMesh{}), std::vector<std::string>{"the mesh is empty (no triangles)"});
  TriangleMesh out_of_range = box();
  out_of_range.triangles[0][1] = 42;
  EXPECT_EQ(mesh_problems(out_of_range),
            std::vector<std::string>{"1 triangle corner refers to no vertex (index out of range)"});
  TriangleMesh nan = box();
  nan.vertices[3].y() = std::nan("");
  EXPECT_EQ(mesh_problems(nan), std::vector<std::string>{"1 vertex has non-finite coordinates"});
}

TEST(MeshProblems, ASizeNoShoeHasSuggestsTheScale) {
  TriangleMesh mm = box();
  for (auto& v : mm.vertices) v *= 1000;  // 100 mm read as 100 m
  auto problems = mesh_problems(mm);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "its bounding box is 100 × 60 × 40 m, larger than a shoe (0.03 … 0.6 m): are the units right? scale: 0.001 "
            "would make it 0.1 m long");
  // Loaded with scale 0.01 where 0.00001 was needed (a file in hundredths of millimetres?).
  TriangleMesh tiny = box();
  for (auto& v : tiny.vertices) v *= 0.1;
  problems = mesh_problems(tiny, 0.01);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "its bounding box is 0.01 × 0.006 × 0.004 m, smaller than a shoe (0.03 … 0.6 m): are the units right? "
            "scale: 0.1 would make it 0.1 m long");
  EXPECT_TRUE(mesh_problems(box()).empty());
}

}  // namespace
}  // namespace capek
