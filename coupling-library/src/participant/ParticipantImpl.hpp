// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include <couplet/TimeBreakdown.hpp>
/// The implementation behind couplet::Participant: builds meshes, data, mappings, the
/// channel and the coupling scheme from the configuration structs, and checks the API
/// call order (Constructed -> Initialized -> Finalized).
#include "com/Channel.hpp"
#include "config/Configuration.hpp"
#include "coupling/CouplingScheme.hpp"
#include "mapping/Mapping.hpp"
#include "mesh/Mesh.hpp"
#include "participant/DataSlot.hpp"
#include "participant/ParticipantOutput.hpp"
#include "util/Logger.hpp"

#include <couplet/Participant.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace couplet {

class ParticipantImpl {
public:
  ParticipantImpl(std::string_view name, std::string_view configurationFile, int rank, int size);
  ~ParticipantImpl();

  void initialize();
  void advance(double dt);
  void finalize();

  int meshDimensions(std::string_view mesh) const;
  int dataDimensions(std::string_view mesh, std::string_view data) const;
  bool isCouplingOngoing() const;
  bool isTimeWindowComplete() const;
  double maxTimeStepSize() const;
  bool requiresInitialData();
  bool requiresWritingCheckpoint();
  bool requiresReadingCheckpoint();
  bool requiresMeshConnectivityFor(std::string_view mesh) const;

  int setMeshVertices(std::string_view mesh, const double *positions, std::size_t count);
  int meshVertexSize(std::string_view mesh) const;
  enum class CellKind { Edge, Triangle, Quad, Tetrahedron };
  void setCells(std::string_view mesh, const int *ids, std::size_t idCount, CellKind kind);

  void writeData(std::string_view mesh, std::string_view data, span<const VertexID> ids, span<const double> values);
  void readData(std::string_view mesh, std::string_view data, span<const VertexID> ids, double relativeReadTime,
                span<double> values) const;

  void setStartTime(double time);
  void writeCouplingState(std::string_view path) const;
  void readCouplingState(std::string_view path);
  TimeBreakdown timeBreakdown() const;

  /// Runs `action`; on couplet::Error tells the peer (if connected) before rethrowing.
  template <class F> auto guarded(F &&action) -> decltype(action());

private:
  /// Whether an exchange sends initial data: initialize="true", or every exchange of a run
  /// that starts later than t = 0 (setStartTime).
  bool initializes(const config::ExchangeConfig &exchange) const;
  enum class State { Constructed, Initialized, Finalized, Failed };
  struct MappingEntry {
    const config::MappingConfig *config;
    std::unique_ptr<mapping::Mapping> mapping;
  };

  void requireState(State state, const char *call) const;
  mesh::Mesh &providedMesh(std::string_view name, const char *call);
  const mesh::Mesh &anyMesh(std::string_view name, const char *call) const;
  participant::DataSlot &slot(const std::string &data, const std::string &mesh);
  const participant::DataSlot *findSlot(std::string_view data, std::string_view mesh) const;
  /// Throws for ids outside the mesh; true if they are consecutive.
  bool checkVertexIds(const mesh::Mesh &mesh, span<const VertexID> ids, const char *call) const;

  void connect();
  void exchangeMeshes();
  void createSlots();
  void computeMappings();
  void buildScheme();
  void storeWrittenSamples(double time);
  void mapReadData(double since);
  void setUpOutput();

  util::Logger _log{"participant::Participant"};
  std::string _name;
  config::Configuration _config;
  const config::ParticipantConfig *_me = nullptr;
  const config::CouplingSchemeConfig *_schemeConfig = nullptr;
  State _state = State::Constructed;
  std::optional<double> _startTime;  ///< a restarted run (setStartTime)
  std::vector<std::uint8_t> _couplingState;  ///< readCouplingState(), for the scheme

  std::map<std::string, std::unique_ptr<mesh::Mesh>, std::less<>> _meshes;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<participant::DataSlot>> _slots;
  std::vector<MappingEntry> _mappings;
  std::vector<std::unique_ptr<coupling::CouplingData>> _couplingData;
  std::unique_ptr<com::Channel> _channel;
  std::unique_ptr<coupling::CouplingScheme> _scheme;
  std::unique_ptr<participant::ParticipantOutput> _output;
  double _mappingSeconds = 0.0;
  TimeBreakdown _schemeTimes; ///< of the scheme, kept when finalize() releases it
};

template <class F> auto ParticipantImpl::guarded(F &&action) -> decltype(action()) {
  try {
    return action();
  } catch (const Error &error) {
    if (_channel) {
      _scheme.reset();
      _channel->sendAbort(error.what());
      _channel.reset();
      _state = State::Failed;
    }
    throw;
  }
}

} // namespace couplet
