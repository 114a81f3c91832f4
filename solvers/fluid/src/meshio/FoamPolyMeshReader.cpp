// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/FoamPolyMeshReader.hpp"

#include "meshio/FoamBoundary.hpp"
#include "meshio/FoamFile.hpp"
#include "meshio/FoamLists.hpp"
#include "util/FluidError.hpp"

#include <string>
#include <vector>

namespace couplet::fluid::meshio {
namespace {

namespace fs = std::filesystem;

/// Throws unless the header's class is one of @p expected ("a | b").
void expectClass(FoamFile &file, const std::vector<std::string> &expected)
{
  const std::string found = file.header("class");
  std::string list;
  for (const std::string &c : expected) {
    if (c == found)
      return;
    list += (list.empty() ? "" : " or ") + c;
  }
  throw FluidError(SourceLine{file.name(), file.headerLine()},
                   "header class is '" + found + "', expected " + list + " for this polyMesh file");
}

} // namespace

mesh::PolyMesh FoamPolyMeshReader::read(const fs::path &directory)
{
  const fs::path dir = fs::is_directory(directory / "constant" / "polyMesh") ? directory / "constant" / "polyMesh"
                                                                               : directory;
  if (!fs::is_directory(dir))
    throw FluidError(directory.string() + ": no such folder; give a case folder holding constant/polyMesh "
                                          "or the polyMesh folder itself");
  const std::string name = dir.string();
  auto open = [&](const char *file) { return FoamFile(dir / file, name + "/" + file); };

  FoamFile pointsFile = open("points");
  expectClass(pointsFile, {"vectorField"});
  std::vector<Eigen::Vector3d> points = FoamLists::vectors(pointsFile.tokens(), "point");
  pointsFile.expectEnd("the list of points");

  FoamFile facesFile = open("faces");
  expectClass(facesFile, {"faceList", "faceCompactList"});
  std::vector<int> offsets, facePoints;
  if (facesFile.header("class") == "faceCompactList") {
    offsets = FoamLists::labels(facesFile.tokens(), "face offset");
    facePoints = FoamLists::labels(facesFile.tokens(), "face point");
    if (offsets.empty() || offsets.front() != 0 || offsets.back() != static_cast<int>(facePoints.size()))
      throw FluidError(facesFile.name() + ": faceCompactList offsets must run from 0 to the number of point "
                                          "indices (" +
                       std::to_string(facePoints.size()) + ")");
    for (std::size_t f = 1; f < offsets.size(); ++f)
      if (offsets[f] < offsets[f - 1])
        throw FluidError(facesFile.name() + ": faceCompactList offset " + std::to_string(f) + " (" +
                         std::to_string(offsets[f]) + ") is below the one before it (" +
                         std::to_string(offsets[f - 1]) + "); offsets never decrease");
  } else {
    FoamLists::faces(facesFile.tokens(), offsets, facePoints);
  }
  facesFile.expectEnd("the list of faces");
  const int faceCount = static_cast<int>(offsets.size()) - 1;

  FoamFile ownerFile = open("owner");
  expectClass(ownerFile, {"labelList"});
  std::vector<int> owner = FoamLists::labels(ownerFile.tokens(), "owner");
  ownerFile.expectEnd("the list of owners");
  if (static_cast<int>(owner.size()) != faceCount)
    throw FluidError(ownerFile.name() + ": " + std::to_string(owner.size()) + " owners for the " +
                     std::to_string(faceCount) + " faces of " + facesFile.name() +
                     "; owner needs one cell per face (were the files written by the same run?)");

  FoamFile neighbourFile = open("neighbour");
  expectClass(neighbourFile, {"labelList"});
  std::vector<int> neighbour = FoamLists::labels(neighbourFile.tokens(), "neighbour");
  neighbourFile.expectEnd("the list of neighbours");
  // Old OpenFOAM wrote one neighbour per face, -1 on the boundary.
  if (static_cast<int>(neighbour.size()) == faceCount)
    while (!neighbour.empty() && neighbour.back() == -1)
      neighbour.pop_back();
  if (static_cast<int>(neighbour.size()) > faceCount)
    throw FluidError(neighbourFile.name() + ": " + std::to_string(neighbour.size()) +
                     " neighbours for only " + std::to_string(faceCount) + " faces; neighbour has one "
                     "cell per internal face");

  FoamFile boundaryFile = open("boundary");
  expectClass(boundaryFile, {"polyBoundaryMesh"});
  std::vector<mesh::Patch> patches = FoamBoundary::read(boundaryFile, faceCount, static_cast<int>(neighbour.size()));

  return mesh::PolyMesh(std::move(points), std::move(offsets), std::move(facePoints), std::move(owner),
                        std::move(neighbour), std::move(patches), name);
}

} // namespace couplet::fluid::meshio
