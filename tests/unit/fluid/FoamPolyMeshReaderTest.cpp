// SPDX-License-Identifier: LGPL-3.0-or-later
// The OpenFOAM polyMesh reader: the cavity mesh that OpenFOAM v1912's blockMesh wrote
// (data/cavity, see its README) against checkMesh and writeCellVolumes/writeCellCentres;
// the list forms (faceCompactList, N{v}, lists without a size, comments); and the errors,
// each with its file:line.
#include "PolyMeshTestSupport.hpp"

#include "meshio/FoamPolyMeshReader.hpp"
#include "mesh/PolyMesh.hpp"
#include "util/FluidError.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <string>

namespace couplet::fluid::meshio {
namespace {

namespace fs = std::filesystem;
using mesh::PatchType;
using mesh::PolyMesh;
using mesh::testing::expectClosedCells;

const fs::path cavity = fs::path(COUPLET_FLUID_TEST_DATA) / "cavity";

::testing::AssertionResult contains(const std::string &text, const std::string &part)
{
  if (text.find(part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

/// Cell volumes and centres equal to OpenFOAM's writeCellVolumes / writeCellCentres
/// (cellVolumesCentres.txt of the case, 15 significant digits written).
void expectCellsAsOpenFoam(const PolyMesh &mesh, const fs::path &caseDir)
{
  std::ifstream in(caseDir / "cellVolumesCentres.txt");
  ASSERT_TRUE(in) << caseDir;
  std::string line;
  int c = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream row(line);
    double volume = 0.0;
    Eigen::Vector3d centre;
    row >> volume >> centre.x() >> centre.y() >> centre.z();
    ASSERT_LT(c, mesh.cellCount());
    EXPECT_NEAR(mesh.cellVolumes()[c], volume, 1e-13 * volume) << "cell " << c;
    EXPECT_LT((mesh.cellCentres()[c] - centre).norm(), 1e-14 * (1.0 + centre.norm())) << "cell " << c;
    ++c;
  }
  EXPECT_EQ(c, mesh.cellCount());
}

std::string header(const std::string &cls, const std::string &object, const std::string &format = "ascii")
{
  return "/*--- a banner comment, as OpenFOAM writes ---*\\\n\\*---*/\nFoamFile\n{\n    version     2.0;\n"
         "    format      " + format + ";\n    class       " + cls +
         ";\n    location    \"constant/polyMesh\";\n    object      " + object + ";\n}\n"
         "// * * * * * * * * //\n\n";
}

/// A one-cell unit cube in OpenFOAM's files, written with the less common list forms.
std::map<std::string, std::string> cubeFiles()
{
  return {
      {"points", header("vectorField", "points") +
                     "8\n(\n(0 0 0)\n(1 0 0)\n(1 1 0)\n(0 1 0)\n(0 0 1)\n(1 0 1)\n(1 1 1)\n(0 1 1)\n)\n"},
      {"faces", header("faceList", "faces") +
                    "6\n(\n4(0 3 2 1)\n4(4 5 6 7) // top\n4(0 1 5 4)\n4(1 2 6 5)\n4(2 3 7 6)\n4(3 0 4 7)\n)\n"},
      {"owner", header("labelList", "owner") + "6{0}\n"},
      {"neighbour", header("labelList", "neighbour") + "0()\n"},
      {"boundary", header("polyBoundaryMesh", "boundary") +
                       "2\n(\n    bottom\n    {\n        type            patch;\n        physicalType    inlet;\n"
                       "        nFaces          1;\n        startFace       0;\n    }\n"
                       "    rest\n    {\n        type            wall;\n        inGroups        List<word> 1(wall);\n"
                       "        nFaces          5;\n        startFace       1;\n    }\n)\n"
                       "// ************************************************************************* //\n"},
  };
}

/// Writes polyMesh files into a fresh folder per test.
class FoamReaderTest : public ::testing::Test {
protected:
  fs::path dir;

  void SetUp() override
  {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() / ("couplet-foam-" + std::string(info->name())) / "constant" / "polyMesh";
    fs::remove_all(dir.parent_path().parent_path());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir.parent_path().parent_path()); }

  void write(const std::map<std::string, std::string> &files)
  {
    for (const auto &[name, text] : files)
      std::ofstream(dir / name, std::ios::binary) << text;
  }
  std::string errorOf()
  {
    try {
      FoamPolyMeshReader::read(dir);
    } catch (const FluidError &e) {
      return e.what();
    }
    return "(no error)";
  }
  /// The error for the cube with one file replaced.
  std::string errorWith(const std::string &name, const std::string &text)
  {
    auto files = cubeFiles();
    files[name] = text;
    write(files);
    return errorOf();
  }
  std::string file(const std::string &name) const { return (dir / name).string(); }
};

TEST(FoamPolyMeshReader, CavityCountsAndPatches)
{
  const PolyMesh mesh = FoamPolyMeshReader::read(cavity); // the case folder
  // checkMesh: points 40, faces 55, internal faces 17, cells 12, boundary patches 3.
  EXPECT_EQ(mesh.pointCount(), 40);
  EXPECT_EQ(mesh.faceCount(), 55);
  EXPECT_EQ(mesh.internalFaceCount(), 17);
  EXPECT_EQ(mesh.cellCount(), 12);
  ASSERT_EQ(mesh.patches().size(), 3u);
  const struct {
    const char *name;
    PatchType type;
    int start, size;
  } expected[] = {{"movingWall", PatchType::Wall, 17, 4},
                  {"fixedWalls", PatchType::Wall, 21, 10},
                  {"frontAndBack", PatchType::Empty, 31, 24}};
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(mesh.patches()[p].name, expected[p].name);
    EXPECT_EQ(mesh.patches()[p].type, expected[p].type);
    EXPECT_EQ(mesh.patches()[p].start, expected[p].start);
    EXPECT_EQ(mesh.patches()[p].size, expected[p].size);
  }
  EXPECT_EQ(mesh.source(), (cavity / "constant" / "polyMesh").string());
  // The same mesh from the polyMesh folder itself.
  EXPECT_EQ(FoamPolyMeshReader::read(cavity / "constant" / "polyMesh").faceCount(), 55);
}

TEST(FoamPolyMeshReader, CavityGeometryEqualsOpenFoam)
{
  const PolyMesh mesh = FoamPolyMeshReader::read(cavity);
  // checkMesh: Total volume = 0.000115, Min volume = 5.93938124155404e-06,
  // Max volume = 1.42465764585057e-05; minimum and maximum face area.
  const std::vector<double> &v = mesh.cellVolumes();
  EXPECT_NEAR(std::accumulate(v.begin(), v.end(), 0.0), 0.000115, 1e-18);
  EXPECT_NEAR(*std::min_element(v.begin(), v.end()), 5.93938124155404e-06, 1e-19);
  EXPECT_NEAR(*std::max_element(v.begin(), v.end()), 1.42465764585057e-05, 1e-19);
  double minArea = 1e300, maxArea = 0.0;
  for (const Eigen::Vector3d &s : mesh.faceAreas()) {
    minArea = std::min(minArea, s.norm());
    maxArea = std::max(maxArea, s.norm());
  }
  EXPECT_NEAR(minArea, 0.000171018456411249, 1e-18);
  EXPECT_NEAR(maxArea, 0.00142465764585057, 1e-17);
  expectClosedCells(mesh, 1e-18);
  expectCellsAsOpenFoam(mesh, cavity);
}

TEST(FoamPolyMeshReader, PolyhedralDualMeshEqualsOpenFoam)
{
  // polyDualMesh of a skewed 3 x 2 x 2 block: 26 polyhedra with warped faces of 4 to 8
  // points (see data/dual/README.md).
  const fs::path dual = fs::path(COUPLET_FLUID_TEST_DATA) / "dual";
  const PolyMesh mesh = FoamPolyMeshReader::read(dual);
  // checkMesh: points 128, faces 173, internal faces 75, cells 36.
  EXPECT_EQ(mesh.pointCount(), 128);
  EXPECT_EQ(mesh.faceCount(), 173);
  EXPECT_EQ(mesh.internalFaceCount(), 75);
  EXPECT_EQ(mesh.cellCount(), 36);
  ASSERT_EQ(mesh.patches().size(), 3u);
  EXPECT_EQ(mesh.patch("walls").type, PatchType::Wall);
  EXPECT_EQ(mesh.patch("walls").size, 62);
  EXPECT_EQ(mesh.patch("bottom").type, PatchType::Patch);
  EXPECT_EQ(mesh.patch("bottom").start, 137);
  EXPECT_EQ(mesh.patch("top").type, PatchType::Symmetry);
  EXPECT_EQ(mesh.patch("top").size, 18);
  // checkMesh: Min volume = 0.00709897102158045. Max volume = 0.0994289202343191.
  // Total volume = 1.10249589699962.
  const std::vector<double> &v = mesh.cellVolumes();
  EXPECT_NEAR(std::accumulate(v.begin(), v.end(), 0.0), 1.10249589699962, 1e-13);
  EXPECT_NEAR(*std::min_element(v.begin(), v.end()), 0.00709897102158045, 1e-16);
  EXPECT_NEAR(*std::max_element(v.begin(), v.end()), 0.0994289202343191, 1e-16);
  expectCellsAsOpenFoam(mesh, dual);
  expectClosedCells(mesh, 1e-15);
}

TEST_F(FoamReaderTest, CubeWithUniformListsCommentsAndGroups)
{
  write(cubeFiles());
  const PolyMesh mesh = FoamPolyMeshReader::read(dir);
  EXPECT_EQ(mesh.cellCount(), 1);
  EXPECT_NEAR(mesh.cellVolumes()[0], 1.0, 1e-15);
  EXPECT_EQ(mesh.patch("bottom").type, PatchType::Patch);
  EXPECT_EQ(mesh.patch("rest").size, 5);
}

TEST_F(FoamReaderTest, FaceCompactListAndListsWithoutSize)
{
  auto files = cubeFiles();
  files["faces"] = header("faceCompactList", "faces") +
                   "7(0 4 8 12 16 20 24)\n24\n(\n0 3 2 1 4 5 6 7 0 1 5 4 1 2 6 5 2 3 7 6 3 0 4 7\n)\n";
  files["owner"] = header("labelList", "owner") + "(0 0 0 0 0 0)\n";
  files["neighbour"] = header("labelList", "neighbour") + "0\n(\n)\n";
  write(files);
  const PolyMesh mesh = FoamPolyMeshReader::read(dir);
  EXPECT_EQ(mesh.faceCount(), 6);
  EXPECT_EQ(mesh.facePoint(1, 3), 7);
  EXPECT_NEAR(mesh.cellVolumes()[0], 1.0, 1e-15);
}

TEST_F(FoamReaderTest, CavityAsFaceCompactListEqualsFaceList)
{
  const PolyMesh reference = FoamPolyMeshReader::read(cavity);
  for (const char *name : {"points", "owner", "neighbour", "boundary"})
    fs::copy_file(cavity / "constant" / "polyMesh" / name, dir / name);
  std::ostringstream faces;
  faces << header("faceCompactList", "faces") << reference.faceOffsets().size() << "\n(\n";
  for (int o : reference.faceOffsets())
    faces << o << "\n";
  faces << ")\n\n" << reference.facePoints().size() << "\n(\n";
  for (int p : reference.facePoints())
    faces << p << "\n";
  faces << ")\n";
  write({{"faces", faces.str()}});
  const PolyMesh mesh = FoamPolyMeshReader::read(dir);
  EXPECT_EQ(mesh.facePoints(), reference.facePoints());
  EXPECT_EQ(mesh.cellVolumes(), reference.cellVolumes());
}

TEST_F(FoamReaderTest, OldNeighbourPaddedWithMinusOne)
{
  EXPECT_EQ(errorWith("neighbour", header("labelList", "neighbour") + "6{-1}\n"), "(no error)");
}

TEST_F(FoamReaderTest, UnsupportedPatchTypeNamesFileLine)
{
  auto files = cubeFiles();
  std::string &b = files["boundary"];
  b.replace(b.find("type            wall"), 20, "type            cyclic");
  write(files);
  // The header takes 12 lines; "rest { type" is on line 24.
  EXPECT_EQ(errorOf(), file("boundary") + ":24: patch 'rest' has type 'cyclic', which is not supported; "
                                          "supported types: patch, wall, empty, symmetryPlane, symmetry (cyclic, "
                                          "processor and wedge patches are not: reconstructPar a decomposed case, "
                                          "or mesh without periodic/axisymmetric patches)");
}

TEST_F(FoamReaderTest, BinaryFormatIsRefused)
{
  EXPECT_TRUE(contains(errorWith("points", header("vectorField", "points", "binary") + "8\n("),
                       file("points") + ":6: format binary is not supported: convert the mesh with "
                                        "foamFormatConvert"));
}

TEST_F(FoamReaderTest, CompressedFilesAreRefused)
{
  auto files = cubeFiles();
  write(files);
  fs::rename(dir / "points", dir / "points.gz");
  EXPECT_TRUE(contains(errorOf(), file("points") + ": only the compressed points.gz exists; uncompress it"));
  write({{"points", std::string("\x1f\x8b\x08\x00 not really gzip", 20)}});
  EXPECT_TRUE(contains(errorOf(), file("points") + ": the file is gzip-compressed"));
}

TEST_F(FoamReaderTest, MissingFileAndWrongClass)
{
  write(cubeFiles());
  fs::remove(dir / "neighbour");
  EXPECT_TRUE(contains(errorOf(), file("neighbour") + ": no such file"));
  EXPECT_EQ(errorWith("owner", header("faceList", "owner") + "6{0}\n"),
            file("owner") + ":7: header class is 'faceList', expected labelList for this polyMesh file");
  EXPECT_TRUE(contains(errorWith("points", "8\n(\n)\n"), file("points") + ":1: expected the header `FoamFile {"));
}

TEST_F(FoamReaderTest, ParseErrorsNameFileLineAndWhatWasExpected)
{
  // A face list one entry short: ')' where the 6th face should start.
  EXPECT_EQ(errorWith("faces", header("faceList", "faces") + "6\n(\n4(0 3 2 1)\n4(4 5 6 7)\n4(0 1 5 4)\n"
                                                             "4(1 2 6 5)\n4(2 3 7 6)\n)\n"),
            file("faces") + ":20: expected '(' opening the points of face entry 5 of 6, e.g. 4(0 1 2 3), found ')'");
  EXPECT_EQ(errorWith("faces", header("faceList", "faces") + "6\n(\n4(0 3 2 x)\n"),
            file("faces") + ":15: expected a point index of face entry 0 of 6 or ')' (an integer), found 'x'");
  EXPECT_EQ(errorWith("points", header("vectorField", "points") + "8\n(\n(0 0)\n"),
            file("points") + ":15: expected coordinate 2 of point entry 0 of 8 (a number), found ')'");
  EXPECT_EQ(errorWith("owner", header("labelList", "owner") + "7{0}\n"),
            file("owner") + ": 7 owners for the 6 faces of " + file("faces") +
                "; owner needs one cell per face (were the files written by the same run?)");
  EXPECT_EQ(errorWith("owner", header("labelList", "owner") + "3(0 0 0 0)\n"),
            file("owner") + ":13: expected ')' closing the list of 3 owner entries, found '0' (the list has more "
                            "entries than its size says)");
  EXPECT_TRUE(contains(errorWith("neighbour", header("labelList", "neighbour") + "0() /* never closed\n"),
                       file("neighbour") + ":13: the comment opened here with /* is never closed"));
  auto files = cubeFiles();
  std::string &b = files["boundary"];
  b.replace(b.find("        nFaces          5;\n"), 26, "");
  write(files);
  EXPECT_TRUE(contains(errorOf(), file("boundary") + ":22: patch 'rest' has no 'nFaces' entry"));
}

TEST_F(FoamReaderTest, PatchRangesNameTheBoundaryLine)
{
  auto files = cubeFiles();
  std::string &b = files["boundary"];
  b.replace(b.find("nFaces          5"), 17, "nFaces          4");
  write(files);
  EXPECT_EQ(errorOf(), file("boundary") + ":29: the patches end at face 5 but there are 6 faces; the last patch's "
                                          "startFace + nFaces must be the number of faces");
  files = cubeFiles();
  files["boundary"].replace(files["boundary"].find("startFace       1;"), 18, "startFace       2;");
  write(files);
  EXPECT_EQ(errorOf(), file("boundary") + ":22: patch 'rest' has startFace 2, expected 1 (the previous patch's "
                                          "startFace + nFaces)");
}

TEST_F(FoamReaderTest, MeshInvariantsAreCheckedToo)
{
  // An owner numbering with a gap: PolyMesh's message, naming the polyMesh folder.
  EXPECT_EQ(errorWith("owner", header("labelList", "owner") + "6{1}\n"),
            dir.string() + ": cell 0 has no faces, but cells up to 1 are named: number the cells 0..n-1 without gaps");
}

} // namespace
} // namespace couplet::fluid::meshio
