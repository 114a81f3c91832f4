// SPDX-License-Identifier: LGPL-3.0-or-later
// CouplingScheme's coupling state for restarts (writeState, takeOverState): what the next
// windows build on, the extrapolation's window ends and the acceleration's history.
#include "coupling/CouplingScheme.hpp"

#include "com/ByteReader.hpp"
#include "com/ByteWriter.hpp"
#include "util/Check.hpp"

#include <deque>
#include <string>
#include <string_view>

namespace couplet::coupling {

namespace {
constexpr std::uint32_t stateTag = 0x43535431; // "CST1"
}

void CouplingScheme::writeState(com::ByteWriter &out) const {
  COUPLET_CHECK(_initialized && _iteration == 1 && time::Waveform::sameTime(_time, _windowStart),
                "the coupling state of participant '" << _settings.localName << "' can only be written at the "
                "end of a time window (isTimeWindowComplete()), not at t = " << _time);
  out.writeU32(stateTag).writeDouble(_time).writeI32(_window);
  out.writeI32(static_cast<std::int32_t>(_extrapolated.size()));
  for (const auto &[data, extrapolation] : _extrapolated) {
    out.writeString(data->label()).writeI32(static_cast<std::int32_t>(extrapolation.ends().size()));
    for (const Eigen::VectorXd &end : extrapolation.ends())
      out.writeDoubles(end.data(), static_cast<std::size_t>(end.size()));
  }
  out.writeU32(_acceleration ? 1 : 0);
  if (_acceleration) {
    com::ByteWriter history;
    _acceleration->writeHistory(history);
    const auto &bytes = history.bytes();
    out.writeString(std::string_view(reinterpret_cast<const char *>(bytes.data()), bytes.size()));
  }
}

void CouplingScheme::takeOverState() {
  const std::string who = "the coupling state of participant '" + _settings.localName + "'";
  const std::string fix = "; restart with the configuration of the earlier run, or delete the coupling state file "
                          "to restart without the history";
  com::ByteReader in(_pendingState, who);
  COUPLET_CHECK(in.readU32() == stateTag, who << " is not a Couplet coupling state of this version" << fix);
  const double t = in.readDouble();
  const int window = in.readI32();
  COUPLET_CHECK(time::Waveform::sameTime(t, _time) && window == _window,
                who << " is of t = " << t << " (window " << window << "), but the run restarts at t = " << _time
                    << " (window " << _window << "); use the state written with the restart files of that time");
  const int count = in.readI32();
  COUPLET_CHECK(count == static_cast<int>(_extrapolated.size()),
                who << " extrapolates " << count << " data, this run " << _extrapolated.size()
                    << " (<extrapolation-order/> or the exchanges differ)" << fix);
  for (auto &[data, extrapolation] : _extrapolated) {
    const std::string label = in.readString();
    COUPLET_CHECK(label == data->label(), who << " extrapolates '" << label << "' where this run has '"
                                              << data->label() << "'" << fix);
    const int ends = in.readI32();
    std::deque<Eigen::VectorXd> values;
    for (int k = 0; k < ends; ++k) {
      const std::vector<double> v = in.readDoubles();
      COUPLET_CHECK(static_cast<Eigen::Index>(v.size()) == data->size(),
                    who << " has " << v.size() << " values of '" << label << "', this run " << data->size()
                        << " (another mesh)" << fix);
      values.emplace_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    }
    extrapolation.restore(std::move(values));
    applyGuess(*data, extrapolation);
  }
  const bool accelerated = in.readU32() != 0;
  COUPLET_CHECK(accelerated == (_acceleration != nullptr),
                who << (accelerated ? " holds an acceleration's history, but this run has no acceleration"
                                    : " holds no acceleration history, but this run accelerates") << fix);
  if (_acceleration) {
    const std::string history = in.readString();
    com::ByteReader h(reinterpret_cast<const std::uint8_t *>(history.data()), history.size(), who);
    _acceleration->readHistory(h);
    h.expectEnd();
  }
  in.expectEnd();
  _pendingState.clear();
  COUPLET_INFO(_log, "continuing the coupling history of the earlier run at t = " << _time
                         << (_acceleration ? " (" + std::to_string(_acceleration->statistics().columns) +
                                                 " quasi-Newton columns)"
                                           : std::string()));
}

} // namespace couplet::coupling
