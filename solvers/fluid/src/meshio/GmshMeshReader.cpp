// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/GmshMeshReader.hpp"

#include "meshio/GmshFileReader.hpp"
#include "meshio/GmshPolyMeshBuilder.hpp"

namespace couplet::fluid::meshio {

mesh::PolyMesh readGmshMesh(const std::string &path,
                            const std::map<std::string, mesh::PatchType> &patchTypes)
{
  return GmshPolyMeshBuilder::build(GmshFileReader::read(path), patchTypes);
}

} // namespace couplet::fluid::meshio
