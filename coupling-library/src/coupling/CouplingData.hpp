// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "time/Waveform.hpp"

#include <Eigen/Core>

#include <string>

namespace couplet::coupling {

/// One data field exchanged by a coupling scheme on one mesh. The values live in a
/// waveform owned by the participant; the scheme keeps the previous iteration's
/// window-end values for convergence measures and acceleration.
class CouplingData {
public:
  /// @param waveform  samples of this field in the current window; must outlive this object
  CouplingData(std::string data, std::string mesh, int components, time::Waveform &waveform,
               bool substeps, bool initialize)
      : _data(std::move(data)), _mesh(std::move(mesh)), _components(components), _waveform(&waveform),
        _substeps(substeps), _initialize(initialize),
        _previousIteration(Eigen::VectorXd::Zero(waveform.size())) {}

  const std::string &data() const { return _data; }
  const std::string &mesh() const { return _mesh; }
  /// "Mesh:Data", as preCICE names columns in its logs.
  std::string label() const { return _mesh + ":" + _data; }
  int components() const { return _components; }
  Eigen::Index size() const { return _waveform->size(); }

  time::Waveform &waveform() { return *_waveform; }
  const time::Waveform &waveform() const { return *_waveform; }
  bool substeps() const { return _substeps; }
  bool initialize() const { return _initialize; }

  /// Window-end values of the previous iteration (or of the previous window).
  const Eigen::VectorXd &previousIteration() const { return _previousIteration; }
  void storeIteration() { _previousIteration = _waveform->last(); }
  /// The first guess of a window, as the reference of its first iteration.
  void setPreviousIteration(const Eigen::VectorXd &values) { _previousIteration = values; }

private:
  std::string _data;
  std::string _mesh;
  int _components;
  time::Waveform *_waveform;
  bool _substeps;
  bool _initialize;
  Eigen::VectorXd _previousIteration;
};

} // namespace couplet::coupling
