// SPDX-License-Identifier: LGPL-3.0-or-later
#include "common/BinaryWriter.hpp"

namespace couplet::common {

void BinaryWriter::text(const std::string &s)
{
  value(static_cast<std::uint32_t>(s.size()));
  _out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

void BinaryWriter::doubles(const double *data, std::size_t count)
{
  _out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(count * sizeof(double)));
}

} // namespace couplet::common
