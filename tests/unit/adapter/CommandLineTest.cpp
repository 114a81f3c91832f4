// SPDX-License-Identifier: LGPL-3.0-or-later
// CommandLine::parse: `INPUT --adapter FILE [--config FILE]` is the coupled run, a command
// line without --adapter is the solver's own; anything else is refused with the usage.
#include "AdapterTestSupport.hpp"

#include "adapter/CommandLine.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace couplet::adapter {
namespace {

using ::testing::HasSubstr;
using test::adapterErrorOf;

const std::string usage =
    "INPUT --adapter ADAPTER.yml [--config COUPLING.xml] [--restart [FILE] | --start-time T]";

std::string errorOf(const std::vector<std::string> &args)
{
  return adapterErrorOf([&] { CommandLine::parse(args); });
}

TEST(AdapterCommandLine, WithoutAdapterTheSolverRunsStandalone)
{
  EXPECT_FALSE(CommandLine::parse({}).has_value());
  EXPECT_FALSE(CommandLine::parse({"case.yml"}).has_value());
  EXPECT_FALSE(CommandLine::parse({"case.yml", "--restart", "r.dat"}).has_value());
  EXPECT_FALSE(CommandLine::parse({"--help"}).has_value());
}

TEST(AdapterCommandLine, InputAdapterAndConfig)
{
  const auto plain = CommandLine::parse({"fluid.yml", "--adapter", "adapter.yml"});
  ASSERT_TRUE(plain.has_value());
  EXPECT_EQ(plain->input, "fluid.yml");
  EXPECT_EQ(plain->adapterFile, "adapter.yml");
  EXPECT_FALSE(plain->couplingConfig.has_value());

  const auto config = CommandLine::parse({"flap.inp", "--adapter", "../a.yml", "--config", "/x/c.xml"});
  ASSERT_TRUE(config.has_value());
  EXPECT_EQ(config->input, "flap.inp");
  EXPECT_EQ(config->adapterFile, "../a.yml");
  EXPECT_EQ(config->couplingConfig, std::optional<std::string>("/x/c.xml"));

  const auto swapped = CommandLine::parse({"flap.inp", "--config", "c.xml", "--adapter", "a.yml"});
  ASSERT_TRUE(swapped.has_value());
  EXPECT_EQ(swapped->adapterFile, "a.yml");
  EXPECT_EQ(swapped->couplingConfig, std::optional<std::string>("c.xml"));
}

TEST(AdapterCommandLine, ConfigWithoutAdapter)
{
  EXPECT_EQ(errorOf({"case.yml", "--config", "c.xml"}),
            "--config replaces the coupling configuration of an adapter file; it needs --adapter ADAPTER.yml");
}

TEST(AdapterCommandLine, AdapterOrConfigWithoutAFile)
{
  EXPECT_EQ(errorOf({"case.yml", "--adapter"}), "--adapter needs a file: " + usage);
  EXPECT_EQ(errorOf({"case.yml", "--adapter", "--config", "c.xml"}), "--adapter needs a file: " + usage);
  EXPECT_EQ(errorOf({"case.yml", "--adapter", "a.yml", "--config"}), "--config needs a file: " + usage);
}

TEST(AdapterCommandLine, UnexpectedArguments)
{
  EXPECT_EQ(errorOf({"case.yml", "--adapter", "a.yml", "extra"}),
            "unexpected argument 'extra' with --adapter: " + usage);
  EXPECT_EQ(errorOf({"case.yml", "--adapter", "a.yml", "--restart", "--restart"}), "--restart is given twice: " + usage);
  EXPECT_EQ(errorOf({"case.yml", "--adapter", "a.yml", "--restart", "r1", "r2"}),
            "unexpected argument 'r2' with --adapter: " + usage);
}

TEST(AdapterCommandLine, RestartWithOrWithoutAFile)
{
  const auto none = CommandLine::parse({"fluid.yml", "--adapter", "a.yml"});
  ASSERT_TRUE(none.has_value());
  EXPECT_FALSE(none->restart.has_value());
  // Without a file: the solver's own restart file, wherever --restart stands.
  const auto own = CommandLine::parse({"fluid.yml", "--restart", "--adapter", "a.yml"});
  ASSERT_TRUE(own.has_value());
  ASSERT_TRUE(own->restart.has_value());
  EXPECT_EQ(*own->restart, "");
  EXPECT_EQ(own->adapterFile, "a.yml");
  const auto file = CommandLine::parse({"flap.inp", "--adapter", "a.yml", "--restart", "runs/flap.restart", "--config", "c.xml"});
  ASSERT_TRUE(file.has_value());
  EXPECT_EQ(*file->restart, "runs/flap.restart");
  EXPECT_EQ(*file->couplingConfig, "c.xml");
}

TEST(AdapterCommandLine, InputMissing)
{
  const std::string message = "the solver's input comes first: " + usage;
  EXPECT_EQ(errorOf({"--adapter", "a.yml"}), message);
  EXPECT_EQ(errorOf({"--adapter", "a.yml", "case.yml"}), message);
}

TEST(AdapterCommandLine, StartTimeIsATimeAndExcludesRestart)
{
  const auto later = CommandLine::parse({"flap.inp", "--adapter", "a.yml", "--start-time", "2.5"});
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->startTime, std::optional<double>(2.5));
  EXPECT_FALSE(later->restart.has_value());
  EXPECT_FALSE(CommandLine::parse({"flap.inp", "--adapter", "a.yml"})->startTime.has_value());
  EXPECT_EQ(errorOf({"flap.inp", "--adapter", "a.yml", "--start-time"}),
            "--start-time needs a time >= 0 in seconds: " + usage);
  EXPECT_EQ(errorOf({"flap.inp", "--adapter", "a.yml", "--start-time", "2s"}),
            "--start-time needs a time >= 0 in seconds, not '2s': " + usage);
  EXPECT_EQ(errorOf({"flap.inp", "--adapter", "a.yml", "--start-time", "-1"}),
            "--start-time needs a time >= 0 in seconds, not '-1': " + usage);
  EXPECT_EQ(errorOf({"flap.inp", "--adapter", "a.yml", "--start-time", "1", "--start-time", "2"}),
            "--start-time is given twice: " + usage);
  EXPECT_THAT(errorOf({"flap.inp", "--adapter", "a.yml", "--start-time", "1", "--restart"}),
              HasSubstr("--restart and --start-time exclude each other"));
}

} // namespace
} // namespace couplet::adapter
