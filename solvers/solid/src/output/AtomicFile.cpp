// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/AtomicFile.hpp"

#include "util/SolidError.hpp"

#include <cstdio>
#include <utility>

namespace couplet::solid::output {

AtomicFile::AtomicFile(std::string path)
    : _path(std::move(path)), _temporary(_path + ".tmp"), _out(_temporary, std::ios::binary)
{
  if (!_out) {
    cannotWrite(_path);
  }
}

AtomicFile::~AtomicFile()
{
  if (!_committed) {
    _out.close();
    std::remove(_temporary.c_str());
  }
}

void AtomicFile::commit()
{
  _out.flush();
  const bool good = static_cast<bool>(_out);
  _out.close();
  if (!good || std::rename(_temporary.c_str(), _path.c_str()) != 0) {
    std::remove(_temporary.c_str());
    _committed = true;
    throw SolidError("writing '" + _path + "' failed: check the free disk space and that the "
                     "directory still exists and is writable");
  }
  _committed = true;
}

void AtomicFile::cannotWrite(const std::string &path)
{
  throw SolidError("cannot write '" + path + "': check that the directory exists and is writable");
}

} // namespace couplet::solid::output
