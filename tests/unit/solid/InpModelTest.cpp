// SPDX-License-Identifier: LGPL-3.0-or-later
// The .inp reader (module inp) and the model builder (module model): a deck with every
// supported keyword, the reader's syntax rules, and one test per class of error with
// the exact file:line text.
#include "inp/InpReader.hpp"
#include "model/ModelBuilder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace couplet::solid;
using model::Model;
using model::ModelBuilder;

namespace {

/// Writes decks into a fresh temporary folder and reads them.
class InpTest : public ::testing::Test {
protected:
  fs::path dir;

  void SetUp() override
  {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() / ("couplet-inp-" + std::string(info->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string write(const std::string &name, const std::string &text)
  {
    const fs::path path = dir / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }
  Model load(const std::string &text) { return ModelBuilder::fromFile(write("job.inp", text)); }

  /// The message of the SolidError that reading @p text throws, with the folder removed.
  std::string errorOf(const std::string &text, const std::string &name = "job.inp")
  {
    const std::string path = write(name, text);
    try {
      ModelBuilder::fromFile(path);
    } catch (const SolidError &e) {
      std::string message = e.what();
      const std::string prefix = dir.string() + "/";
      for (auto at = message.find(prefix); at != std::string::npos; at = message.find(prefix))
        message.erase(at, prefix.size());
      return message;
    }
    return "no error";
  }
};

// One C3D8 cube (nodes 1-8), lines 1-14; decks below append to it.
const std::string kCube = R"(*HEADING
Cube, one element
*NODE, NSET=NALL
1, 0, 0, 0
2, 1, 0, 0
3, 1, 1, 0
4, 0, 1, 0
5, 0, 0, 1
6, 1, 0, 1
7, 1, 1, 1
8, 0, 1, 1
*ELEMENT, TYPE=C3D8, ELSET=EALL
1, 1, 2, 3, 4, 5, 6, 7, 8
*MATERIAL, NAME=STEEL
)";
const std::string kMaterial = "*ELASTIC\n210000., 0.3\n*DENSITY\n7.8e-9\n*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n";
const std::string kStaticStep = "*STEP\n*STATIC\n*END STEP\n";

} // namespace

TEST_F(InpTest, DeckWithEveryKeywordRoundTrips)
{
  write("mesh/nodes.inp", "** nodes of the top face\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n8, 0, 1, 1\n");
  const Model m = load(R"(** a comment
*HEADING
Cube, with commas, kept as text
*NODE, NSET=NALL
1, 0, 0, 0
2, 1., 0, 0
3, 1, 1, 0
4, 0, 1.0e0, 0
*INCLUDE, INPUT=mesh/nodes.inp
*ELEMENT, TYPE=C3D8I, ELSET=EALL
1, 1, 2, 3, 4, 5, 6, 7, 8
*NSET, NSET=BOTTOM
1, 2, 3, 4
*NSET, NSET=TOP, GENERATE
5, 8
*NSET, NSET=BOTH
BOTTOM, TOP
*ELSET, ELSET=FLAP
EALL
*SURFACE, NAME=WET, TYPE=ELEMENT
FLAP, S2
1, S6
*MATERIAL, NAME=Steel
*ELASTIC, TYPE=ISO
210000., 0.3
*DENSITY
7.8e-9
*SOLID SECTION, ELSET=FLAP, MATERIAL=steel
*BOUNDARY
BOTTOM, 1, 3
*STEP, NLGEOM, INC=50
*STATIC
0.1, 1., 1e-4, 0.5
*CLOAD
TOP, 3, -2.5
*DLOAD
EALL, GRAV, 9.81, 0., 0., -1.
1, P2, 0.1
*NODE FILE, FREQUENCY=2
U, V
*NODE PRINT, NSET=TOP
U
*EL FILE
S, E
*END STEP
*STEP, NLGEOM=NO
*DYNAMIC, DIRECT, ALPHA=-0.1
0.005, 2.
*BOUNDARY
5, 1, , 0.01
*END STEP
*STEP
*FREQUENCY
4
*END STEP
)");
  EXPECT_EQ(m.heading, "Cube, with commas, kept as text");
  ASSERT_EQ(m.nodes.size(), 8u);
  EXPECT_DOUBLE_EQ(m.nodes[m.nodeIndex.at(7)].x[1], 1.0);
  EXPECT_NE(m.nodes[m.nodeIndex.at(7)].where.file.find("nodes.inp"), std::string::npos);
  EXPECT_EQ(m.nodes[m.nodeIndex.at(7)].where.line, 4);
  ASSERT_EQ(m.elements.size(), 1u);
  EXPECT_EQ(m.elements[0].type, model::ElementType::C3D8I);
  EXPECT_EQ(m.elements[0].nodes, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  // The include is textual: its data lines belong to *NODE, NSET=NALL above it.
  EXPECT_EQ(m.nodeSets.at("NALL").nodes, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(m.nodeSets.at("TOP").nodes, (std::vector<int>{5, 6, 7, 8}));
  EXPECT_EQ(m.nodeSets.at("BOTH").nodes.size(), 8u);
  EXPECT_EQ(m.elementSets.at("FLAP").elements, (std::vector<int>{1}));
  EXPECT_EQ(m.surfaces.at("WET").faces, (std::vector<model::ElementFace>{{1, 2}, {1, 6}}));
  const auto &steel = m.materials.at("STEEL");
  EXPECT_DOUBLE_EQ(*steel.youngsModulus, 210000.0);
  EXPECT_DOUBLE_EQ(*steel.poissonRatio, 0.3);
  EXPECT_DOUBLE_EQ(*steel.density, 7.8e-9);
  ASSERT_EQ(m.sections.size(), 1u);
  EXPECT_EQ(m.sections[0].material, "STEEL");
  EXPECT_EQ(m.boundaries.size(), 12u); // 4 nodes x 3 dofs
  EXPECT_EQ(m.boundaries[2].dof, 3);

  ASSERT_EQ(m.steps.size(), 3u);
  const auto &s1 = m.steps[0];
  EXPECT_TRUE(s1.nlgeom);
  EXPECT_EQ(s1.maxIncrements, 50);
  EXPECT_EQ(s1.procedure, model::Procedure::Static);
  EXPECT_DOUBLE_EQ(s1.incrementation.initial, 0.1);
  EXPECT_DOUBLE_EQ(s1.incrementation.minimum, 1e-4);
  EXPECT_DOUBLE_EQ(s1.incrementation.maximum, 0.5);
  EXPECT_FALSE(s1.incrementation.direct);
  ASSERT_EQ(s1.concentratedLoads.size(), 4u);
  EXPECT_DOUBLE_EQ(s1.concentratedLoads[3].value, -2.5);
  ASSERT_EQ(s1.gravityLoads.size(), 1u);
  EXPECT_DOUBLE_EQ(s1.gravityLoads[0].direction[2], -1.0);
  ASSERT_EQ(s1.pressureLoads.size(), 1u);
  EXPECT_EQ(s1.pressureLoads[0].face, 2);
  ASSERT_EQ(s1.outputs.size(), 3u);
  EXPECT_EQ(s1.outputs[0].frequency, 2);
  EXPECT_EQ(s1.outputs[0].variables, (std::vector<std::string>{"U", "V"}));
  EXPECT_EQ(s1.outputs[1].kind, model::OutputRequest::Kind::NodePrint);
  EXPECT_EQ(s1.outputs[1].nodeSet, "TOP");
  EXPECT_EQ(s1.outputs[2].variables, (std::vector<std::string>{"S", "E"}));

  const auto &s2 = m.steps[1];
  EXPECT_FALSE(s2.nlgeom);
  EXPECT_EQ(s2.maxIncrements, 100);
  EXPECT_EQ(s2.procedure, model::Procedure::Dynamic);
  EXPECT_TRUE(s2.incrementation.direct);
  EXPECT_DOUBLE_EQ(s2.alpha, -0.1);
  EXPECT_DOUBLE_EQ(s2.incrementation.initial, 0.005);
  EXPECT_DOUBLE_EQ(s2.incrementation.period, 2.0);
  EXPECT_DOUBLE_EQ(s2.incrementation.minimum, 2e-5); // ccx: min(initial, 1e-5 period)
  EXPECT_DOUBLE_EQ(s2.incrementation.maximum, 1e30);
  ASSERT_EQ(s2.boundaries.size(), 1u);
  EXPECT_DOUBLE_EQ(s2.boundaries[0].value, 0.01);

  EXPECT_EQ(m.steps[2].procedure, model::Procedure::Frequency);
  EXPECT_EQ(m.steps[2].frequency.modes, 4);
}

TEST_F(InpTest, DefaultsOfStaticAndDynamic)
{
  const Model m = load(kCube + kMaterial + "*STEP\n*STATIC\n*END STEP\n*STEP\n*DYNAMIC\n*END STEP\n");
  EXPECT_DOUBLE_EQ(m.steps[0].incrementation.initial, 1.0);
  EXPECT_DOUBLE_EQ(m.steps[0].incrementation.period, 1.0);
  EXPECT_DOUBLE_EQ(m.steps[0].incrementation.minimum, 1e-5);
  EXPECT_DOUBLE_EQ(m.steps[1].alpha, -0.05);
  EXPECT_FALSE(m.steps[1].nlgeom);
}

TEST_F(InpTest, CaseInsensitiveKeywordsParametersAndNames)
{
  const Model m = load("*heading\nx\n*Node, nset=All\n1,0,0,0\n2,1,0,0\n3,0,1,0\n4,0,0,1\n"
                       "*element, type=c3d4, elset=Solid\n1, 1, 2, 3, 4\n*material, name=Al\n"
                       "*elastic, type=iso\n70000, 0.33\n*solid  section, Elset=SOLID, Material=al\n"
                       "*step, nlgeom=yes\n*static, direct\n*node print, nset=all\nu\n*end step\n");
  EXPECT_EQ(m.elements[0].type, model::ElementType::C3D4);
  EXPECT_TRUE(m.steps[0].nlgeom);
  EXPECT_TRUE(m.steps[0].incrementation.direct);
  EXPECT_EQ(m.steps[0].outputs[0].nodeSet, "ALL");
  EXPECT_TRUE(m.materials.count("AL"));
}

TEST_F(InpTest, ReaderJoinsContinuationLinesAndKeepsBlankFields)
{
  const std::string path = write("r.inp", "*NODE,\n  NSET=N1\n1, , 2.5,\n 3.5\n*ELEMENT, TYPE=C3D20\n"
                                          "1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,\n"
                                          "17, 18, 19, 20\n");
  const auto blocks = inp::InpReader::readFile(path);
  ASSERT_EQ(blocks.size(), 2u);
  ASSERT_EQ(blocks[0].parameters.size(), 1u);
  EXPECT_EQ(blocks[0].parameters[0].name, "NSET");
  EXPECT_EQ(blocks[0].parameters[0].value, "N1");
  ASSERT_EQ(blocks[0].records.size(), 1u);
  EXPECT_EQ(blocks[0].records[0].fields, (std::vector<std::string>{"1", "", "2.5", "3.5"}));
  EXPECT_EQ(blocks[0].records[0].where.line, 3);
  ASSERT_EQ(blocks[1].records.size(), 1u);
  EXPECT_EQ(blocks[1].records[0].fields.size(), 21u);
  EXPECT_EQ(blocks[1].where.line, 5);
}

TEST_F(InpTest, C3D20OverTwoLines)
{
  std::string nodes = "*NODE\n";
  for (int i = 1; i <= 20; ++i) nodes += std::to_string(i) + ", " + std::to_string(i) + ", 0, 0\n";
  const Model m = load(nodes + "*ELEMENT, TYPE=C3D20R, ELSET=E\n"
                               "7, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,\n16, 17, 18, 19, 20\n"
                               "*MATERIAL, NAME=M\n*ELASTIC\n1., 0.\n*SOLID SECTION, ELSET=E, MATERIAL=M\n");
  ASSERT_EQ(m.elements.size(), 1u);
  EXPECT_EQ(m.elements[0].id, 7);
  EXPECT_EQ(m.elements[0].nodes.size(), 20u);
  EXPECT_EQ(m.elements[0].nodes.back(), 20);
}

TEST_F(InpTest, GenerateWithIncrement)
{
  std::string nodes = "*NODE\n";
  for (int i = 1; i <= 9; ++i) nodes += std::to_string(i) + ", 0, 0, 0\n";
  const Model m = load(nodes + "*NSET, NSET=ODD, GENERATE\n1, 9, 2\n*NSET, NSET=MIX\nODD, 2\n");
  EXPECT_EQ(m.nodeSets.at("ODD").nodes, (std::vector<int>{1, 3, 5, 7, 9}));
  EXPECT_EQ(m.nodeSets.at("MIX").nodes, (std::vector<int>{1, 3, 5, 7, 9, 2}));
}

// ---- errors: each names file:line and the keyword ----

TEST_F(InpTest, UnsupportedKeywordListsTheSupportedOnes)
{
  const std::string e = errorOf(kCube + "*CONTACT PAIR, INTERACTION=SI\nS1, S2\n");
  EXPECT_EQ(e.rfind("job.inp:15: *CONTACT PAIR is not supported; supported keywords: *HEADING, *NODE,", 0), 0u)
      << e;
}

TEST_F(InpTest, MisspeltKeywordSuggestsTheRightOne)
{
  const std::string e = errorOf(kCube + "*ELASTC\n1., 0.3\n");
  EXPECT_EQ(e.rfind("job.inp:15: *ELASTC is not supported; did you mean *ELASTIC?", 0), 0u) << e;
}

TEST_F(InpTest, UnsupportedElementType)
{
  EXPECT_EQ(errorOf("*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=S8R\n1, 1\n"),
            "job.inp:3: *ELEMENT: TYPE=S8R is not supported; use C3D8, C3D8I, C3D20, C3D20R, C3D4 or C3D10");
}

TEST_F(InpTest, MisspeltParameterSuggestsTheRightOne)
{
  EXPECT_EQ(errorOf("*NODE, NSTE=A\n1, 0, 0, 0\n"),
            "job.inp:1: *NODE: parameter NSTE is not supported; did you mean NSET?; supported parameters: NSET");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP, PERTURBATION\n*FREQUENCY\n3\n*END STEP\n"),
            "job.inp:20: *STEP: parameter PERTURBATION is not supported; supported parameters: NLGEOM, INC");
}

TEST_F(InpTest, UnsupportedValues)
{
  EXPECT_EQ(errorOf(kCube + "*ELASTIC, TYPE=ORTHO\n1, 2\n"),
            "job.inp:15: *ELASTIC: TYPE=ORTHO is not supported; use ISO");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*DYNAMIC, ALPHA=-0.5\n*END STEP\n"),
            "job.inp:21: *DYNAMIC: ALPHA=-0.5 is outside [-1/3, 0]; e.g. ALPHA=-0.05");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*STATIC\n*DLOAD\nEALL, CENTRIF, 1., 0, 0, 0, 1, 0, 0\n*END STEP\n"),
            "job.inp:23: *DLOAD: load type 'CENTRIF' is not supported; use GRAV or P1..P6 (face pressure)");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*BOUNDARY\nNALL, ENCASTRE\n"),
            "job.inp:21: *BOUNDARY: 'ENCASTRE' is not supported; give the degrees of freedom as numbers 1..3, "
            "e.g. FIX, 1, 3");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*BOUNDARY\nNALL, 4, 6\n"),
            "job.inp:21: *BOUNDARY: degree of freedom 4 is not supported; solid elements have dofs 1..3 (x, y, z)");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*STATIC\n*NODE FILE\nU, PE\n*END STEP\n"),
            "job.inp:23: *NODE FILE: output variable PE is not supported; use U, V or RF");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*STATIC\n*EL FILE\nS, ENER\n*END STEP\n"),
            "job.inp:23: *EL FILE: output variable ENER is not supported; use S or E");
  EXPECT_EQ(errorOf(kCube + "*ELASTIC\n210000., 0.3, 293.\n"),
            "job.inp:16: *ELASTIC: a temperature (field 3) is not supported; give E, nu only");
}

TEST_F(InpTest, ElementWithUndefinedNode)
{
  EXPECT_EQ(errorOf("*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n*ELEMENT, TYPE=C3D4, ELSET=E\n1, 1, 2, 3, 9\n"),
            "job.inp:6: *ELEMENT: element 1 refers to node 9, which no *NODE defines");
}

TEST_F(InpTest, WrongNumberOfNodes)
{
  EXPECT_EQ(errorOf("*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D10\n1, 1, 2, 3, 4\n"),
            "job.inp:4: *ELEMENT: a C3D10 element needs its id and 10 node ids; found 5 values (end a line with "
            "a comma to continue on the next line)");
}

TEST_F(InpTest, UndefinedSetNames)
{
  EXPECT_EQ(errorOf(kCube + kMaterial + "*BOUNDARY\nNAL, 1, 3\n"),
            "job.inp:21: *BOUNDARY: node set NAL is not defined; did you mean NALL?; define it above with "
            "*NSET, NSET=NAL");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*STATIC\n*DLOAD\nFLAP, P1, 1.\n*END STEP\n"),
            "job.inp:23: *DLOAD: element set FLAP is not defined; define it above with *ELSET, ELSET=FLAP");
  EXPECT_EQ(errorOf(kCube + "*ELASTIC\n1., 0.3\n*SOLID SECTION, ELSET=EAL, MATERIAL=STEEL\n"),
            "job.inp:17: *SOLID SECTION: element set EAL is not defined; define it with *ELSET or ELSET= on "
            "*ELEMENT");
}

TEST_F(InpTest, SectionMaterialErrors)
{
  EXPECT_EQ(errorOf(kCube + "*ELASTIC\n1., 0.3\n*SOLID SECTION, ELSET=EALL\n"),
            "job.inp:17: *SOLID SECTION needs MATERIAL=<material name>; write *SOLID SECTION, MATERIAL=...");
  EXPECT_EQ(errorOf(kCube + "*ELASTIC\n1., 0.3\n*SOLID SECTION, ELSET=EALL, MATERIAL=STEL\n"),
            "job.inp:17: *SOLID SECTION: material STEL is not defined; did you mean STEEL?; define it with "
            "*MATERIAL, NAME=STEL");
  EXPECT_EQ(errorOf(kCube + "*ELASTIC\n1., 0.3\n"),
            "job.inp:13: *ELEMENT: element 1 has no material; add it to an element set with a *SOLID SECTION, "
            "ELSET=..., MATERIAL=...");
  EXPECT_EQ(errorOf(kCube + "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n"),
            "job.inp:14: *MATERIAL, NAME=STEEL has no *ELASTIC; add *ELASTIC with E, nu below it");
  EXPECT_EQ(errorOf(kCube + "*ELASTIC\n1., 0.3\n*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n"
                            "*STEP\n*FREQUENCY\n2\n*END STEP\n"),
            "job.inp:14: *MATERIAL, NAME=STEEL has no *DENSITY, which the step at job.inp:18 needs (mass); add "
            "*DENSITY with rho below it");
}

TEST_F(InpTest, NonNumericFields)
{
  EXPECT_EQ(errorOf("*NODE\n1, 0, abc, 0\n"), "job.inp:2: *NODE: y (field 3) is 'abc', not a number");
  EXPECT_EQ(errorOf("*NODE\n1.5, 0, 0, 0\n"), "job.inp:2: *NODE: node id (field 1) is '1.5', not an integer");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP, INC=many\n*STATIC\n*END STEP\n"),
            "job.inp:20: *STEP: INC=many is not an integer; write e.g. INC=10");
}

TEST_F(InpTest, StepStructure)
{
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*STATIC\n"),
            "job.inp:20: *STEP has no *END STEP; add *END STEP after the step's keywords");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STATIC\n"),
            "job.inp:20: *STATIC is only allowed inside a step; put it between *STEP and *END STEP");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*END STEP\n"),
            "job.inp:20: *STEP has no procedure; add *STATIC, *DYNAMIC or *FREQUENCY inside it");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*STATIC\n*NODE\n9, 0, 0, 0\n*END STEP\n"),
            "job.inp:22: *NODE belongs to the model definition, not inside the *STEP at job.inp:20; move it "
            "above the *STEP or close the step with *END STEP");
  EXPECT_EQ(errorOf(kCube + kMaterial + kStaticStep + "*END STEP\n"),
            "job.inp:23: *END STEP is only allowed inside a step; put it between *STEP and *END STEP");
}

TEST_F(InpTest, SurfaceFaceOutOfRange)
{
  EXPECT_EQ(errorOf("*NODE\n1,0,0,0\n2,1,0,0\n3,0,1,0\n4,0,0,1\n*ELEMENT, TYPE=C3D4, ELSET=E\n1,1,2,3,4\n"
                    "*SURFACE, NAME=S\n1, S5\n"),
            "job.inp:9: *SURFACE, NAME=S: element 1 is a C3D4 with faces 1..4; face 5 does not exist");
}

TEST_F(InpTest, IncludeErrors)
{
  EXPECT_EQ(errorOf("*HEADING\nx\n*INCLUDE, INPUT=missing.inp\n"),
            "job.inp:3: *INCLUDE: cannot open input file 'missing.inp'; the path is relative to the including "
            "file");
  write("a.inp", "*INCLUDE, INPUT=b.inp\n");
  write("b.inp", "** b includes a\n*INCLUDE, INPUT=a.inp\n");
  const std::string e = errorOf("*INCLUDE, INPUT=a.inp\n");
  EXPECT_EQ(e, "*INCLUDE cycle: job.inp -> a.inp -> b.inp -> a.inp; remove one of the *INCLUDE lines");
  EXPECT_EQ(errorOf("1, 2, 3\n"), "job.inp:1: data line before the first keyword; start the deck with e.g. *HEADING");
}

TEST_F(InpTest, DuplicateIdsAreErrors)
{
  EXPECT_EQ(errorOf("*NODE\n1, 0, 0, 0\n1, 1, 0, 0\n"),
            "job.inp:3: *NODE: node 1 is already defined at job.inp:2; node ids must be unique");
}

TEST_F(InpTest, ExtraFieldsAreNotIgnored)
{
  EXPECT_EQ(errorOf("*NODE\n1, 0, 0, 0, 7\n"),
            "job.inp:2: *NODE: field 5 ('7') is not supported; this line takes at most 4 fields");
  EXPECT_EQ(errorOf(kCube + kMaterial + "*STEP\n*STATIC\n*END STEP\nstray\n"),
            "job.inp:23: *END STEP takes no data lines; this line must start with '*' or '**'");
}

TEST_F(InpTest, InitialVelocitiesExpandSetsNodeByNode)
{
  const Model m = load(kCube + kMaterial + "*NSET, NSET=TOP\n5, 6, 7, 8\n*INITIAL CONDITIONS, TYPE=VELOCITY\n"
                                           "TOP, 2, 0.5\n1, 1, -1.5e-1\n" + kStaticStep);
  ASSERT_EQ(m.initialVelocities.size(), 5U);
  EXPECT_EQ(m.initialVelocities[0].node, 5);
  EXPECT_EQ(m.initialVelocities[3].node, 8);
  EXPECT_EQ(m.initialVelocities[3].dof, 2);
  EXPECT_DOUBLE_EQ(m.initialVelocities[3].value, 0.5);
  EXPECT_EQ(m.initialVelocities[4].node, 1);
  EXPECT_EQ(m.initialVelocities[4].dof, 1);
  EXPECT_DOUBLE_EQ(m.initialVelocities[4].value, -0.15);
  EXPECT_EQ(m.initialVelocities[4].where.line, 24);
}

TEST_F(InpTest, InitialConditionErrors)
{
  const std::string ic = "*INITIAL CONDITIONS, TYPE=VELOCITY\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"*INITIAL CONDITIONS, TYPE=DISPLACEMENT\n1, 1, 0.1\n",
       "job.inp:20: *INITIAL CONDITIONS: TYPE=DISPLACEMENT is not supported; use VELOCITY"},
      {"*INITIAL CONDITIONS\n1, 1, 0.1\n",
       "job.inp:20: *INITIAL CONDITIONS needs TYPE=<VELOCITY: nodal velocities at the start of a *DYNAMIC step>; "
       "write *INITIAL CONDITIONS, TYPE=..."},
      {ic, "job.inp:20: *INITIAL CONDITIONS needs data lines below it: node or node set, dof, velocity, e.g. TIP, 2, "
           "0.5"},
      {ic + "1, 2\n",
       "job.inp:21: *INITIAL CONDITIONS: the velocity (field 3) is missing; write node or node set, dof, velocity"},
      {ic + "1, 4, 1.\n",
       "job.inp:21: *INITIAL CONDITIONS: degree of freedom 4 is not supported; solid elements have dofs 1..3 (x, y, z)"},
      {ic + "1, 1, 1., 2.\n",
       "job.inp:21: *INITIAL CONDITIONS: field 4 ('2.') is not supported; this line takes at most 3 fields"},
      {ic + "9, 1, 1.\n" + kStaticStep, "job.inp:21: *INITIAL CONDITIONS: node 9 is not defined"},
      {"*STEP\n*STATIC\n" + ic + "1, 1, 1.\n*END STEP\n", "job.inp:22: *INITIAL CONDITIONS belongs to the model "
                                                          "definition"},
  };
  for (const auto &[deck, expected] : cases) {
    const std::string error = errorOf(kCube + kMaterial + deck);
    EXPECT_EQ(error.substr(0, expected.size()), expected) << error;
  }
}
