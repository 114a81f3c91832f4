// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <cstddef>
#include <istream>
#include <string>

namespace couplet::common {

/// Reads what BinaryWriter wrote, checking as it goes: a file cut short, a tag that is not
/// there or a name longer than any the writers use throw IoError with
/// `<prefix><what><suffix>`, e.g. "PATH: not a restart file of this couplet-fluid: the
/// file ends early (cut short while it was written or copied?)".
class BinaryReader {
public:
  BinaryReader(std::istream &in, std::string prefix, std::string suffix = "")
      : _in(in), _prefix(std::move(prefix)), _suffix(std::move(suffix))
  {
  }

  /// The file's first 8 bytes must be @p magic.
  void expectMagic(const char (&magic)[9]);
  /// The next 8 bytes must be @p trailer, and nothing may follow.
  void expectTrailer(const char (&trailer)[9]);
  template <class T> T value()
  {
    T v{};
    _in.read(reinterpret_cast<char *>(&v), sizeof v);
    if (!_in)
      fail("the file ends early (cut short while it was written or copied?)");
    return v;
  }
  std::string text();
  /// @p count doubles into @p data; @p name is the array's, for the message.
  void doubles(double *data, std::size_t count, const std::string &name);
  [[noreturn]] void fail(const std::string &what) const;

private:
  std::istream &_in;
  std::string _prefix, _suffix;
};

} // namespace couplet::common
