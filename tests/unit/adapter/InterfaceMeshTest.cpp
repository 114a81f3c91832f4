// SPDX-License-Identifier: LGPL-3.0-or-later
// InterfaceMesh on a real couplet::Participant: on a 3D coupling mesh every item is a vertex;
// on a 2D one items with the same (x, y) (front and back points, nodes through the depth)
// are one vertex. The vertices are registered before initialize(), so that part needs no
// peer. Writing (Sum, Mean) and reading (Copy, Split) go through a coupling of two
// participants in two threads over loopback (serial-explicit, nearest-neighbour mapping
// between coincident vertices, so what one side writes the other reads exactly).
#include "AdapterTestSupport.hpp"

#include "adapter/InterfaceMesh.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <exception>
#include <thread>

namespace couplet::adapter {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using test::adapterErrorOf;
using test::TempDir;
using Items = std::vector<Eigen::Vector3d>;

/// Fluid provides Fluid-Mesh (writes Force, reads Displacement, maps both ways onto
/// Solid-Mesh by nearest neighbour); Solid provides Solid-Mesh; both meshes have
/// @p dimensions; two windows of 1 s, serial-explicit.
std::string couplingXml(int dimensions, const std::string &exchangeDirectory)
{
  const std::string d = std::to_string(dimensions);
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<precice-configuration>
  <data:vector name="Force" />
  <data:vector name="Displacement" />
  <mesh name="Fluid-Mesh" dimensions=")" + d + R"(">
    <use-data name="Force" />
    <use-data name="Displacement" />
  </mesh>
  <mesh name="Solid-Mesh" dimensions=")" + d + R"(">
    <use-data name="Force" />
    <use-data name="Displacement" />
  </mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh" />
    <receive-mesh name="Solid-Mesh" from="Solid" />
    <write-data name="Force" mesh="Fluid-Mesh" />
    <read-data name="Displacement" mesh="Fluid-Mesh" />
    <mapping:nearest-neighbor direction="write" from="Fluid-Mesh" to="Solid-Mesh" constraint="conservative" />
    <mapping:nearest-neighbor direction="read" from="Solid-Mesh" to="Fluid-Mesh" constraint="consistent" />
  </participant>
  <participant name="Solid">
    <provide-mesh name="Solid-Mesh" />
    <read-data name="Force" mesh="Solid-Mesh" />
    <write-data name="Displacement" mesh="Solid-Mesh" />
  </participant>
  <m2n:sockets acceptor="Fluid" connector="Solid" exchange-directory=")" +
         exchangeDirectory + R"(" timeout="10" />
  <coupling-scheme:serial-explicit>
    <participants first="Fluid" second="Solid" />
    <max-time-windows value="2" />
    <time-window-size value="1.0" />
    <exchange data="Force" mesh="Solid-Mesh" from="Fluid" to="Solid" />
    <exchange data="Displacement" mesh="Solid-Mesh" from="Solid" to="Fluid" />
  </coupling-scheme:serial-explicit>
</precice-configuration>
)";
}

InterfaceConfig interfaceOn(const std::string &mesh)
{
  InterfaceConfig c;
  c.mesh = mesh;
  c.patch = "flap";
  c.location = Location::Points;
  c.where = "adapter.yml:7";
  return c;
}

class InterfaceMeshTest : public ::testing::Test {
protected:
  std::string config(int dimensions) const
  {
    return dir.write("couplet-config-" + std::to_string(dimensions) + "d.xml",
                     couplingXml(dimensions, dir.path().string()));
  }

  TempDir dir;
};

// A one-cell-thick patch: (0,0) and (1,0) at the front and back (and (1,0) once more within
// round-off of the patch size), (2,1) once, and (0,1e-6), close to (0,0) but not round-off.
const Items fluidPoints{{0, 0, 0},   {1, 0, 0},   {0, 0, 0.1},   {1, 0, 0.1},
                        {2, 1, 0.05}, {1, 1e-12, 0.2}, {0, 1e-6, 0}};

TEST_F(InterfaceMeshTest, ThreeDimensionsKeepEveryItem)
{
  Participant fluid("Fluid", config(3), 0, 1);
  const InterfaceMesh mesh(fluid, interfaceOn("Fluid-Mesh"), fluidPoints);
  EXPECT_EQ(mesh.dimensions(), 3);
  EXPECT_EQ(mesh.itemCount(), fluidPoints.size());
  EXPECT_EQ(mesh.vertexCount(), fluidPoints.size());
  EXPECT_EQ(fluid.getMeshVertexSize("Fluid-Mesh"), int(fluidPoints.size()));
  for (std::size_t i = 0; i < fluidPoints.size(); ++i)
    EXPECT_EQ(mesh.groupSize(i), 1) << "item " << i;
  EXPECT_EQ(mesh.config().mesh, "Fluid-Mesh");
}

TEST_F(InterfaceMeshTest, TwoDimensionsMergeItemsThatDifferOnlyInZ)
{
  Participant fluid("Fluid", config(2), 0, 1);
  const InterfaceMesh mesh(fluid, interfaceOn("Fluid-Mesh"), fluidPoints);
  EXPECT_EQ(mesh.dimensions(), 2);
  EXPECT_EQ(mesh.itemCount(), fluidPoints.size());
  EXPECT_EQ(mesh.vertexCount(), 4u); // (0,0), (1,0), (2,1), (0,1e-6)
  EXPECT_EQ(fluid.getMeshVertexSize("Fluid-Mesh"), 4);
  const std::vector<int> groups{2, 3, 2, 3, 1, 3, 1};
  for (std::size_t i = 0; i < fluidPoints.size(); ++i)
    EXPECT_EQ(mesh.groupSize(i), groups[i]) << "item " << i;
}

TEST_F(InterfaceMeshTest, TwoDimensionsKeepDistinctPoints)
{
  Participant fluid("Fluid", config(2), 0, 1);
  const Items line{{0, 0, 0.5}, {0.25, 0, 0.5}, {0.5, 0, 0.5}, {0.5, 0.25, 0.5}};
  const InterfaceMesh mesh(fluid, interfaceOn("Fluid-Mesh"), line);
  EXPECT_EQ(mesh.vertexCount(), 4u);
  for (std::size_t i = 0; i < line.size(); ++i)
    EXPECT_EQ(mesh.groupSize(i), 1);
}

TEST_F(InterfaceMeshTest, NoItems)
{
  Participant fluid("Fluid", config(2), 0, 1);
  EXPECT_EQ(adapterErrorOf([&] { InterfaceMesh(fluid, interfaceOn("Fluid-Mesh"), {}); }),
            "adapter.yml:7: interface 'Fluid-Mesh' on 'flap' has no points");
  InterfaceConfig faces = interfaceOn("Fluid-Mesh");
  faces.location = Location::FaceCentres;
  EXPECT_EQ(adapterErrorOf([&] { InterfaceMesh(fluid, faces, {}); }),
            "adapter.yml:7: interface 'Fluid-Mesh' on 'flap' has no faces");
  EXPECT_EQ(fluid.getMeshVertexSize("Fluid-Mesh"), 0);
}

TEST_F(InterfaceMeshTest, MeshTheParticipantDoesNotHave)
{
  Participant solid("Solid", config(2), 0, 1);
  const std::string e = adapterErrorOf([&] { InterfaceMesh(solid, interfaceOn("Fluid-Mesh"), fluidPoints); });
  EXPECT_THAT(e, StartsWith("adapter.yml:7: mesh 'Fluid-Mesh': "));
  EXPECT_THAT(e, HasSubstr("participant 'Solid' has no mesh 'Fluid-Mesh'"));
  EXPECT_THAT(e, HasSubstr("Solid-Mesh")); // its meshes, or the did-you-mean
}

TEST_F(InterfaceMeshTest, MeshTheParticipantReceives)
{
  Participant fluid("Fluid", config(2), 0, 1);
  const std::string e = adapterErrorOf([&] { InterfaceMesh(fluid, interfaceOn("Solid-Mesh"), fluidPoints); });
  EXPECT_THAT(e, StartsWith("adapter.yml:7: mesh 'Solid-Mesh': "));
  EXPECT_THAT(e, HasSubstr("<provide-mesh name=\"Solid-Mesh\"/>"));
}

/// What each side read in a coupling of Fluid and Solid on @p dimensions-D meshes: the
/// fluid writes @p force on @p fluidItems (Sum) and reads Displacement (Copy); the solid
/// reads Force on @p solidItems (Split) and writes @p displacement (Mean).
struct Exchange {
  Items solidForce, fluidDisplacement;
};

Exchange couple(const std::string &config, const Items &fluidItems, const Items &force, const Items &solidItems,
                const Items &displacement)
{
  Exchange result;
  std::exception_ptr solidError;
  std::thread solidThread([&] {
    try {
      Participant solid("Solid", config, 0, 1);
      const InterfaceMesh mesh(solid, interfaceOn("Solid-Mesh"), solidItems);
      solid.initialize();
      // The second participant of a serial scheme has the first's data of the window.
      while (solid.isCouplingOngoing()) {
        const double dt = solid.getMaxTimeStepSize();
        result.solidForce = mesh.read(solid, "Force", dt, InterfaceMesh::Spread::Split);
        mesh.write(solid, "Displacement", displacement, InterfaceMesh::Combine::Mean);
        solid.advance(dt);
      }
      solid.finalize();
    } catch (...) {
      solidError = std::current_exception();
    }
  });
  try {
    Participant fluid("Fluid", config, 0, 1);
    const InterfaceMesh mesh(fluid, interfaceOn("Fluid-Mesh"), fluidItems);
    fluid.initialize();
    for (int window = 0; fluid.isCouplingOngoing(); ++window) {
      // From window 2 on, the solid's data of the window before (at its end: relative time 0).
      if (window > 0)
        result.fluidDisplacement = mesh.read(fluid, "Displacement", 0.0, InterfaceMesh::Spread::Copy);
      mesh.write(fluid, "Force", force, InterfaceMesh::Combine::Sum);
      fluid.advance(fluid.getMaxTimeStepSize());
    }
    fluid.finalize();
  } catch (...) {
    solidThread.join();
    throw;
  }
  solidThread.join();
  if (solidError)
    std::rethrow_exception(solidError);
  return result;
}

void expectValues(const Items &actual, const Items &expected, const char *what)
{
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LT((actual[i] - expected[i]).norm(), 1e-12)
        << what << " of item " << i << ": " << actual[i].transpose() << " instead of " << expected[i].transpose();
}

TEST_F(InterfaceMeshTest, TwoDimensionsWriteCombinesAndReadSpreads)
{
  // Force per fluid item (z ignored on a 2D mesh); the solid's nodes through the depth.
  Items force;
  for (std::size_t i = 0; i < fluidPoints.size(); ++i)
    force.emplace_back(double(i + 1), 10.0 * double(i + 1), 99.0);
  const Items solidNodes{{0, 0, -0.5}, {0, 0, 0.5}, {1, 0, -0.5}, {1, 0, 0.5}, {2, 1, 0}, {0, 1e-6, 0}};
  const Items displacement{{1, 2, 7}, {3, 4, 9}, {5, 6, 0}, {7, 8, 0}, {9, 10, 0}, {11, 12, 0}};
  const Exchange e = couple(config(2), fluidPoints, force, solidNodes, displacement);
  // Sum per (x, y): (0,0) items 0, 2; (1,0) items 1, 3, 5; (2,1) item 4; (0,1e-6) item 6;
  // split equally between the solid's nodes of each (x, y), z = 0.
  expectValues(e.solidForce, {{2, 20, 0}, {2, 20, 0}, {6, 60, 0}, {6, 60, 0}, {5, 50, 0}, {7, 70, 0}},
               "solid force");
  // Mean per (x, y) of the solid's nodes, the whole value to every fluid item of it.
  expectValues(e.fluidDisplacement, {{2, 3, 0}, {6, 7, 0}, {2, 3, 0}, {6, 7, 0}, {9, 10, 0}, {6, 7, 0}, {11, 12, 0}},
               "fluid displacement");
}

TEST_F(InterfaceMeshTest, ThreeDimensionsWriteAndReadEachItem)
{
  const Items points{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
  const Items force{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  const Items displacement{{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}, {0.7, 0.8, 0.9}};
  const Exchange e = couple(config(3), points, force, points, displacement);
  expectValues(e.solidForce, force, "solid force");
  expectValues(e.fluidDisplacement, displacement, "fluid displacement");
}

} // namespace
} // namespace couplet::adapter
