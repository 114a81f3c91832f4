// SPDX-License-Identifier: LGPL-3.0-or-later
#include "config/MeshLoader.hpp"

#include "common/Suggest.hpp"
#include "meshio/FoamPolyMeshReader.hpp"
#include "meshio/GmshFileReader.hpp"
#include "meshio/GmshPolyMeshBuilder.hpp"

#include <algorithm>
#include <filesystem>

namespace couplet::fluid::config {

using couplet::common::didYouMean;
using couplet::common::joinNames;
using couplet::common::suggest;
namespace {

namespace fs = std::filesystem;
using mesh::PatchType;

PatchType patchType(const std::string &word)
{
  if (word == "wall")
    return PatchType::Wall;
  if (word == "empty")
    return PatchType::Empty;
  if (word == "symmetry")
    return PatchType::Symmetry;
  return PatchType::Patch;
}

mesh::PolyMesh gmsh(const MeshConfig &config)
{
  const meshio::GmshFile file = meshio::GmshFileReader::read(config.file);
  std::vector<std::string> surfaces;
  for (const auto &[key, name] : file.physicalNames)
    if (key.first == 2)
      surfaces.push_back(name);
  std::map<std::string, PatchType> types;
  for (const auto &[name, word] : config.patchTypes) {
    if (std::find(surfaces.begin(), surfaces.end(), name) == surfaces.end()) {
      const auto line = config.patchTypeLines.find(name);
      throw FluidError(line != config.patchTypeLines.end() ? line->second : config.where,
                       "'mesh.patch-types' gives a type for '" + name + "', which is no physical surface of " +
                           config.file +
                           suggest(name, surfaces, "its physical surfaces are: " + joinNames(surfaces) +
                                                       "; correct the name, or name the surface in the .geo: "
                                                       "`Physical Surface(\"" + name + "\") = {...};`"));
    }
    types[name] = patchType(word);
  }
  return meshio::GmshPolyMeshBuilder::build(file, types);
}

mesh::PolyMesh openFoam(const MeshConfig &config)
{
  if (!config.patchTypes.empty()) {
    const SourceLine where = config.patchTypeLines.empty() ? config.where : config.patchTypeLines.begin()->second;
    throw FluidError(where, "'mesh.patch-types' is given, but " + config.file +
                                " is an OpenFOAM mesh, whose patches carry their types in "
                                "constant/polyMesh/boundary (`type wall;`); remove `patch-types` from `mesh`");
  }
  const fs::path dir(config.file);
  for (const fs::path &candidate : {dir / "constant" / "polyMesh", dir / "polyMesh", dir})
    if (fs::is_regular_file(candidate / "faces") || fs::is_regular_file(candidate / "owner"))
      return meshio::FoamPolyMeshReader::read(candidate);
  throw FluidError(config.where, "'mesh.file' is the folder " + config.file +
                                     ", which holds no OpenFOAM mesh (constant/polyMesh/faces); give the case "
                                     "folder or its constant/polyMesh folder, e.g. `file: cavity`, or a Gmsh "
                                     "file, e.g. `file: channel.msh`");
}

mesh::PolyMesh read(const MeshConfig &config)
{
  const fs::path path(config.file);
  std::error_code error;
  if (!fs::exists(path, error))
    throw FluidError(config.where, "the mesh " + config.file +
                                       " does not exist ('mesh.file' is read relative to the case file's "
                                       "folder); correct the path, e.g. `file: channel.msh`");
  if (fs::is_directory(path))
    return openFoam(config);
  if (path.extension() == ".msh")
    return gmsh(config);
  throw FluidError(config.where, "the mesh " + config.file +
                                     " is neither a Gmsh .msh file nor an OpenFOAM case folder; convert it with "
                                     "Gmsh (`gmsh -0 " + path.filename().string() +
                                     " -format msh41 -o mesh.msh`) and write `file: mesh.msh`");
}

} // namespace

mesh::PolyMesh loadMesh(const MeshConfig &config)
{
  mesh::PolyMesh mesh = read(config);
  if (config.scale != 1.0) {
    std::vector<Eigen::Vector3d> points = mesh.points();
    for (Eigen::Vector3d &p : points)
      p *= config.scale;
    mesh.movePoints(std::move(points));
  }
  return mesh;
}

} // namespace couplet::fluid::config
