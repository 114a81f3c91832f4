// SPDX-License-Identifier: LGPL-3.0-or-later
// TableWriter: the fixed-width logs (iterations, convergence, watch points), and how a
// restarted run continues an earlier run's table (keepBefore).
#include "util/TableWriter.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace couplet::util {
namespace {

namespace fs = std::filesystem;

class TableWriterTest : public ::testing::Test {
protected:
  void SetUp() override
  {
    _dir = fs::temp_directory_path() / ("couplet-table-writer-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(_dir);
    fs::create_directories(_dir);
  }
  void TearDown() override { fs::remove_all(_dir); }

  std::string path() const { return (_dir / "table.log").string(); }
  std::string contents() const
  {
    std::ifstream in(path());
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  /// Windows 1..n of an earlier run.
  void earlierRun(int n)
  {
    TableWriter t(path(), columns);
    for (int w = 1; w <= n; ++w)
      t.writeRow({double(w), 0.5 * w});
  }

  const std::vector<TableWriter::Column> columns{{"TimeWindow", TableWriter::Kind::Int},
                                                 {"Value", TableWriter::Kind::Double}};
  fs::path _dir;
};

TEST_F(TableWriterTest, WritesTheHeaderAndFixedWidthRows)
{
  {
    TableWriter t(path(), columns);
    t.writeRow({3, 0.25});
  }
  EXPECT_EQ(contents(), "  TimeWindow  Value\n       3   2.50000000e-01\n");
}

TEST_F(TableWriterTest, WithoutKeepBeforeAnEarlierTableIsReplaced)
{
  earlierRun(4);
  TableWriter t(path(), columns);
  EXPECT_TRUE(t.lastKeptRow().empty());
  EXPECT_EQ(contents(), "  TimeWindow  Value\n");
}

TEST_F(TableWriterTest, ARestartKeepsTheRowsBeforeItAndDropsTheLaterOnes)
{
  earlierRun(6); // the earlier run went on to window 6; the restart is after window 3
  {
    TableWriter t(path(), columns, 3.5);
    ASSERT_EQ(t.lastKeptRow().size(), 2u);
    EXPECT_EQ(t.lastKeptRow()[0], 3.0);
    EXPECT_EQ(t.lastKeptRow()[1], 1.5);
    t.writeRow({4, 9.0});
  }
  EXPECT_EQ(contents(), "  TimeWindow  Value\n       1   5.00000000e-01\n       2   1.00000000e+00\n"
                        "       3   1.50000000e+00\n       4   9.00000000e+00\n");
}

TEST_F(TableWriterTest, ARestartWithoutAnEarlierTableOrWithAnotherHeaderStartsAfresh)
{
  {
    TableWriter t(path(), columns, 3.5); // no file yet
    EXPECT_TRUE(t.lastKeptRow().empty());
  }
  EXPECT_EQ(contents(), "  TimeWindow  Value\n");
  {
    std::ofstream other(path());
    other << "  TimeWindow  Other\n       1   1.0\n";
  }
  TableWriter t(path(), columns, 3.5);
  EXPECT_TRUE(t.lastKeptRow().empty());
  EXPECT_EQ(contents(), "  TimeWindow  Value\n");
}

} // namespace
} // namespace couplet::util
