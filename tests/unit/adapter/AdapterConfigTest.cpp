// SPDX-License-Identifier: LGPL-3.0-or-later
// readAdapterConfig: Couplet's layout and the preCICE CalculiX adapter's give the same
// AdapterConfig; the coupling configuration is found relative to the adapter file or taken
// from --config; data kinds from the data names, vertex locations from the location words or
// from nodes-mesh / faces-mesh; and every error names the file and line and says the fix.
#include "AdapterTestSupport.hpp"

#include "adapter/AdapterConfig.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace couplet::adapter {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using test::adapterErrorOf;
using test::TempDir;

class AdapterConfigTest : public ::testing::Test {
protected:
  /// Reads @p yaml as DIR/case/adapter.yml.
  AdapterConfig read(const std::string &yaml, const std::optional<std::string> &couplingConfig = {}) const
  {
    return readAdapterConfig(dir.write("case/adapter.yml", yaml), couplingConfig);
  }
  /// The message of reading @p yaml as DIR/case/adapter.yml, which must fail.
  std::string errorOf(const std::string &yaml) const
  {
    return adapterErrorOf([&] { read(yaml); });
  }
  /// "DIR/case/adapter.yml:LINE: ", how the messages start.
  std::string at(int line) const { return dir / "case/adapter.yml" + ":" + std::to_string(line) + ": "; }

  TempDir dir;
};

/// Couplet's layout with one interface entry (@p entry, indented as a list item).
std::string coupletLayout(const std::string &entry)
{
  return "participant: Fluid\n"
         "coupling-config: ../couplet-config.xml\n"
         "interfaces:\n" +
         entry;
}

void expectSameInterface(const InterfaceConfig &a, const InterfaceConfig &b)
{
  EXPECT_EQ(a.mesh, b.mesh);
  EXPECT_EQ(a.patch, b.patch);
  EXPECT_EQ(a.location, b.location);
  ASSERT_EQ(a.read.size(), b.read.size());
  for (std::size_t i = 0; i < a.read.size(); ++i) {
    EXPECT_EQ(a.read[i].name, b.read[i].name);
    EXPECT_EQ(a.read[i].kind, b.read[i].kind);
  }
  ASSERT_EQ(a.write.size(), b.write.size());
  for (std::size_t i = 0; i < a.write.size(); ++i) {
    EXPECT_EQ(a.write[i].name, b.write[i].name);
    EXPECT_EQ(a.write[i].kind, b.write[i].kind);
  }
}

TEST_F(AdapterConfigTest, BothLayoutsReadAlike)
{
  const std::string couplet = dir.write("solid/couplet.yml", R"(participant: Solid
coupling-config: ../couplet-config.xml
interfaces:
  - mesh: Solid-Mesh
    patch: surface
    location: nodes
    read-data: [Force]
    write-data: [Displacement]
  - mesh: Solid-Faces
    patch: wet
    location: face-centres
    write-data: DisplacementDelta
)");
  const std::string calculix = dir.write("solid/calculix.yml", R"(participants:
  Solid:
    interfaces:
      - nodes-mesh: Solid-Mesh
        patch: surface
        read-data: [Force]
        write-data: [Displacement]
      - faces-mesh: Solid-Faces
        patch: wet
        write-data: DisplacementDelta
precice-config-file: ../couplet-config.xml
)");
  const AdapterConfig a = readAdapterConfig(couplet);
  const AdapterConfig b = readAdapterConfig(calculix);
  EXPECT_EQ(a.file, couplet);
  EXPECT_EQ(b.file, calculix);
  for (const AdapterConfig *c : {&a, &b}) {
    EXPECT_EQ(c->participant, "Solid");
    EXPECT_EQ(c->couplingConfig, dir / "couplet-config.xml");
    ASSERT_EQ(c->interfaces.size(), 2u);
    const InterfaceConfig &nodes = c->interfaces[0];
    EXPECT_EQ(nodes.mesh, "Solid-Mesh");
    EXPECT_EQ(nodes.patch, "surface");
    EXPECT_EQ(nodes.location, Location::Points);
    ASSERT_EQ(nodes.read.size(), 1u);
    EXPECT_EQ(nodes.read[0].name, "Force");
    EXPECT_EQ(nodes.read[0].kind, DataKind::Force);
    ASSERT_EQ(nodes.write.size(), 1u);
    EXPECT_EQ(nodes.write[0].kind, DataKind::Displacement);
    const InterfaceConfig &faces = c->interfaces[1];
    EXPECT_EQ(faces.location, Location::FaceCentres);
    EXPECT_TRUE(faces.read.empty());
    ASSERT_EQ(faces.write.size(), 1u); // a single name instead of a list
    EXPECT_EQ(faces.write[0].kind, DataKind::DisplacementDelta);
  }
  for (std::size_t i = 0; i < 2; ++i)
    expectSameInterface(a.interfaces[i], b.interfaces[i]);
  // Where each entry starts, for the solvers' messages.
  EXPECT_EQ(a.interfaces[0].where, couplet + ":4");
  EXPECT_EQ(a.interfaces[1].where, couplet + ":9");
  EXPECT_EQ(b.interfaces[0].where, calculix + ":4");
  EXPECT_EQ(b.interfaces[1].where, calculix + ":8");
}

TEST_F(AdapterConfigTest, ParticipantPicksOneOfSeveral)
{
  const AdapterConfig c = read(R"(participant: Solid
participants:
  Fluid:
    interfaces: [{faces-mesh: Fluid-Mesh, patch: flap, write-data: [Force]}]
  Solid:
    interfaces: [{nodes-mesh: Solid-Mesh, patch: surface, read-data: [Force]}]
precice-config-file: ../couplet-config.xml
)");
  EXPECT_EQ(c.participant, "Solid");
  ASSERT_EQ(c.interfaces.size(), 1u);
  EXPECT_EQ(c.interfaces[0].mesh, "Solid-Mesh");
}

TEST_F(AdapterConfigTest, CouplingConfigRelativeToTheAdapterFileAbsoluteKept)
{
  const std::string entry = "  - {mesh: M, patch: p, location: points, read-data: [Displacement]}\n";
  EXPECT_EQ(read(coupletLayout(entry)).couplingConfig, dir / "couplet-config.xml");
  const std::string same = "participant: Fluid\ncoupling-config: couplet-config.xml\ninterfaces:\n" + entry;
  EXPECT_EQ(read(same).couplingConfig, dir / "case/couplet-config.xml");
  const std::string absolute = "participant: Fluid\ncoupling-config: /srv/cases/c.xml\ninterfaces:\n" + entry;
  EXPECT_EQ(read(absolute).couplingConfig, "/srv/cases/c.xml");
}

TEST_F(AdapterConfigTest, CommandLineConfigReplacesTheFilesAsGiven)
{
  const std::string entry = "  - {mesh: M, patch: p, location: points, read-data: [Displacement]}\n";
  // Taken as given (relative to where the solver runs, as paths on a command line are).
  EXPECT_EQ(read(coupletLayout(entry), std::string("other/c.xml")).couplingConfig, "other/c.xml");
  EXPECT_EQ(read(coupletLayout(entry), std::string("/abs/c.xml")).couplingConfig, "/abs/c.xml");
  // With --config the file need not name one.
  EXPECT_EQ(read("participant: Fluid\ninterfaces:\n" + entry, std::string("c.xml")).couplingConfig, "c.xml");
}

void expectKinds(const std::vector<DataConfig> &data, const std::vector<std::pair<std::string, DataKind>> &expected)
{
  ASSERT_EQ(data.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(data[i].name, expected[i].first);
    EXPECT_EQ(data[i].kind, expected[i].second) << expected[i].first;
  }
}

TEST_F(AdapterConfigTest, DataKindsFromTheNames)
{
  const AdapterConfig c = read(coupletLayout(R"(  - mesh: M
    patch: p
    location: points
    read-data: [Force, Force0, Stress, Displacement, DisplacementDelta-Flap, Displacement-Flap, DisplacementDelta]
    write-data: [Forces0, Displacements0, DisplacementDeltas0]
)"));
  expectKinds(c.interfaces.at(0).read, {{"Force", DataKind::Force},
                                        {"Force0", DataKind::Force},
                                        {"Stress", DataKind::Stress},
                                        {"Displacement", DataKind::Displacement},
                                        {"DisplacementDelta-Flap", DataKind::DisplacementDelta},
                                        {"Displacement-Flap", DataKind::Displacement},
                                        {"DisplacementDelta", DataKind::DisplacementDelta}});
  // The preCICE CalculiX adapter's names.
  expectKinds(c.interfaces.at(0).write, {{"Forces0", DataKind::Force},
                                         {"Displacements0", DataKind::Displacement},
                                         {"DisplacementDeltas0", DataKind::DisplacementDelta}});
  EXPECT_STREQ(kindName(DataKind::DisplacementDelta), "DisplacementDelta");
  EXPECT_STREQ(kindName(DataKind::Stress), "Stress");
}

TEST_F(AdapterConfigTest, UnknownDataNameIsAnErrorNamingIt)
{
  const std::string e = errorOf(coupletLayout(R"(  - mesh: M
    patch: p
    location: points
    read-data:
      - Displacement
      - Pressure
)"));
  EXPECT_THAT(e, StartsWith(at(9) + "data 'Pressure'"));
  EXPECT_THAT(e, HasSubstr("Force, Stress, Displacement and DisplacementDelta"));
  EXPECT_THAT(e, HasSubstr("e.g. `Force` or `Displacement-Flap`"));
}

TEST_F(AdapterConfigTest, LocationWords)
{
  const std::vector<std::pair<std::string, Location>> words{
      {"face-centres", Location::FaceCentres}, {"face-centers", Location::FaceCentres},
      {"faceCenters", Location::FaceCentres},  {"points", Location::Points},
      {"nodes", Location::Points},             {"faceNodes", Location::Points}};
  for (const auto &[word, location] : words) {
    const AdapterConfig c =
        read(coupletLayout("  - {mesh: M, patch: p, location: " + word + ", write-data: [Force]}\n"));
    EXPECT_EQ(c.interfaces.at(0).location, location) << word;
  }
  EXPECT_STREQ(locationName(Location::FaceCentres), "face-centres");
  EXPECT_STREQ(locationName(Location::Points), "points");
}

TEST_F(AdapterConfigTest, NodesMeshAndFacesMeshSayTheLocation)
{
  const AdapterConfig c = read(coupletLayout("  - {nodes-mesh: N, patch: p, read-data: [Force]}\n"
                                             "  - {faces-mesh: F, patch: p, write-data: [Force]}\n"));
  ASSERT_EQ(c.interfaces.size(), 2u);
  EXPECT_EQ(c.interfaces[0].mesh, "N");
  EXPECT_EQ(c.interfaces[0].location, Location::Points);
  EXPECT_EQ(c.interfaces[1].mesh, "F");
  EXPECT_EQ(c.interfaces[1].location, Location::FaceCentres);
}

TEST_F(AdapterConfigTest, MissingLocationSaysWhichToAdd)
{
  const std::string e = errorOf(coupletLayout("  - mesh: M\n    patch: p\n    write-data: [Force]\n"));
  EXPECT_THAT(e, StartsWith(at(4) + "the interface has no 'location'"));
  EXPECT_THAT(e, HasSubstr("add `location: face-centres`"));
  EXPECT_THAT(e, HasSubstr("`location: points`"));
}

TEST_F(AdapterConfigTest, UnknownLocationSuggestsTheClosest)
{
  const std::string e = errorOf(coupletLayout("  - mesh: M\n    patch: p\n    location: face-centre\n"
                                              "    write-data: [Force]\n"));
  EXPECT_THAT(e, StartsWith(at(6) + "location 'face-centre' is not one of face-centres, face-centers, faceCenters, "
                                    "points, nodes, faceNodes"));
  EXPECT_THAT(e, HasSubstr("did you mean 'face-centres'?"));
}

TEST_F(AdapterConfigTest, LocationWithNodesMeshIsRefused)
{
  const std::string e = errorOf(coupletLayout("  - nodes-mesh: M\n    patch: p\n    location: points\n"
                                              "    read-data: [Force]\n"));
  EXPECT_THAT(e, StartsWith(at(6) + "'location' goes with `mesh:`"));
}

TEST_F(AdapterConfigTest, UnknownKeySuggestsTheClosest)
{
  const std::string e = errorOf(coupletLayout("  - mesh: M\n    patch: p\n    location: points\n"
                                              "    raed-data: [Displacement]\n"));
  EXPECT_THAT(e, StartsWith(at(7) + "unknown key 'raed-data' in an interface; did you mean 'read-data'? The keys "
                                    "are: mesh, nodes-mesh, faces-mesh, patch, location, read-data, write-data"));
}

TEST_F(AdapterConfigTest, UnknownTopLevelKeySuggestsTheClosest)
{
  const std::string e = errorOf("participant: Fluid\ncoupling-config: c.xml\ninterface:\n"
                                "  - {mesh: M, patch: p, location: points, read-data: [Displacement]}\n");
  EXPECT_THAT(e, StartsWith(at(3) + "unknown key 'interface' in the adapter file; did you mean 'interfaces'?"));
}

TEST_F(AdapterConfigTest, UnknownKeyUnderAParticipant)
{
  const std::string e = errorOf("participants:\n  Solid:\n    interface: []\nprecice-config-file: c.xml\n");
  EXPECT_THAT(e, StartsWith(at(3) + "unknown key 'interface' in participant 'Solid'; did you mean 'interfaces'?"));
}

TEST_F(AdapterConfigTest, NoInterfaces)
{
  const std::string missing = errorOf("participant: Fluid\ncoupling-config: c.xml\n");
  EXPECT_THAT(missing, StartsWith(at(1) + "participant 'Fluid' needs a list of interfaces, e.g.\n  interfaces:\n"
                                          "    - mesh: Fluid-Mesh"));
  const std::string empty = errorOf("participant: Fluid\ncoupling-config: c.xml\ninterfaces: []\n");
  EXPECT_THAT(empty, StartsWith(at(3) + "participant 'Fluid' needs a list of interfaces"));
  const std::string calculix = errorOf("participants:\n  Solid: {}\nprecice-config-file: c.xml\n");
  EXPECT_THAT(calculix, HasSubstr("participant 'Solid' needs a list of interfaces"));
}

TEST_F(AdapterConfigTest, InterfaceWithoutData)
{
  const std::string e = errorOf(coupletLayout("  - mesh: M\n    patch: p\n    location: points\n"
                                              "    read-data: []\n"));
  EXPECT_THAT(e, StartsWith(at(4) + "interface 'M' reads and writes nothing; add `read-data: [...]` or "
                                    "`write-data: [...]`"));
}

TEST_F(AdapterConfigTest, TwoMeshesInOneInterface)
{
  const std::string e = errorOf(coupletLayout("  - nodes-mesh: N\n    faces-mesh: F\n    patch: p\n"
                                              "    read-data: [Force]\n"));
  EXPECT_THAT(e, StartsWith(at(4) + "an interface names exactly one coupling mesh: `mesh: NAME` with `location:`, "
                                    "or `nodes-mesh: NAME`"));
  const std::string none = errorOf(coupletLayout("  - patch: p\n    read-data: [Force]\n"));
  EXPECT_THAT(none, StartsWith(at(4) + "an interface names exactly one coupling mesh"));
}

TEST_F(AdapterConfigTest, TwoInterfacesOnOneMesh)
{
  const std::string e = errorOf(coupletLayout("  - {mesh: M, patch: p, location: points, read-data: [Force]}\n"
                                              "  - {mesh: M, patch: q, location: points, write-data: [Force]}\n"));
  EXPECT_THAT(e, StartsWith(at(5) + "mesh 'M' is named by two interfaces; give each interface its own coupling "
                                    "mesh"));
}

TEST_F(AdapterConfigTest, SeveralParticipantsNeedParticipant)
{
  const std::string e = errorOf(R"(participants:
  Fluid:
    interfaces: [{faces-mesh: F, patch: flap, write-data: [Force]}]
  Solid:
    interfaces: [{nodes-mesh: S, patch: surface, read-data: [Force]}]
precice-config-file: c.xml
)");
  EXPECT_THAT(e, StartsWith(at(2) + "'participants' lists Fluid, Solid; say which one this solver is with "
                                    "`participant: Fluid`"));
}

TEST_F(AdapterConfigTest, ParticipantNotListed)
{
  const std::string e = errorOf(R"(participants:
  Solid:
    interfaces: [{nodes-mesh: S, patch: surface, read-data: [Force]}]
participant: Solld
precice-config-file: c.xml
)");
  EXPECT_THAT(e, StartsWith(at(4) + "participant 'Solld' is not under 'participants'; did you mean 'Solid'?"));
}

TEST_F(AdapterConfigTest, InterfacesInBothPlaces)
{
  const std::string e = errorOf("participants:\n  Solid:\n    interfaces: []\ninterfaces: []\n"
                                "precice-config-file: c.xml\n");
  EXPECT_THAT(e, StartsWith(at(4) + "'interfaces' goes either at the top (with `participant:`) or under "
                                    "`participants: NAME:`, not both"));
}

TEST_F(AdapterConfigTest, MissingParticipant)
{
  const std::string e = errorOf("coupling-config: c.xml\ninterfaces:\n"
                                "  - {mesh: M, patch: p, location: points, read-data: [Force]}\n");
  EXPECT_THAT(e, StartsWith(at(1) + "'participant' of the adapter file must be a name, e.g. `participant: Fluid`"));
}

TEST_F(AdapterConfigTest, MissingPatch)
{
  const std::string e = errorOf(coupletLayout("  - {mesh: M, location: points, read-data: [Force]}\n"));
  EXPECT_THAT(e, StartsWith(at(4) + "'patch' of the interface must be a name, e.g. `patch: flap`"));
}

TEST_F(AdapterConfigTest, MissingCouplingConfig)
{
  const std::string e = errorOf("participant: Fluid\ninterfaces:\n"
                                "  - {mesh: M, patch: p, location: points, read-data: [Force]}\n");
  EXPECT_THAT(e, StartsWith(at(1) + "the adapter file names no coupling configuration; add `coupling-config: "
                                    "../couplet-config.xml`"));
}

TEST_F(AdapterConfigTest, CouplingConfigGivenTwice)
{
  const std::string e = errorOf("participant: Fluid\ncoupling-config: a.xml\nprecice-config-file: b.xml\n"
                                "interfaces:\n  - {mesh: M, patch: p, location: points, read-data: [Force]}\n");
  EXPECT_THAT(e, StartsWith(at(3) + "give the coupling configuration once: coupling-config or precice-config-file"));
}

TEST_F(AdapterConfigTest, NotAMap)
{
  for (const std::string text : {"- participant: Fluid\n", "just words\n", "", "# only a comment\n"}) {
    const std::string e = errorOf(text);
    EXPECT_THAT(e, StartsWith(dir / "case/adapter.yml" + ": an adapter file is a map with participant, "
                                                         "coupling-config and interfaces"))
        << "input: " << text;
    EXPECT_THAT(e, HasSubstr("docs/adapter-guide.md"));
  }
}

TEST_F(AdapterConfigTest, YamlSyntaxErrorWithItsLine)
{
  const std::string e = errorOf("participant: Fluid\ncoupling-config: c.xml\ninterfaces:\n"
                                "  - {mesh: M, patch: p, location: points, read-data: [Force}\n");
  EXPECT_THAT(e, StartsWith(at(4) + "not valid YAML: "));
  const std::string tab = errorOf("participant: Fluid\n\tcoupling-config: c.xml\n");
  EXPECT_THAT(tab, StartsWith(at(2) + "not valid YAML: "));
}

TEST_F(AdapterConfigTest, MissingFile)
{
  const std::string e = adapterErrorOf([&] { readAdapterConfig(dir / "nowhere/adapter.yml"); });
  EXPECT_EQ(e, "cannot open the adapter file '" + dir / "nowhere/adapter.yml" + "': check the path after --adapter");
}

TEST_F(AdapterConfigTest, DataListThatIsAMap)
{
  const std::string e = errorOf(coupletLayout("  - mesh: M\n    patch: p\n    location: points\n"
                                              "    read-data: {Force: 1}\n"));
  EXPECT_THAT(e, StartsWith(at(7) + "'read-data' must be a data name or a list of them, e.g. `read-data: [Force]`"));
}

} // namespace
} // namespace couplet::adapter
