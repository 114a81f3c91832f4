// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/OutputManager.hpp"

#include "common/IoError.hpp"
#include "output/NodalStress.hpp"
#include "util/SolidError.hpp"

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <utility>

namespace couplet::solid::output {
namespace {

bool has(const model::OutputRequest &request, const std::string &variable)
{
  return std::find(request.variables.begin(), request.variables.end(), variable) !=
         request.variables.end();
}

std::string keyword(model::OutputRequest::Kind kind)
{
  switch (kind) {
  case model::OutputRequest::Kind::NodeFile: return "*NODE FILE";
  case model::OutputRequest::Kind::NodePrint: return "*NODE PRINT";
  case model::OutputRequest::Kind::ElementFile: return "*EL FILE";
  }
  return "?";
}

std::string procedureName(model::Procedure procedure)
{
  switch (procedure) {
  case model::Procedure::Static: return "*STATIC";
  case model::Procedure::Dynamic: return "*DYNAMIC";
  case model::Procedure::Frequency: return "*FREQUENCY";
  }
  return "?";
}

/// ccx: once a step is NLGEOM, the following steps are too.
bool nonlinearIn(const model::Model &model, std::size_t s)
{
  for (std::size_t k = 0; k <= s && k < model.steps.size(); ++k) {
    if (model.steps[k].nlgeom) {
      return true;
    }
  }
  return false;
}

void checkStep(const model::Model &model, std::size_t s)
{
  const model::Step &step = model.steps[s];
  const std::string stepName = "step " + std::to_string(s + 1) + " (" + step.where.str() + ")";
  for (const model::OutputRequest &request : OutputManager::requests(model, s)) {
    const bool nodal = request.kind != model::OutputRequest::Kind::ElementFile;
    for (const std::string &variable : request.variables) {
      const bool known = nodal ? parseNodalVariable(variable).has_value()
                               : (variable == "S" || variable == "E");
      if (!known) {
        throw SolidError(request.where, keyword(request.kind) + ": output variable " + variable +
                                            " is not supported by couplet-solid; use " +
                                            (nodal ? "U, V or RF" : "S or E"));
      }
      if (!nodal && nonlinearIn(model, s) && step.procedure != model::Procedure::Frequency) {
        for (const model::Element &e : model.elements) {
          if (e.type == model::ElementType::C3D8I) {
            throw SolidError(request.where,
                             "*EL FILE asks for " + variable + " in " + stepName +
                                 ", which is NLGEOM, and element " + std::to_string(e.id) +
                                 " is a C3D8I: its stresses and strains under NLGEOM would "
                                 "leave out the incompatible modes and are not written; use "
                                 "C3D20R (or C3D8) elements, or drop *EL FILE");
          }
        }
      }
      if (variable == "V" && step.procedure != model::Procedure::Dynamic) {
        const bool carried = model.steps[s].outputs.empty();
        throw SolidError(request.where,
                         keyword(request.kind) + " asks for V (velocities), but " + stepName +
                             " is a " + procedureName(step.procedure) +
                             " step, which has none (velocities exist in *DYNAMIC steps only; "
                             "ccx 2.20 crashes on such a deck); " +
                             (carried ? "the request is carried over from an earlier step: give "
                                        "this step its own output requests, e.g.\n"
                                      : "remove V, e.g.\n") +
                             keyword(request.kind) +
                             (request.nodeSet.empty() ? "" : ", NSET=" + request.nodeSet) +
                             "\nU");
      }
    }
  }
}

std::string baseName(const std::string &path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

const std::vector<std::string> tensorComponents{"xx", "yy", "zz", "xy", "yz", "xz"};

/// Adds a frame to a series: solvers/common throws common::IoError, the structure solver
/// SolidError (couplet-solid reports it as an error in the user's setup, not as internal).
void addFrame(PvdSeries &series, double time, const std::string &file)
{
  try {
    series.add(time, file);
  } catch (const common::IoError &e) {
    throw SolidError(e.what());
  }
}

} // namespace

OutputManager::OutputManager(const model::Model &model, std::string job, OutputOptions options)
    : _model(model), _job(std::move(job)), _options(options), _dofs(model),
      _vtu(model, options.vtuFormat), _series(_job + ".pvd")
{
}

const std::vector<model::OutputRequest> &OutputManager::requests(const model::Model &model,
                                                                 std::size_t step)
{
  static const std::vector<model::OutputRequest> none;
  for (std::size_t s = std::min(step + 1, model.steps.size()); s-- > 0;) {
    if (!model.steps[s].outputs.empty()) {
      return model.steps[s].outputs;
    }
  }
  return none;
}

void OutputManager::check(const model::Model &model)
{
  for (std::size_t s = 0; s < model.steps.size(); ++s) {
    checkStep(model, s);
  }
}

void OutputManager::beginStep(std::size_t step)
{
  if (step >= _model.steps.size()) {
    throw std::logic_error("OutputManager::beginStep: step " + std::to_string(step + 1) +
                           " does not exist");
  }
  checkStep(_model, step);
  _step = step;
}

const model::Step &OutputManager::currentStep(const char *caller) const
{
  if (!_step) {
    throw std::logic_error(std::string("OutputManager::") + caller + " before beginStep()");
  }
  return _model.steps[*_step];
}

bool OutputManager::wants(const std::string &variable) const
{
  currentStep("wants");
  for (const model::OutputRequest &request : requests(_model, *_step)) {
    if (has(request, variable)) {
      return true;
    }
  }
  return false;
}

void OutputManager::announce(const std::string &path) const
{
  if (_options.log != nullptr) {
    *_options.log << "  writing " << path << "\n";
  }
}

std::vector<std::pair<std::string, std::uint64_t>> OutputManager::fileSizes() const
{
  std::vector<std::string> paths;
  if (_dat) {
    paths.push_back(_dat->path());
  }
  for (const auto &[path, writer] : _csv) {
    paths.push_back(path);
  }
  if (_frequencies) {
    paths.push_back(_frequencies->path());
  }
  std::vector<std::pair<std::string, std::uint64_t>> sizes;
  for (const std::string &path : paths) {
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    if (error) {
      throw SolidError("cannot tell the size of '" + path + "' (" + error.message() +
                       "): check that it was not removed while the job runs");
    }
    sizes.emplace_back(baseName(path), static_cast<std::uint64_t>(bytes));
  }
  return sizes;
}

void OutputManager::resume(const std::vector<std::pair<std::string, std::uint64_t>> &sizes, double restartTime)
{
  const std::filesystem::path directory = std::filesystem::path(_job).parent_path();
  for (const auto &[name, bytes] : sizes) {
    const std::string path = (directory / name).string();
    std::error_code error;
    const std::uintmax_t now = std::filesystem::file_size(path, error);
    if (error) {
      continue; // a restart in a fresh directory: the file starts anew
    }
    if (now < bytes) {
      throw SolidError(path + " has " + std::to_string(now) + " bytes, fewer than the " + std::to_string(bytes) +
                       " it had when the restart file was written, so it is not the output of that run; move it "
                       "away to start it anew, or restart from the restart file of the run that wrote it");
    }
    std::filesystem::resize_file(path, bytes, error);
    if (error) {
      throw SolidError("cannot cut '" + path + "' back to " + std::to_string(bytes) + " bytes for the restart (" +
                       error.message() + "): check that the file is writable");
    }
    _resumed.insert(name);
  }
  try {
    _series = PvdSeries::resume(_series.path(), restartTime);
  } catch (const common::IoError &e) {
    throw SolidError(e.what());
  }
}

DatWriter &OutputManager::dat()
{
  if (!_dat) {
    _dat = std::make_unique<DatWriter>(_job + ".dat", _resumed.count(baseName(_job + ".dat")) != 0);
    announce(_dat->path());
  }
  return *_dat;
}

NodeCsvWriter &OutputManager::csv(const model::OutputRequest &request, NodalVariable variable)
{
  const std::string path = NodeCsvWriter::fileName(_job, request.nodeSet, variable);
  auto it = _csv.find(path);
  if (it == _csv.end()) {
    it = _csv.emplace(path, std::make_unique<NodeCsvWriter>(path, variable, _resumed.count(baseName(path)) != 0)).first;
    announce(path);
  }
  return *it->second;
}

void OutputManager::printNodes(const model::OutputRequest &request, double time,
                               const Eigen::VectorXd &u, const Eigen::VectorXd *v,
                               const Eigen::VectorXd *rf, bool toCsv)
{
  const std::vector<int> &nodes = _model.nodeSets.at(request.nodeSet).nodes;
  for (const std::string &name : request.variables) {
    const NodalVariable variable = *parseNodalVariable(name);
    const Eigen::VectorXd *values =
        variable == NodalVariable::U ? &u : variable == NodalVariable::V ? v : rf;
    if (values == nullptr) {
      throw std::logic_error("OutputManager: " + keyword(request.kind) + " at " +
                             request.where.str() + " asks for " + name +
                             ", which the analysis did not pass");
    }
    if (toCsv) {
      csv(request, variable).write(time, nodes, _dofs, *values);
    }
    dat().nodeBlock(variable, request.nodeSet, nodes, time, _dofs, *values);
  }
}

void OutputManager::writeVtu(const std::string &path, const FileContent &content,
                             const Eigen::VectorXd &u, const Eigen::VectorXd *v,
                             const Eigen::VectorXd *rf, bool nonlinear)
{
  std::vector<PointArray> arrays{{"U", 3, u.data(), {}}};
  auto add = [&](bool wanted, const char *name, const Eigen::VectorXd *values) {
    if (!wanted) {
      return;
    }
    if (values == nullptr) {
      throw std::logic_error(std::string("OutputManager: *NODE FILE asks for ") + name +
                             ", which the analysis did not pass");
    }
    arrays.push_back({name, 3, values->data(), {}});
  };
  add(content.velocity, "V", v);
  add(content.reaction, "RF", rf);
  NodalStress fields;
  if (content.stress || content.strain) {
    fields = NodalStress::compute(_model, u, nonlinear);
    if (content.stress) {
      arrays.push_back({"S", 6, fields.stress.data(), tensorComponents});
      arrays.push_back({"Mises", 1, fields.mises.data(), {}});
    }
    if (content.strain) {
      arrays.push_back({"E", 6, fields.strain.data(), tensorComponents});
    }
  }
  _vtu.write(path, arrays);
  announce(path);
}

void OutputManager::write(const ResultFrame &frame, bool lastIncrementOfStep)
{
  const model::Step &step = currentStep("write");
  if (step.procedure == model::Procedure::Frequency) {
    throw std::logic_error("OutputManager::write in a *FREQUENCY step: use writeModes()");
  }
  if (frame.displacement == nullptr) {
    throw std::logic_error("OutputManager::write: the frame has no displacement");
  }
  FileContent file;
  for (const model::OutputRequest &request : requests(_model, *_step)) {
    if (!lastIncrementOfStep && frame.increment % request.frequency != 0) {
      continue;
    }
    switch (request.kind) {
    case model::OutputRequest::Kind::NodePrint:
      printNodes(request, frame.time, *frame.displacement, frame.velocity, frame.reaction, true);
      break;
    case model::OutputRequest::Kind::NodeFile:
      file.any = true;
      file.velocity = file.velocity || has(request, "V");
      file.reaction = file.reaction || has(request, "RF");
      break;
    case model::OutputRequest::Kind::ElementFile:
      file.any = true;
      file.stress = file.stress || has(request, "S");
      file.strain = file.strain || has(request, "E");
      break;
    }
  }
  if (!file.any) {
    return;
  }
  const std::string stepNumber = std::to_string(*_step + 1);
  const std::string path = _job + "." + stepNumber +
                           (frame.increment == 1 && lastIncrementOfStep
                                ? std::string()
                                : "." + std::to_string(frame.increment)) +
                           ".vtu";
  writeVtu(path, file, *frame.displacement, frame.velocity, frame.reaction,
           nonlinearIn(_model, *_step));
  const bool first = _series.entries().empty();
  addFrame(_series, frame.time, baseName(path));
  if (first) {
    announce(_series.path());
  }
}

void OutputManager::writeModes(const std::vector<ModeShape> &modes, double time)
{
  const model::Step &step = currentStep("writeModes");
  if (step.procedure != model::Procedure::Frequency) {
    throw std::logic_error("OutputManager::writeModes outside a *FREQUENCY step");
  }
  std::vector<std::pair<int, double>> table;
  for (const ModeShape &mode : modes) {
    if (mode.shape == nullptr) {
      throw std::logic_error("OutputManager::writeModes: mode " + std::to_string(mode.number) +
                             " has no shape");
    }
    table.emplace_back(mode.number, mode.eigenvalue);
  }
  dat().eigenvalues(table);
  if (!_frequencies) {
    const std::string path = _job + ".frequencies.csv";
    _frequencies = std::make_unique<FrequencyTable>(path, _resumed.count(baseName(path)) != 0);
    announce(_frequencies->path());
  }
  _frequencies->write(table);

  const std::vector<model::OutputRequest> &active = requests(_model, *_step);
  FileContent file;
  bool print = false;
  for (const model::OutputRequest &request : active) {
    print = print || request.kind == model::OutputRequest::Kind::NodePrint;
    if (request.kind == model::OutputRequest::Kind::NodeFile) {
      file.any = true;
      file.reaction = file.reaction || has(request, "RF");
    } else if (request.kind == model::OutputRequest::Kind::ElementFile) {
      file.any = true;
      file.stress = file.stress || has(request, "S");
      file.strain = file.strain || has(request, "E");
    }
  }
  const std::string prefix = _job + "." + std::to_string(*_step + 1);
  for (const ModeShape &mode : modes) {
    if (print) {
      dat().modeHeader(mode.number);
      for (const model::OutputRequest &request : active) {
        if (request.kind == model::OutputRequest::Kind::NodePrint) {
          printNodes(request, time, *mode.shape, nullptr, mode.reaction, false);
        }
      }
    }
    if (file.any) {
      const std::string path = prefix + ".mode" + std::to_string(mode.number) + ".vtu";
      writeVtu(path, file, *mode.shape, nullptr, mode.reaction, false); // modes: small strain
      auto it = _modeSeries.find(*_step);
      if (it == _modeSeries.end()) {
        it = _modeSeries.emplace(*_step, PvdSeries(prefix + ".modes.pvd")).first;
        announce(it->second.path());
      }
      addFrame(it->second, mode.number, baseName(path));
    }
  }
}

} // namespace couplet::solid::output
