// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "adapter/CoupledSolver.hpp"
#include "adapter/InterfaceMesh.hpp"

#include "analysis/StructureSolver.hpp"
#include "job/SolidJob.hpp"

#include <memory>
#include <vector>

namespace couplet::adapter {

/// couplet-solid's side of the coupling: the interfaces of the adapter file on the node
/// sets of the deck, through the structure solver's hooks. The deck's *STATIC and
/// *DYNAMIC steps are coupled in order (a *FREQUENCY step runs when reached).
///   patch P (at points)          NSET N<P> (the CalculiX adapter's convention), NSET P, or
///                                the nodes of *SURFACE P / S<P>
///   read Force at points         nodal forces on top of the deck's loads (N/m per vertex
///                                on a 2D coupling mesh: times the depth, split equally
///                                between the nodes through the depth)
///   write Displacement           nodal displacements (2D: mean through the depth)
///   write DisplacementDelta      the change over the last increment
class SolidAdapter final : public CoupledSolver {
public:
  /// @throws AdapterError when an interface asks for what the solid cannot give or take,
  ///         or the deck has no *STATIC or *DYNAMIC step.
  SolidAdapter(const AdapterConfig &config, solid::job::SolidJob &job);
  ~SolidAdapter() override;

  double timeStep() const override;
  double time() const override;
  bool restarted() const override { return _job.restartTime().has_value(); }
  bool startsLater() const override { return _job.startTime().has_value(); }
  std::string restartFile() const override { return _job.restartPath().string(); }
  int restartsWritten() const override { return _job.restartsWritten(); }
  std::string restartSource() const override { return _job.restartSource().string(); }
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
    std::vector<int> nodes;
    std::unique_ptr<InterfaceMesh> mesh;
    double depth = 1.0; ///< z extent of the nodes (2D coupling meshes)
  };
  /// The next *STATIC / *DYNAMIC step from @p first on, running *FREQUENCY steps on the way.
  void startStep(std::size_t first);
  std::vector<int> nodesOf(const InterfaceConfig &config) const;
  Eigen::Vector3d displacement(int node, const solid::analysis::SolverState &state) const;

  solid::job::SolidJob &_job;
  std::vector<Interface> _interfaces;
  std::unique_ptr<solid::analysis::StructureSolver> _solver;
  std::size_t _step = 0;
  solid::analysis::SolverState _checkpoint, _previous;
};

} // namespace couplet::adapter
