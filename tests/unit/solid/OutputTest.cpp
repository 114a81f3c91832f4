// SPDX-License-Identifier: LGPL-3.0-or-later
// The output module: Fortran number formats and JOB.dat against text printed by ccx 2.20,
// CSV, PVD and VTU files read back, and OutputManager's choice of what to write when
// (FREQUENCY=, last increment, carried-over requests, *FREQUENCY modes, refused V).
#include "StaticTestSupport.hpp"

#include "inp/InpReader.hpp"
#include "model/ModelBuilder.hpp"
#include "output/DatWriter.hpp"
#include "output/FortranFormat.hpp"
#include "output/NodeCsvWriter.hpp"
#include "output/OutputManager.hpp"
#include "output/PvdSeries.hpp"
#include "output/VtuWriter.hpp"
#include "util/SolidError.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace couplet::solid::output {
namespace {

namespace fs = std::filesystem;

/// A fresh directory per test, removed afterwards.
class TempDir {
public:
  TempDir()
  {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    _path = fs::temp_directory_path() /
            ("couplet-output-" + std::string(info->test_suite_name()) + "-" + info->name());
    fs::remove_all(_path);
    fs::create_directories(_path);
  }
  ~TempDir() { fs::remove_all(_path); }
  std::string operator/(const std::string &name) const { return (_path / name).string(); }

private:
  fs::path _path;
};

std::string readFile(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string &text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    out.push_back(line);
  }
  return out;
}

int count(const std::string &text, const std::string &what)
{
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) {
    ++n;
  }
  return n;
}

// 1. Fortran edit descriptors, with strings copied from ccx 2.20 .dat files.
TEST(FortranFormat, MatchesCcx)
{
  EXPECT_EQ(FortranFormat::exponent(1.0, 14, 7), " 0.1000000E+01");
  EXPECT_EQ(FortranFormat::exponent(0.0, 14, 7), " 0.0000000E+00");
  EXPECT_EQ(FortranFormat::exponent(0.02, 14, 7), " 0.2000000E-01");
  EXPECT_EQ(FortranFormat::exponent(2706.808, 15, 7), "  0.2706808E+04");
  EXPECT_EQ(FortranFormat::exponent(-2.5e-3, 15, 7), " -0.2500000E-02");
  EXPECT_EQ(FortranFormat::scaled(-1.919521e-3, 13, 6), "-1.919521E-03");
  EXPECT_EQ(FortranFormat::scaled(9.86624e-18, 13, 6), " 9.866240E-18");
  EXPECT_EQ(FortranFormat::scaled(0.0, 13, 6), " 0.000000E+00");
  EXPECT_EQ(FortranFormat::scaled(-40907.58, 13, 6), "-4.090758E+04");
  // Rounding carries into the exponent.
  EXPECT_EQ(FortranFormat::scaled(9.9999996, 13, 6), " 1.000000E+01");
  EXPECT_EQ(FortranFormat::exponent(0.99999999, 14, 7), " 0.1000000E+01");
  // Three-digit exponents drop the E, as gfortran does.
  EXPECT_EQ(FortranFormat::scaled(1.0e-100, 13, 6), " 1.000000-100");
  EXPECT_EQ(FortranFormat::exponent(1.5e200, 14, 7), " 0.1500000+201");
}

model::Model build(const std::string &steps)
{
  const testing::BoxMesh mesh(model::ElementType::C3D8, {1, 1, 2}, {1.0, 1.0, 2.0});
  std::ostringstream s;
  s << "*HEADING\noutput test\n" << mesh.deck() << "*NSET, NSET=TOP\n";
  for (int n : mesh.nodesWhere([](const testing::Lattice &L) { return L[2] == 4; })) {
    s << n << "\n";
  }
  s << "*NSET, NSET=FIX\n";
  for (int n : mesh.nodesWhere([](const testing::Lattice &L) { return L[2] == 0; })) {
    s << n << "\n";
  }
  s << "*MATERIAL, NAME=M\n*ELASTIC\n1000., 0.3\n*DENSITY\n1.\n"
    << "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n*BOUNDARY\nFIX, 1, 3\n"
    << steps;
  return model::ModelBuilder::build(inp::InpReader::readString(s.str(), "job.inp"));
}

/// A nodal vector whose entry for node id n, component c is n + c / 10 (times scale).
Eigen::VectorXd nodal(const model::Model &model, double scale)
{
  Eigen::VectorXd v(3 * static_cast<Eigen::Index>(model.nodes.size()));
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      v(3 * static_cast<Eigen::Index>(i) + c) = scale * (model.nodes[i].id + 0.1 * c);
    }
  }
  return v;
}

// 2. JOB.dat: a node block exactly as ccx prints it (cantilever.dat of ccx 2.20).
TEST(DatWriter, NodeBlockIsCcxText)
{
  TempDir dir;
  const model::Model model = build("*STEP\n*STATIC\n*END STEP\n");
  const fe::DofMap dofs(model);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.size());
  const int node = model.nodes[1].id;
  u(dofs.dofOfNode(node, 0)) = 9.866240e-18;
  u(dofs.dofOfNode(node, 1)) = -1.919521e-03;
  u(dofs.dofOfNode(node, 2)) = 4.325150e-15;
  {
    DatWriter dat(dir / "job.dat");
    dat.nodeBlock(NodalVariable::U, "TIP", {node}, 1.0, dofs, u);
    dat.nodeBlock(NodalVariable::RF, "TIP", {node, node}, 0.03, dofs, u);
    dat.nodeBlock(NodalVariable::V, "TIP", {node}, 2.0, dofs, u);
  }
  const std::string id = std::string(10 - std::to_string(node).size(), ' ') + std::to_string(node);
  const std::string row = id + "  9.866240E-18 -1.919521E-03  4.325150E-15\n";
  EXPECT_EQ(readFile(dir / "job.dat"),
            "\n displacements (vx,vy,vz) for set TIP and time  0.1000000E+01\n\n" + row +
                "\n forces (fx,fy,fz) for set TIP and time  0.3000000E-01\n\n" + row + row +
                "\n velocities (vx,vy,vz) for set TIP and time  0.2000000E+01\n\n" + row);
}

// The eigenvalue table and mode header of ccx 2.20 (header lines copied from its .dat).
TEST(DatWriter, EigenvalueTableIsCcxText)
{
  TempDir dir;
  {
    DatWriter dat(dir / "job.dat");
    dat.eigenvalues({{1, 2500.0}, {2, -4.0}});
    dat.modeHeader(1);
  }
  EXPECT_EQ(readFile(dir / "job.dat"),
            "\n"
            "     E I G E N V A L U E   O U T P U T\n"
            "\n"
            " MODE NO    EIGENVALUE                       FREQUENCY   \n"
            "                                     REAL PART            IMAGINARY PART\n"
            "                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)\n"
            "\n"
            "      1   0.2500000E+04   0.5000000E+02   0.7957747E+01   0.0000000E+00\n"
            "      2  -0.4000000E+01   0.0000000E+00   0.0000000E+00   0.2000000E+01\n"
            "\n"
            "\n"
            "                    E I G E N V A L U E    N U M B E R     1\n"
            "\n");
}

// 3. CSV rows read back.
TEST(NodeCsvWriter, RowsReadBack)
{
  TempDir dir;
  const model::Model model = build("*STEP\n*STATIC\n*END STEP\n");
  const fe::DofMap dofs(model);
  const std::vector<int> nodes{model.nodes[3].id, model.nodes[0].id};
  EXPECT_EQ(NodeCsvWriter::fileName("run/job", "TOP", NodalVariable::V), "run/job.TOP.v.csv");
  {
    NodeCsvWriter csv(dir / "job.TOP.v.csv", NodalVariable::V);
    csv.write(0.5, nodes, dofs, nodal(model, 1.0));
    csv.write(1.25, nodes, dofs, nodal(model, -2.0));
  }
  const std::vector<std::string> rows = lines(readFile(dir / "job.TOP.v.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "time,node,vx,vy,vz");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    double time, x, y, z;
    int node;
    ASSERT_EQ(std::sscanf(rows[r].c_str(), "%lf,%d,%lf,%lf,%lf", &time, &node, &x, &y, &z), 5)
        << rows[r];
    const double scale = r < 3 ? 1.0 : -2.0;
    EXPECT_EQ(time, r < 3 ? 0.5 : 1.25);
    EXPECT_EQ(node, nodes[(r - 1) % 2]);
    EXPECT_NEAR(x, scale * node, 1e-10);
    EXPECT_NEAR(y, scale * (node + 0.1), 1e-10);
    EXPECT_NEAR(z, scale * (node + 0.2), 1e-10);
  }
}

// 4. The .pvd is a complete collection after every frame, never a half-written one.
TEST(PvdSeries, RewrittenAfterEachFrame)
{
  TempDir dir;
  PvdSeries series(dir / "job.pvd");
  EXPECT_FALSE(fs::exists(dir / "job.pvd"));
  for (int frame = 1; frame <= 3; ++frame) {
    series.add(0.1 * frame, "job.1." + std::to_string(frame) + ".vtu");
    const std::string text = readFile(dir / "job.pvd");
    EXPECT_EQ(count(text, "<DataSet "), frame);
    EXPECT_NE(text.find("file=\"job.1." + std::to_string(frame) + ".vtu\""), std::string::npos);
    EXPECT_EQ(text.substr(text.size() - 11), "</VTKFile>\n");
    EXPECT_FALSE(fs::exists(dir / "job.pvd.tmp"));
  }
  EXPECT_NE(readFile(dir / "job.pvd").find("timestep=\"0.3\""), std::string::npos);
}

// 5. VTU read back in both formats.
std::vector<unsigned char> fromBase64(const std::string &s)
{
  std::vector<unsigned char> out;
  unsigned buffer = 0;
  int bits = 0;
  for (char ch : s) {
    const char *table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char *p = std::strchr(table, ch);
    if (ch == '=' || p == nullptr || ch == '\0') {
      continue;
    }
    buffer = (buffer << 6) | static_cast<unsigned>(p - table);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buffer >> bits) & 0xFF));
    }
  }
  return out;
}

/// The values of DataArray @p name (all its values, as double), from either format.
std::vector<double> dataArray(const std::string &text, const std::string &name, int bytes,
                              bool isInteger)
{
  // The element <DataArray ... Name="name" ...> (no std::regex: GCC 12 warns inside it).
  const std::size_t named = text.find("Name=\"" + name + "\"");
  if (named == std::string::npos) {
    ADD_FAILURE() << "no DataArray " << name;
    return {};
  }
  const std::size_t open = text.rfind("<DataArray", named);
  const std::size_t close = text.find('>', named);
  const std::string tag = text.substr(open, close + 1 - open);
  const bool ascii = tag.find("format=\"ascii\"") != std::string::npos;
  const std::size_t offsetAt = tag.find("offset=\"");
  std::vector<double> values;
  if (ascii) {
    const std::size_t begin = close + 1;
    std::istringstream in(text.substr(begin, text.find("</DataArray>", begin) - begin));
    for (double v; in >> v;) {
      values.push_back(v);
    }
    return values;
  }
  const std::size_t data = text.find('_', text.find("<AppendedData")) + 1;
  EXPECT_NE(offsetAt, std::string::npos) << tag;
  const std::size_t start = data + std::stoul(tag.substr(offsetAt + 8));
  // The block ends where the next one begins: its length is in its own header.
  const std::vector<unsigned char> head = fromBase64(text.substr(start, 8));
  std::uint32_t size = 0;
  std::memcpy(&size, head.data(), 4);
  const std::size_t chars = (4 + size + 2) / 3 * 4;
  const std::vector<unsigned char> block = fromBase64(text.substr(start, chars));
  EXPECT_EQ(block.size(), 4 + size);
  for (std::size_t i = 4; i + bytes <= block.size(); i += static_cast<std::size_t>(bytes)) {
    if (isInteger && bytes == 4) {
      std::int32_t v;
      std::memcpy(&v, &block[i], 4);
      values.push_back(v);
    } else if (isInteger && bytes == 8) {
      std::int64_t v;
      std::memcpy(&v, &block[i], 8);
      values.push_back(static_cast<double>(v));
    } else if (isInteger) {
      values.push_back(block[i]);
    } else {
      double v;
      std::memcpy(&v, &block[i], 8);
      values.push_back(v);
    }
  }
  return values;
}

class VtuWriterTest : public ::testing::TestWithParam<VtuFormat> {};

TEST_P(VtuWriterTest, ArraysReadBack)
{
  TempDir dir;
  const model::Model model = build("*STEP\n*STATIC\n*END STEP\n");
  const Eigen::VectorXd u = nodal(model, 1e-3);
  std::vector<double> s(6 * model.nodes.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i] = std::sin(static_cast<double>(i)) * 1e5;
  }
  VtuWriter(model, GetParam())
      .write(dir / "job.vtu", {{"U", 3, u.data(), {}},
                               {"S", 6, s.data(), {"xx", "yy", "zz", "xy", "yz", "xz"}}});
  const std::string text = readFile(dir / "job.vtu");
  EXPECT_NE(text.find("NumberOfPoints=\"" + std::to_string(model.nodes.size()) + "\""),
            std::string::npos);
  EXPECT_NE(text.find("Name=\"S\" NumberOfComponents=\"6\" ComponentName0=\"xx\" "
                      "ComponentName1=\"yy\" ComponentName2=\"zz\" ComponentName3=\"xy\" "
                      "ComponentName4=\"yz\" ComponentName5=\"xz\""),
            std::string::npos);
  const std::vector<double> U = dataArray(text, "U", 8, false);
  ASSERT_EQ(U.size(), static_cast<std::size_t>(u.size()));
  for (std::size_t i = 0; i < U.size(); ++i) {
    EXPECT_EQ(U[i], u(static_cast<Eigen::Index>(i))); // 17 digits or binary: exact
  }
  EXPECT_EQ(dataArray(text, "S", 8, false), s);
  const std::vector<double> ids = dataArray(text, "node", 4, true);
  ASSERT_EQ(ids.size(), model.nodes.size());
  EXPECT_EQ(ids[5], model.nodes[5].id);
  const std::vector<double> connectivity = dataArray(text, "connectivity", 8, true);
  ASSERT_EQ(connectivity.size(), 16u);
  EXPECT_EQ(connectivity[9], static_cast<double>(model.nodeIndex.at(model.elements[1].nodes[1])));
  EXPECT_EQ(dataArray(text, "offsets", 8, true), (std::vector<double>{8, 16}));
  EXPECT_EQ(dataArray(text, "types", 1, true), (std::vector<double>{12, 12}));
  EXPECT_EQ(text.substr(text.size() - 11), "</VTKFile>\n");
}

INSTANTIATE_TEST_SUITE_P(Formats, VtuWriterTest,
                         ::testing::Values(VtuFormat::Ascii, VtuFormat::AppendedBase64),
                         [](const auto &info) {
                           return info.param == VtuFormat::Ascii ? "Ascii" : "AppendedBase64";
                         });

TEST(VtuWriter, CellTypes)
{
  EXPECT_EQ(VtuWriter::cellType(model::ElementType::C3D4), 10);
  EXPECT_EQ(VtuWriter::cellType(model::ElementType::C3D10), 24);
  EXPECT_EQ(VtuWriter::cellType(model::ElementType::C3D8), 12);
  EXPECT_EQ(VtuWriter::cellType(model::ElementType::C3D8I), 12);
  EXPECT_EQ(VtuWriter::cellType(model::ElementType::C3D20), 25);
  EXPECT_EQ(VtuWriter::cellType(model::ElementType::C3D20R), 25);
}

// 6. OutputManager: what is due when.
TEST(OutputManager, DynamicStepHonoursFrequencyAndTheLastIncrement)
{
  TempDir dir;
  const model::Model model =
      build("*STEP\n*DYNAMIC, DIRECT\n0.1, 0.5\n"
            "*NODE PRINT, NSET=TOP, FREQUENCY=2\nU, V\n*NODE PRINT, NSET=FIX\nRF\n"
            "*NODE FILE, FREQUENCY=3\nU, V\n*EL FILE, FREQUENCY=3\nS\n*END STEP\n");
  std::ostringstream log;
  OutputManager out(model, dir / "job", {VtuFormat::Ascii, &log});
  out.beginStep(0);
  EXPECT_TRUE(out.wants("V"));
  EXPECT_TRUE(out.wants("RF"));
  EXPECT_FALSE(out.wants("E"));
  const Eigen::VectorXd u = nodal(model, 1e-4), v = nodal(model, 1e-2), rf = nodal(model, 1.0);
  for (int increment = 1; increment <= 5; ++increment) {
    out.write({0.1 * increment, increment, &u, &v, &rf}, increment == 5);
  }
  // U and V every 2nd increment and the last: 2, 4, 5; RF every increment.
  const std::vector<std::string> top = lines(readFile(dir / "job.TOP.csv"));
  ASSERT_EQ(top.size(), 1 + 3 * 4u); // header + 3 times x 4 nodes
  EXPECT_EQ(top[1].substr(0, 4), "0.2,");
  EXPECT_EQ(top[5].substr(0, 4), "0.4,");
  EXPECT_EQ(top[9].substr(0, 4), "0.5,");
  EXPECT_EQ(lines(readFile(dir / "job.TOP.v.csv")).size(), 13u);
  EXPECT_EQ(lines(readFile(dir / "job.FIX.rf.csv")).size(), 1 + 5 * 4u);
  const std::string dat = readFile(dir / "job.dat");
  EXPECT_EQ(count(dat, " displacements (vx,vy,vz) for set TOP"), 3);
  EXPECT_EQ(count(dat, " velocities (vx,vy,vz) for set TOP"), 3);
  EXPECT_EQ(count(dat, " forces (fx,fy,fz) for set FIX"), 5);
  // ccx's order within a frame: the requests as given, each variable as listed.
  const std::size_t at = dat.find("time  0.4000000E+00");
  EXPECT_LT(dat.find(" displacements", at - 60), dat.find(" velocities", at - 60));
  EXPECT_LT(dat.find(" velocities", at - 60), dat.find(" forces", at - 60));
  // The VTU: increments 3 and 5, with V and S.
  EXPECT_FALSE(fs::exists(dir / "job.1.2.vtu"));
  const std::string vtu = readFile(dir / "job.1.3.vtu");
  EXPECT_NE(vtu.find("Name=\"V\""), std::string::npos);
  EXPECT_NE(vtu.find("Name=\"S\""), std::string::npos);
  EXPECT_NE(vtu.find("Name=\"Mises\""), std::string::npos);
  EXPECT_EQ(vtu.find("Name=\"E\""), std::string::npos);
  EXPECT_EQ(vtu.find("Name=\"RF\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "job.1.5.vtu"));
  const std::string pvd = readFile(dir / "job.pvd");
  EXPECT_EQ(count(pvd, "<DataSet "), 2);
  EXPECT_NE(pvd.find("timestep=\"0.3\" group=\"\" part=\"0\" file=\"job.1.3.vtu\""),
            std::string::npos);
  EXPECT_NE(log.str().find("  writing " + (dir / "job.TOP.csv") + "\n"), std::string::npos);
  EXPECT_EQ(count(log.str(), "writing " + (dir / "job.pvd")), 1);
}

TEST(OutputManager, RequestsCarryOverAndOneIncrementStepsNameTheirFileAfterTheStep)
{
  TempDir dir;
  const model::Model model = build("*STEP\n*STATIC\n*NODE PRINT, NSET=TOP\nU\n*NODE FILE\nU\n"
                                   "*END STEP\n*STEP\n*STATIC\n*END STEP\n");
  OutputManager out(model, dir / "job");
  const Eigen::VectorXd u = nodal(model, 1e-4);
  for (std::size_t s = 0; s < 2; ++s) {
    out.beginStep(s);
    out.write({1.0 + static_cast<double>(s), 1, &u, nullptr, nullptr}, true);
  }
  EXPECT_EQ(&OutputManager::requests(model, 1), &model.steps[0].outputs);
  EXPECT_TRUE(fs::exists(dir / "job.1.vtu"));
  EXPECT_TRUE(fs::exists(dir / "job.2.vtu"));
  EXPECT_EQ(count(readFile(dir / "job.pvd"), "<DataSet "), 2);
  EXPECT_EQ(lines(readFile(dir / "job.TOP.csv")).size(), 1 + 2 * 4u);
}

TEST(OutputManager, VelocityOutsideDynamicStepsIsRefusedWithFileLine)
{
  const model::Model own = build("*STEP\n*STATIC\n*NODE PRINT, NSET=TOP\nU, V\n*END STEP\n");
  try {
    OutputManager::check(own);
    FAIL() << "expected a SolidError";
  } catch (const SolidError &e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("job.inp:", 0), 0u) << m;
    EXPECT_NE(m.find("*NODE PRINT asks for V (velocities), but step 1 (job.inp:"), std::string::npos) << m;
    EXPECT_NE(m.find("remove V, e.g.\n*NODE PRINT, NSET=TOP\nU"), std::string::npos) << m;
  }
  // Carried over from a *DYNAMIC step into a *STATIC one.
  const model::Model carried = build("*STEP\n*DYNAMIC\n0.1, 0.2\n*NODE FILE\nU, V\n*END STEP\n"
                                     "*STEP\n*STATIC\n*END STEP\n");
  OutputManager out(carried, "unused");
  EXPECT_NO_THROW(out.beginStep(0));
  try {
    out.beginStep(1);
    FAIL() << "expected a SolidError";
  } catch (const SolidError &e) {
    EXPECT_NE(std::string(e.what()).find("carried over from an earlier step"), std::string::npos)
        << e.what();
  }
}

TEST(OutputManager, ModesOfAFrequencyStep)
{
  TempDir dir;
  const model::Model model = build("*STEP\n*FREQUENCY\n2\n*NODE PRINT, NSET=TOP\nU\n"
                                   "*NODE FILE\nU\n*EL FILE\nS, E\n*END STEP\n");
  OutputManager out(model, dir / "job");
  out.beginStep(0);
  const Eigen::VectorXd phi1 = nodal(model, 1e-3), phi2 = nodal(model, -2e-3);
  out.writeModes({{1, 2500.0, &phi1, nullptr}, {2, 1.0e4, &phi2, nullptr}}, 1.0);
  const std::string dat = readFile(dir / "job.dat");
  EXPECT_EQ(dat.find("\n     E I G E N V A L U E   O U T P U T\n"), 0u);
  EXPECT_NE(dat.find("      2   0.1000000E+05   0.1000000E+03   0.1591549E+02   0.0000000E+00\n"),
            std::string::npos);
  EXPECT_LT(dat.find("N U M B E R     1"), dat.find("N U M B E R     2"));
  EXPECT_EQ(count(dat, " displacements (vx,vy,vz) for set TOP and time  0.1000000E+01"), 2);
  EXPECT_EQ(readFile(dir / "job.frequencies.csv"),
            "mode,eigenvalue,frequency_hz\n1,2500,7.95774715459\n2,10000,15.9154943092\n");
  const std::string mode2 = readFile(dir / "job.1.mode2.vtu");
  EXPECT_NE(mode2.find("Name=\"S\""), std::string::npos);
  EXPECT_NE(mode2.find("Name=\"E\""), std::string::npos);
  const std::string pvd = readFile(dir / "job.1.modes.pvd");
  EXPECT_NE(pvd.find("timestep=\"2\" group=\"\" part=\"0\" file=\"job.1.mode2.vtu\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "job.TOP.csv")); // mode shapes are no time series
  EXPECT_THROW(out.write({1.0, 1, &phi1, nullptr, nullptr}, true), std::logic_error);
}

TEST(OutputManager, MisuseIsALogicError)
{
  const model::Model model = build("*STEP\n*STATIC\n*NODE PRINT, NSET=FIX\nRF\n*END STEP\n");
  OutputManager out(model, (fs::temp_directory_path() / "couplet-output-misuse").string());
  const Eigen::VectorXd u = nodal(model, 1.0);
  EXPECT_THROW(out.write({1.0, 1, &u, nullptr, nullptr}, true), std::logic_error);
  out.beginStep(0);
  EXPECT_THROW(out.write({1.0, 1, &u, nullptr, nullptr}, true), std::logic_error); // no RF
  EXPECT_THROW(out.writeModes({}, 1.0), std::logic_error);
  fs::remove((fs::temp_directory_path() / "couplet-output-misuse.dat").string());
  fs::remove((fs::temp_directory_path() / "couplet-output-misuse.FIX.rf.csv").string());
}

TEST(OutputManager, UnwritableDirectoryNamesThePath)
{
  const model::Model model = build("*STEP\n*STATIC\n*NODE PRINT, NSET=TOP\nU\n*END STEP\n");
  OutputManager out(model, "/nonexistent-couplet-dir/job");
  out.beginStep(0);
  const Eigen::VectorXd u = nodal(model, 1.0);
  try {
    out.write({1.0, 1, &u, nullptr, nullptr}, true);
    FAIL() << "expected a SolidError";
  } catch (const SolidError &e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '/nonexistent-couplet-dir/job.TOP.csv'"),
              std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace couplet::solid::output
