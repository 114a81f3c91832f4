// SPDX-License-Identifier: LGPL-3.0-or-later
// A fresh directory per test case (and process) for the adapter and coupling files the tests write, and
// the message of the AdapterError a call throws.
#pragma once
#include "adapter/AdapterError.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>

namespace couplet::adapter::test {

class TempDir {
public:
  TempDir()
  {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "-" + info->name();
    for (char &c : name)
      if (c == '/')
        c = '-';
    // The process id too: test runs of other build trees may run at the same time.
    _path = std::filesystem::temp_directory_path() / ("couplet-adapter-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(_path);
    std::filesystem::create_directories(_path);
  }
  ~TempDir() { std::filesystem::remove_all(_path); }
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;

  const std::filesystem::path &path() const { return _path; }
  std::string operator/(const std::string &name) const { return (_path / name).string(); }

  /// Writes @p text to @p name (folders created) and returns its path.
  std::string write(const std::string &name, const std::string &text) const
  {
    const std::filesystem::path file = _path / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
  }

private:
  std::filesystem::path _path;
};

/// The message of the AdapterError @p call throws; a test failure when it throws none.
inline std::string adapterErrorOf(const std::function<void()> &call)
{
  try {
    call();
  } catch (const AdapterError &e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an AdapterError";
  return "";
}

} // namespace couplet::adapter::test
