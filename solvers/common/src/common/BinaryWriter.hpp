// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>

namespace couplet::common {

/// The primitives of the solvers' binary restart files: fixed-size values and arrays of
/// doubles in the machine's byte order, and length-prefixed names. What a file holds and
/// in which order is the writer's (FlowStateFile, RestartFile); BinaryReader reads it back.
class BinaryWriter {
public:
  explicit BinaryWriter(std::ostream &out) : _out(out) {}
  /// An 8-byte tag (a file's magic or trailer).
  void tag(const char (&tag)[9]) { _out.write(tag, 8); }
  template <class T> void value(T v) { _out.write(reinterpret_cast<const char *>(&v), sizeof v); }
  /// u32 length, then the bytes.
  void text(const std::string &s);
  void doubles(const double *data, std::size_t count);

private:
  std::ostream &_out;
};

} // namespace couplet::common
