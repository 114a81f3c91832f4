// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "adapter/CoupledSolver.hpp"
#include "adapter/InterfaceMesh.hpp"

#include "run/FluidRun.hpp"

#include <memory>
#include <vector>

namespace couplet::adapter {

/// couplet-fluid's side of the coupling: the interfaces of the adapter file on the patches
/// of the case, through the solver's interface queries.
///   write Force at face centres   faceTractions x face area (N; N/m on a 2D coupling mesh)
///   write Stress at face centres  faceTractions (N/m^2)
///   read Displacement at points   setPatchDisplacement of a `coupled` mesh-motion patch
///   read DisplacementDelta        the same, added to the displacement of the last step
/// Checkpoints are the solver's saveState()/restoreState() plus the interface displacements.
class FluidAdapter final : public CoupledSolver {
public:
  /// @throws AdapterError when an interface asks for what the fluid cannot give or take.
  FluidAdapter(const AdapterConfig &config, fluid::run::FluidRun &run);

  double timeStep() const override;
  double time() const override;
  bool restarted() const override;
  std::string restartFile() const override { return _run.restartPath().string(); }
  int restartsWritten() const override { return _run.restartsWritten(); }
  std::string restartSource() const override { return _run.restartSource().string(); }
  void defineMeshes(Participant &participant) override;
  void writeData(Participant &participant) override;
  void readData(const Participant &participant, double relativeTime) override;
  void saveCheckpoint() override;
  void restoreCheckpoint() override;
  void step(double dt) override;
  void windowComplete() override;
  void finish() override;

private:
  struct Interface {
    InterfaceConfig config;
    std::unique_ptr<InterfaceMesh> mesh;
    std::vector<Eigen::Vector3d> displacement;     ///< points: at the solver's current time
    std::vector<Eigen::Vector3d> next;             ///< points: for the step being taken
    std::vector<Eigen::Vector3d> checkpoint;       ///< points: at the checkpoint
  };

  fluid::run::FluidRun &_run;
  std::vector<Interface> _interfaces;
  fluid::flow::FlowState _checkpoint;
};

} // namespace couplet::adapter
