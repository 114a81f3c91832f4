// SPDX-License-Identifier: LGPL-3.0-or-later
// Restart files of a couplet-solid job (*RESTART, WRITE; SolidJob's restart): a job killed
// mid-step and restarted from its last restart file ends in the same state, bit for bit,
// and with the same output files as the job that ran through; restart files of another
// mesh, cut short or of another format are refused, as are a restart at the end of the
// last step and bad *RESTART lines.
#include "StaticTestSupport.hpp"

#include "inp/InpReader.hpp"
#include "job/SolidJob.hpp"
#include "job/SolidMain.hpp"
#include "model/ModelBuilder.hpp"
#include "util/SolidError.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace couplet::solid::job {
namespace {

namespace fs = std::filesystem;
using model::ElementType;
using testing::BoxMesh;
using testing::Lattice;

/// A fresh directory per test (and name), removed afterwards.
class TempDir {
public:
  explicit TempDir(const std::string &name)
  {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    _path = fs::temp_directory_path() / ("couplet-restart-" + std::string(info->name()) + "-" + name);
    fs::remove_all(_path);
    fs::create_directories(_path);
  }
  ~TempDir() { fs::remove_all(_path); }
  fs::path operator/(const std::string &name) const { return _path / name; }
  const fs::path &path() const { return _path; }

private:
  fs::path _path;
};

std::string readFile(const fs::path &path)
{
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path &path, const std::string &text)
{
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<double> values(const Eigen::VectorXd &v) { return std::vector<double>(v.data(), v.data() + v.size()); }

/// A 4 x 1 x 1 C3D8 cantilever [0, 2] x [0, 0.4] x [0, 0.4], clamped at x = 0 (ROOT),
/// loaded at x = 2 (TIP), NLGEOM: a *STATIC step (2 increments), a *DYNAMIC step with
/// automatic incrementation (the increment grows), prints every increment (U, V at TIP)
/// and every 2nd (RF at ROOT, the VTU frames) and *RESTART, WRITE, FREQUENCY=3, then a
/// *DYNAMIC, DIRECT step that releases the load.
struct Cantilever {
  BoxMesh mesh{ElementType::C3D8, {4, 1, 1}, {2.0, 0.4, 0.4}};

  std::string deck(const std::string &restartLine = "*RESTART, WRITE, FREQUENCY=3\n") const
  {
    std::ostringstream s;
    s.precision(17);
    s << "*HEADING\nrestart\n" << mesh.deck()
      << "*MATERIAL, NAME=M\n*ELASTIC\n2000., 0.3\n*DENSITY\n5.\n"
         "*SOLID SECTION, ELSET=EALL, MATERIAL=M\n*NSET, NSET=ROOT\n";
    for (int n : mesh.nodesWhere([](const Lattice &L) { return L[0] == 0; }))
      s << n << ",\n";
    s << "*NSET, NSET=TIP\n";
    const int tip = 2 * mesh.cells()[0];
    for (int n : mesh.nodesWhere([&](const Lattice &L) { return L[0] == tip; }))
      s << n << ",\n";
    s << "*BOUNDARY\nROOT, 1, 3\n"
         "*STEP, NLGEOM\n*STATIC\n0.5, 1.0\n*CLOAD\nTIP, 2, -0.5\n"
         "*NODE PRINT, NSET=TIP\nU\n*NODE FILE\nU\n*END STEP\n"
         "*STEP, NLGEOM\n*DYNAMIC, ALPHA=-0.1\n0.01, 0.12, 1e-5, 0.05\n*CLOAD\nTIP, 2, -2.0\n"
         "*NODE PRINT, NSET=TIP\nU, V\n*NODE PRINT, NSET=ROOT, FREQUENCY=2\nRF\n*NODE FILE, FREQUENCY=2\nU, V\n"
      << restartLine
      << "*END STEP\n"
         "*STEP, NLGEOM\n*DYNAMIC, DIRECT, ALPHA=-0.1\n0.01, 0.03\n*CLOAD\nTIP, 2, 0.\n*END STEP\n";
    return s.str();
  }
};

/// Thrown by KillSwitch: the job "is killed" where its log first shows a text.
struct Killed {};

/// A log that throws Killed once @p trigger appears in it, so that a job stops at that
/// point of its run as a killed process would (after what it wrote before).
class KillSwitch : public std::streambuf {
public:
  explicit KillSwitch(std::string trigger) : _trigger(std::move(trigger)) {}
  const std::string &text() const { return _text; }

protected:
  int overflow(int c) override
  {
    if (c == traits_type::eof())
      return traits_type::not_eof(c);
    _text += static_cast<char>(c);
    if (!_fired && _text.size() >= _trigger.size() &&
        _text.compare(_text.size() - _trigger.size(), _trigger.size(), _trigger) == 0) {
      _fired = true;
      throw Killed{};
    }
    return c;
  }

private:
  std::string _trigger;
  std::string _text;
  bool _fired = false;
};

/// Runs the job of @p deck in @p dir, killed where the log shows @p trigger; returns the log.
std::string runKilled(const fs::path &deck, const std::string &trigger)
{
  KillSwitch buffer(trigger);
  std::ostream log(&buffer);
  log.exceptions(std::ios::badbit);
  bool killed = false;
  try {
    SolidJob job(deck.string(), log);
    job.run();
  } catch (const Killed &) {
    killed = true;
  }
  EXPECT_TRUE(killed) << "the log never showed '" << trigger << "':\n" << buffer.text();
  return buffer.text();
}

/// The names of the files in @p dir.
std::vector<std::string> fileNames(const fs::path &dir)
{
  std::vector<std::string> names;
  for (const auto &entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The uninterrupted job of @p deck and one killed where the log shows @p trigger, then
/// restarted: the restart line, the final states and every file must agree.
void expectRestartMatches(const std::string &deck, const std::string &trigger, const std::string &restartLine,
                          std::size_t firstStep)
{
  TempDir through("through");
  writeFile(through / "job.inp", deck);
  std::ostringstream throughLog;
  SolidJob reference((through / "job.inp").string(), throughLog);
  reference.run();

  TempDir killed("killed");
  writeFile(killed / "job.inp", deck);
  runKilled(killed / "job.inp", trigger);
  ASSERT_TRUE(fs::exists(killed / "job.restart"));
  EXPECT_FALSE(fs::exists(killed / "job.restart.tmp"));

  std::ostringstream log;
  SolidJob restarted((killed / "job.inp").string(), log, std::string());
  EXPECT_NE(log.str().find("  restart from " + (killed / "job.restart").string() + " at t = "), std::string::npos)
      << log.str();
  EXPECT_NE(log.str().find(restartLine), std::string::npos) << log.str();
  EXPECT_EQ(restarted.firstStep(), firstStep);
  restarted.run();
  if (firstStep == 1) { // the restarted run writes restart files in step 2 again
    EXPECT_NE(log.str().find("restart file: " + (killed / "job.restart").string() + " (t = "), std::string::npos)
        << log.str();
  }

  EXPECT_EQ(values(restarted.state().displacement), values(reference.state().displacement));
  EXPECT_EQ(values(restarted.state().velocity), values(reference.state().velocity));
  EXPECT_EQ(values(restarted.state().acceleration), values(reference.state().acceleration));
  EXPECT_EQ(restarted.state().totalTime, reference.state().totalTime);
  EXPECT_EQ(restarted.state().increment, reference.state().increment);
  // Every file: JOB.dat, the CSV files, JOB.pvd, the VTU frames, the last restart file.
  const std::vector<std::string> names = fileNames(through.path());
  EXPECT_EQ(fileNames(killed.path()), names);
  EXPECT_GE(names.size(), 4U);
  for (const std::string &name : names) {
    if (name == "job.restart")
      EXPECT_TRUE(readFile(killed / name) == readFile(through / name)) << name; // binary
    else
      EXPECT_EQ(readFile(killed / name), readFile(through / name)) << name;
  }
}

TEST(Restart, KilledMidStepContinuesBitForBit)
{
  // Killed in increment 5 of the dynamic step (dt 0.01, 0.01, then growing), after the
  // restart file of increment 3 and the outputs of increment 4 (RF, VTU frame) were
  // written, which the restart drops and writes again.
  expectRestartMatches(Cantilever().deck(), "  increment 5:", "(step 2, increment 3)", 1);
}

TEST(Restart, KilledInAStaticStepContinuesTheRampBitForBit)
{
  // Step 2 ramps a prescribed tip displacement from where step 1 left it: the restart
  // needs the displacement at the start of the step.
  const Cantilever beam;
  std::string deck = beam.deck("");
  const std::size_t second = deck.find("*STEP, NLGEOM\n*DYNAMIC, ALPHA=-0.1");
  ASSERT_NE(second, std::string::npos);
  deck = deck.substr(0, second) +
         "*STEP, NLGEOM\n*STATIC\n0.25, 1.0\n*BOUNDARY\nTIP, 2, 2, -0.9\n*NODE PRINT, NSET=TIP\nU\n"
         "*NODE PRINT, NSET=ROOT\nRF\n*NODE FILE\nU, RF\n*RESTART, WRITE, FREQUENCY=2\n*END STEP\n";
  expectRestartMatches(deck, "  increment 3:", "(step 2, increment 2)", 1);
}

TEST(Restart, FileAtTheEndOfAStepContinuesWithTheNext)
{
  // Killed as step 3 starts: the last restart file is that of step 2's last increment.
  expectRestartMatches(Cantilever().deck(), "step 3 (", "(step 2, increment ", 2);
}

TEST(Restart, TheStandaloneCommandLineTakesRestart)
{
  std::vector<std::string> args{"job", "--restart", "other.restart"};
  EXPECT_EQ(takeRestartOption(args), std::optional<std::string>("other.restart"));
  EXPECT_EQ(args, std::vector<std::string>{"job"});
  args = {"job.inp", "--restart", "--adapter", "a.yml"};
  EXPECT_EQ(takeRestartOption(args), std::optional<std::string>(""));
  EXPECT_EQ(args, (std::vector<std::string>{"job.inp", "--adapter", "a.yml"}));
  args = {"job.inp"};
  EXPECT_EQ(takeRestartOption(args), std::nullopt);
  args = {"job.inp", "--restart", "--restart"};
  EXPECT_THROW(takeRestartOption(args), SolidError);
}

/// The message of the SolidError that constructing a restarted job of @p deck throws.
std::string restartError(const fs::path &deck, const std::string &file = "")
{
  std::ostringstream log;
  try {
    SolidJob job(deck.string(), log, file);
  } catch (const SolidError &e) {
    return e.what();
  }
  return "no error";
}

/// A job run through (restart files at the end of step 2), in @p dir.
void runThrough(const TempDir &dir, const std::string &deck)
{
  writeFile(dir / "job.inp", deck);
  std::ostringstream log;
  SolidJob((dir / "job.inp").string(), log).run();
}

TEST(Restart, RefusesTheFileOfAnotherMesh)
{
  const Cantilever beam;
  TempDir dir("dir");
  runThrough(dir, beam.deck());
  // The same deck with one node moved: same counts, another hash.
  std::string moved = beam.deck();
  const std::size_t at = moved.find("\n3, 0.5, 0, 0\n");
  ASSERT_NE(at, std::string::npos);
  moved.replace(at, 14, "\n3, 0.51, 0, 0\n");
  writeFile(dir / "moved.inp", moved);
  const std::string file = (dir / "job.restart").string();
  EXPECT_EQ(restartError(dir / "moved.inp", file),
            file + ": the restart file belongs to another model (20 nodes, 60 dofs, 4 elements, other node "
                   "coordinates or element connectivity; the deck has 20 nodes, 60 dofs, 4 elements): restart "
                   "with the deck (and mesh) the run was started with");
  // Another mesh altogether.
  const Cantilever longer{BoxMesh{ElementType::C3D8, {5, 1, 1}, {2.5, 0.4, 0.4}}};
  writeFile(dir / "longer.inp", longer.deck());
  EXPECT_NE(restartError(dir / "longer.inp", file).find("belongs to another model (20 nodes, 60 dofs, 4 elements; "
                                                        "the deck has 24 nodes, 72 dofs, 5 elements)"),
            std::string::npos);
}

TEST(Restart, RefusesTruncatedOrForeignFiles)
{
  const Cantilever beam;
  TempDir dir("dir");
  runThrough(dir, beam.deck());
  const fs::path file = dir / "job.restart";
  const std::string whole = readFile(file);
  ASSERT_GT(whole.size(), 100U);
  const std::string prefix = file.string() + ": not a restart file of this couplet-solid: ";

  writeFile(file, whole.substr(0, whole.size() / 2));
  EXPECT_EQ(restartError(dir / "job.inp").rfind(prefix + "the file ends early", 0), 0U)
      << restartError(dir / "job.inp");
  writeFile(file, whole.substr(0, whole.size() - 3));
  EXPECT_EQ(restartError(dir / "job.inp").rfind(prefix + "it does not end with CPLSREND (cut short?)", 0), 0U)
      << restartError(dir / "job.inp");
  writeFile(file, "CPLFST01" + whole.substr(8));
  EXPECT_EQ(restartError(dir / "job.inp").rfind(prefix + "it does not start with CPLSRS01", 0), 0U)
      << restartError(dir / "job.inp");
  writeFile(file, whole + "x");
  EXPECT_EQ(restartError(dir / "job.inp").rfind(prefix + "bytes after CPLSREND", 0), 0U);
  fs::remove(file);
  EXPECT_EQ(restartError(dir / "job.inp"),
            "cannot read the restart file '" + file.string() +
                "': check the path (couplet-solid writes <job>.restart next to the deck when a step has *RESTART, "
                "WRITE)");
}

TEST(Restart, RefusesARestartAtTheEndOfTheLastStep)
{
  const Cantilever beam;
  TempDir dir("dir");
  // *RESTART in the last step: its file is at the end of the job.
  std::string deck = beam.deck("");
  deck.insert(deck.rfind("*END STEP"), "*RESTART, WRITE, FREQUENCY=2\n");
  runThrough(dir, deck);
  EXPECT_EQ(restartError(dir / "job.inp"),
            (dir / "job.restart").string() +
                ": the restart file is at t = 1.15, the end of step 3, the last step of " + (dir / "job").string() +
                ".inp: nothing is left to run; add a *STEP after it to go on from there");
}

TEST(Restart, RefusesAStepChangedSinceTheFileWasWritten)
{
  const Cantilever beam;
  TempDir dir("dir");
  runThrough(dir, beam.deck());
  std::string deck = beam.deck();
  deck.replace(deck.rfind("*STEP, NLGEOM\n*DYNAMIC, DIRECT, ALPHA=-0.1"), 13, "*STEP");
  writeFile(dir / "job.inp", deck);
  // The file is at the end of step 2; step 3 has lost NLGEOM, but NLGEOM carries over: fine.
  EXPECT_EQ(restartError(dir / "job.inp"), "no error");
  deck = beam.deck();
  deck.replace(deck.find("*DYNAMIC, ALPHA=-0.1"), 20, "*DYNAMIC, ALPHA=-0.2");
  writeFile(dir / "job.inp", deck);
  const std::string message = restartError(dir / "job.inp");
  EXPECT_NE(message.find(": step 2 is a *DYNAMIC NLGEOM ALPHA=-0.2 step, but the restart file "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(" was written in it as a *DYNAMIC NLGEOM ALPHA=-0.1 step: restart with "
                         "the deck the run was started with"),
            std::string::npos)
      << message;
}

/// The error of building @p deck.
std::string deckError(const std::string &deck)
{
  try {
    model::ModelBuilder::build(inp::InpReader::readString(deck, "job.inp"));
  } catch (const SolidError &e) {
    return e.what();
  }
  return "no error";
}

TEST(Restart, RestartKeywordErrors)
{
  const Cantilever beam;
  const std::string good = beam.deck("*RESTART, WRITE, FREQUENCY=3\n");
  const std::size_t line = static_cast<std::size_t>(std::count(good.begin(), good.begin() + good.find("*RESTART"), '\n')) + 1;
  const std::string at = "job.inp:" + std::to_string(line) + ": ";
  EXPECT_EQ(deckError(beam.deck("*RESTART, WRITE, FREQUENCY=0\n")),
            at + "*RESTART: FREQUENCY=0 must be at least 1 (a restart file every N increments), e.g. FREQUENCY=10");
  EXPECT_EQ(deckError(beam.deck("*RESTART, WRITE, FREQUENCY=-2\n")),
            at + "*RESTART: FREQUENCY=-2 must be at least 1 (a restart file every N increments), e.g. FREQUENCY=10");
  EXPECT_EQ(deckError(beam.deck("*RESTART, WRITE, FREQUENCY=often\n")),
            at + "*RESTART: FREQUENCY=often is not an integer; write e.g. FREQUENCY=10");
  EXPECT_EQ(deckError(beam.deck("*RESTART, WRITE, FREQUENCE=3\n")),
            at + "*RESTART: parameter FREQUENCE is not supported; did you mean FREQUENCY?; supported parameters: "
                 "WRITE, READ, FREQUENCY");
  EXPECT_EQ(deckError(beam.deck("*RESTART, WRITE, FREQUENCY\n")),
            at + "*RESTART: FREQUENCY needs a value; write FREQUENCY=...");
  EXPECT_EQ(deckError(beam.deck("*RESTART, FREQUENCY=3\n")),
            at + "*RESTART needs WRITE; write *RESTART, WRITE, FREQUENCY=1 inside a *STATIC or *DYNAMIC step");
  EXPECT_EQ(deckError(beam.deck("*RESTART, WRITE\n*RESTART, WRITE, FREQUENCY=2\n")).rfind("job.inp:", 0), 0U);
  EXPECT_NE(deckError(beam.deck("*RESTART, WRITE\n*RESTART, WRITE, FREQUENCY=2\n"))
                .find("already has one at job.inp:" + std::to_string(line) + "; keep one *RESTART, WRITE per step"),
            std::string::npos);
  EXPECT_EQ(deckError(beam.deck("*RESTART, WRITE\nSTEP\n")),
            "job.inp:" + std::to_string(line + 1) +
                ": *RESTART takes no data lines; this line must start with '*' or '**'");
  // Outside a step, READ, in a *FREQUENCY step.
  std::string outside = beam.deck("");
  outside.insert(outside.find("*STEP"), "*RESTART, WRITE\n");
  EXPECT_NE(deckError(outside).find(": *RESTART, WRITE is only allowed inside a step; put it between *STEP and "
                                    "*END STEP of the *STATIC or *DYNAMIC step whose increments it saves"),
            std::string::npos)
      << deckError(outside);
  std::string read = beam.deck("");
  read.insert(read.find("*STEP"), "*RESTART, READ\n");
  EXPECT_NE(deckError(read).find(": *RESTART, READ is not supported in the deck; remove this line and continue a "
                                 "run on the command line: couplet-solid JOB --restart [FILE]"),
            std::string::npos)
      << deckError(read);
  std::string modes = beam.deck("");
  modes += "*STEP\n*FREQUENCY\n3\n*RESTART, WRITE\n*END STEP\n";
  EXPECT_NE(deckError(modes).find("*RESTART, WRITE is in a *FREQUENCY step (job.inp:"), std::string::npos)
      << deckError(modes);
  EXPECT_EQ(deckError(good), "no error");
}

TEST(Restart, StartAtCountsTheTimeFromTheStartAndChangesNothingElse)
{
  // The structure started at rest at t = 1.5 (a coupled run whose flow was computed alone
  // up to 1.5 s): the same increments and states as from t = 0, the times shifted.
  const Cantilever beam;
  TempDir zero("zero"), later("later");
  writeFile(zero / "job.inp", beam.deck(""));
  writeFile(later / "job.inp", beam.deck(""));
  std::ostringstream zeroLog, laterLog;
  SolidJob fromZero((zero / "job.inp").string(), zeroLog);
  fromZero.run();
  SolidJob fromLater((later / "job.inp").string(), laterLog);
  EXPECT_FALSE(fromLater.startTime().has_value());
  fromLater.startAt(1.5);
  EXPECT_EQ(fromLater.startTime(), std::optional<double>(1.5));
  EXPECT_FALSE(fromLater.restartTime().has_value());
  fromLater.run();
  EXPECT_NE(laterLog.str().find("  starting at t = 1.5 from the initial conditions"), std::string::npos)
      << laterLog.str();
  EXPECT_EQ(values(fromLater.state().displacement), values(fromZero.state().displacement));
  EXPECT_EQ(values(fromLater.state().velocity), values(fromZero.state().velocity));
  EXPECT_EQ(fromLater.state().increment, fromZero.state().increment);
  EXPECT_NEAR(fromLater.state().totalTime - fromZero.state().totalTime, 1.5, 1e-12);
  // The printed times: the first increment's 0.5 from t = 0 is 2 from t = 1.5.
  const std::string zeroDat = readFile(zero / "job.dat"), laterDat = readFile(later / "job.dat");
  EXPECT_NE(zeroDat.find("for set TIP and time  0.5000000E+00"), std::string::npos) << zeroDat.substr(0, 400);
  EXPECT_NE(laterDat.find("for set TIP and time  0.2000000E+01"), std::string::npos) << laterDat.substr(0, 400);
  EXPECT_EQ(laterDat.find("for set TIP and time  0.5000000E+00"), std::string::npos);
}

TEST(Restart, StartAtRefusesARestartANegativeTimeAndABegunStep)
{
  const Cantilever beam;
  TempDir dir("dir");
  runThrough(dir, beam.deck());
  std::ostringstream log;
  auto errorOf = [](const std::function<void()> &f) {
    try {
      f();
    } catch (const SolidError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SolidJob restarted((dir / "job.inp").string(), log, std::string());
  const std::string twice = errorOf([&] { restarted.startAt(1.0); });
  EXPECT_NE(twice.find("from its restart file; it cannot also start at t = 1 from the initial conditions"),
            std::string::npos)
      << twice;
  SolidJob fresh((dir / "job.inp").string(), log);
  EXPECT_NE(errorOf([&] { fresh.startAt(-1.0); }).find("the analysis starts at a time >= 0"), std::string::npos);
  auto solver = fresh.beginTimeStep(0);
  EXPECT_NE(errorOf([&] { fresh.startAt(1.0); }).find("after a step of"), std::string::npos);
}

} // namespace
} // namespace couplet::solid::job
