// SPDX-License-Identifier: LGPL-3.0-or-later
#include "common/RunGuarded.hpp"

#include <exception>
#include <iostream>

namespace couplet::common {

int runGuarded(const char *program, const std::function<void()> &body)
{
  try {
    body();
    return 0;
  } catch (const std::exception &e) {
    std::cout.flush();
    std::cerr << program << ": error: " << e.what() << "\n";
  }
  return 1;
}

} // namespace couplet::common
