// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "fe/DofMap.hpp"
#include "model/Model.hpp"
#include "output/DatWriter.hpp"
#include "output/FrequencyTable.hpp"
#include "output/ModeShape.hpp"
#include "output/NodeCsvWriter.hpp"
#include "output/PvdSeries.hpp"
#include "output/ResultFrame.hpp"
#include "output/VtuWriter.hpp"

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace couplet::solid::output {

/// How OutputManager writes.
struct OutputOptions {
  VtuFormat vtuFormat = VtuFormat::AppendedBase64;
  /// When set, "  writing PATH" is printed here the first time a file is written (every
  /// time for .vtu files), as couplet-solid does on the terminal.
  std::ostream *log = nullptr;
};

/// Writes the output requests of a job's steps (*NODE PRINT, *NODE FILE, *EL FILE) for the
/// frames an analysis hands it, so that static, dynamic and frequency analyses share one
/// output path:
///
///     OutputManager out(model, "dir/JOB", {VtuFormat::AppendedBase64, &std::cout});
///     for each step s:   out.beginStep(s);
///       each converged increment:  out.write({time, increment, &u, &v, &rf}, last);
///       or, for *FREQUENCY:        out.writeModes(modes, stepStartTime + 1.0);
///
/// What is written, per request, when it is due (increment % FREQUENCY == 0, or the last
/// increment of the step):
/// - *NODE PRINT, NSET=X with U / RF / V: rows of JOB.X.csv / JOB.X.rf.csv / JOB.X.v.csv
///   (NodeCsvWriter) and blocks of JOB.dat (DatWriter, ccx's layout), in the order of the
///   requests and of their variables, as ccx does.
/// - *NODE FILE (U always, RF and V when listed) and *EL FILE (S: point arrays "S" with
///   components xx yy zz xy yz xz and "Mises"; E: "E", tensor components; NodalStress): one
///   JOB.<step>.vtu for a step solved in one increment, otherwise JOB.<step>.<increment>.vtu,
///   each added to the series JOB.pvd (rewritten after every frame). The VTU always holds
///   the whole mesh: NSET= on *NODE FILE does not restrict it.
/// - *FREQUENCY: the eigenvalue table in JOB.dat and JOB.frequencies.csv, per mode a
///   "E I G E N V A L U E    N U M B E R" header and the *NODE PRINT blocks in JOB.dat
///   (the CSV time series get no rows from mode shapes), and with *NODE FILE / *EL FILE
///   JOB.<step>.mode<k>.vtu with the series JOB.<step>.modes.pvd (timestep = mode number).
///
/// Restart: fileSizes() tells how long each text file (JOB.dat, the CSV files) is after
/// the frames written so far; a job restarted from that point calls resume() with those
/// sizes before it writes anything, so that the files go on from there and end up equal
/// to those of a run that did not stop.
///
/// Requests carry over: a step without output requests uses those of the latest earlier
/// step that has some (as couplet-solid did before this class). Unlike ccx, which applies
/// the last FREQUENCY= of a step to all its print requests (and likewise to all file
/// requests), each request here keeps its own FREQUENCY=.
class OutputManager final {
public:
  /// Opens nothing yet: files are created on first use.
  /// @param job the output path prefix ("dir/JOB" for the deck dir/JOB.inp)
  /// @pre @p model comes from ModelBuilder and outlives the manager.
  OutputManager(const model::Model &model, std::string job, OutputOptions options = {});

  /// Checks the requests of every step before anything is solved: V (velocities) only in
  /// *DYNAMIC steps (ccx 2.20 crashes on V in a *STATIC step).
  /// @throws SolidError naming the request's file:line and the step, with the fix.
  static void check(const model::Model &model);

  /// The requests in force in step @p step (0-based; carried over, see above).
  static const std::vector<model::OutputRequest> &requests(const model::Model &model,
                                                           std::size_t step);

  /// The text files written so far, as (file name next to the deck, bytes): JOB.dat, the
  /// *NODE PRINT CSV files and JOB.frequencies.csv (each flushed after every frame).
  std::vector<std::pair<std::string, std::uint64_t>> fileSizes() const;

  /// Continues the output of an earlier run of the job at @p restartTime: each file of
  /// @p sizes (fileSizes() of that run) that exists is cut back to its size and gets the
  /// following frames appended (a missing one starts anew), and the series JOB.pvd keeps
  /// its frames up to @p restartTime (common::PvdSeries::resume). Call it before write().
  /// @throws SolidError naming a file shorter than its size (not that run's output), or
  ///         a JOB.pvd that cannot be read or rewritten.
  void resume(const std::vector<std::pair<std::string, std::uint64_t>> &sizes, double restartTime);

  /// Starts step @p step (0-based). @throws SolidError as check() for this step.
  void beginStep(std::size_t step);

  /// True when a request in force in the current step asks for @p variable ("U", "V",
  /// "RF", "S", "E"): lets an analysis skip computing what nobody reads (reactions).
  bool wants(const std::string &variable) const;

  /// Writes @p frame to the requests that are due.
  /// @param lastIncrementOfStep the step's final increment: every request is due.
  /// @throws SolidError when a file cannot be written; std::logic_error when the frame
  ///         lacks a vector a request needs, or outside a *STATIC / *DYNAMIC step.
  void write(const ResultFrame &frame, bool lastIncrementOfStep);

  /// Writes the modes of the current *FREQUENCY step (all of them, whatever FREQUENCY=).
  /// @param time the time printed in JOB.dat; ccx prints the total time at the start of
  ///        the step plus 1 (and a *FREQUENCY step does not advance the total time).
  /// @throws as write().
  void writeModes(const std::vector<ModeShape> &modes, double time);

private:
  struct FileContent {
    bool any = false;
    bool velocity = false;
    bool reaction = false;
    bool stress = false;
    bool strain = false;
  };
  const model::Step &currentStep(const char *caller) const;
  void printNodes(const model::OutputRequest &request, double time, const Eigen::VectorXd &u,
                  const Eigen::VectorXd *v, const Eigen::VectorXd *rf, bool csv);
  void writeVtu(const std::string &path, const FileContent &content, const Eigen::VectorXd &u,
                const Eigen::VectorXd *v, const Eigen::VectorXd *rf, bool nonlinear);
  NodeCsvWriter &csv(const model::OutputRequest &request, NodalVariable variable);
  DatWriter &dat();
  void announce(const std::string &path) const;

  const model::Model &_model;
  std::string _job;
  OutputOptions _options;
  fe::DofMap _dofs;
  VtuWriter _vtu;
  PvdSeries _series;
  std::map<std::size_t, PvdSeries> _modeSeries;
  std::map<std::string, std::unique_ptr<NodeCsvWriter>> _csv;
  std::unique_ptr<DatWriter> _dat;
  std::unique_ptr<FrequencyTable> _frequencies;
  std::optional<std::size_t> _step;
  std::set<std::string> _resumed; ///< names of the files resume() continues (append to them)
};

} // namespace couplet::solid::output
