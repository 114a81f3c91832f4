// SPDX-License-Identifier: LGPL-3.0-or-later
#include "adapter/AdapterConfig.hpp"

#include "adapter/AdapterError.hpp"
#include "common/Suggest.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

namespace couplet::adapter {

namespace {

using common::joinNames;
using common::suggest;

/// Reads one adapter file, remembering it for the messages.
class Reader {
public:
  explicit Reader(std::string file) : _file(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node &at, const std::string &what) const
  {
    const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw AdapterError(_file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
  }
  std::string where(const YAML::Node &at) const
  {
    return _file + ":" + std::to_string(at.Mark().line + 1);
  }

  /// The keys of @p map, each checked against @p allowed.
  void checkKeys(const YAML::Node &map, const std::vector<std::string> &allowed, const std::string &what) const
  {
    if (!map.IsMap())
      fail(map, what + " must be a map of keys (" + joinNames(allowed) + ")");
    for (const auto &entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(entry.first, "unknown key '" + key + "' in " + what + suggest(key, allowed, "the keys are: " + joinNames(allowed)));
    }
  }

  std::string text(const YAML::Node &map, const std::string &key, const std::string &what) const
  {
    const YAML::Node node = map[key];
    // A missing key of a const node is a zombie: only IsDefined() may be asked of it.
    if (!node.IsDefined() || !node.IsScalar() || node.Scalar().empty())
      fail(node.IsDefined() ? node : map, "'" + key + "' of " + what + " must be a name, e.g. `" + key + ": " +
                                              example(key) + "`");
    return node.Scalar();
  }

  std::vector<DataConfig> data(const YAML::Node &entry, const std::string &key) const
  {
    std::vector<DataConfig> result;
    const YAML::Node node = entry[key];
    if (!node.IsDefined() || node.IsNull())
      return result;
    std::vector<YAML::Node> names;
    if (node.IsScalar())
      names.push_back(node);
    else if (node.IsSequence())
      for (const auto &n : node)
        names.push_back(n);
    else
      fail(node, "'" + key + "' must be a data name or a list of them, e.g. `" + key + ": [Force]`");
    for (const YAML::Node &n : names) {
      if (!n.IsScalar() || n.Scalar().empty())
        fail(n, "'" + key + "' lists data names (Force, Stress, Displacement, DisplacementDelta, or a name "
                "starting with one of them)");
      result.push_back({n.Scalar(), kindOf(n)});
    }
    return result;
  }

  DataKind kindOf(const YAML::Node &name) const
  {
    // Longest prefix first: DisplacementDelta before Displacement.
    static const std::vector<std::pair<std::string, DataKind>> kinds{{"DisplacementDelta", DataKind::DisplacementDelta},
                                                                     {"Displacement", DataKind::Displacement},
                                                                     {"Stress", DataKind::Stress},
                                                                     {"Force", DataKind::Force}};
    const std::string &n = name.Scalar();
    for (const auto &[prefix, kind] : kinds)
      if (n.compare(0, prefix.size(), prefix) == 0)
        return kind;
    fail(name, "data '" + n + "': the adapters exchange Force, Stress, Displacement and DisplacementDelta; name the "
                              "data after what it is (the name must start with one of these, as in the preCICE "
                              "adapters), e.g. `Force` or `Displacement-Flap`");
  }

  Location location(const YAML::Node &entry) const
  {
    const YAML::Node node = entry["location"];
    if (!node.IsDefined())
      fail(entry, "the interface has no 'location'; add `location: face-centres` (one vertex per face, e.g. to "
                  "write Force or Stress) or `location: points` (one vertex per point or node, e.g. to read "
                  "Displacement)");
    static const std::vector<std::pair<std::string, Location>> words{
        {"face-centres", Location::FaceCentres}, {"face-centers", Location::FaceCentres},
        {"faceCenters", Location::FaceCentres},  {"points", Location::Points},
        {"nodes", Location::Points},             {"faceNodes", Location::Points}};
    std::vector<std::string> names;
    for (const auto &[w, l] : words) {
      names.push_back(w);
      if (node.IsScalar() && node.Scalar() == w)
        return l;
    }
    const std::string given = node.IsScalar() ? node.Scalar() : std::string("(not a word)");
    fail(node, "location '" + given + "' is not one of " + joinNames(names) +
                   suggest(given, names, "use face-centres or points"));
  }

  InterfaceConfig interface(const YAML::Node &entry) const
  {
    checkKeys(entry, {"mesh", "nodes-mesh", "faces-mesh", "patch", "location", "read-data", "write-data"},
              "an interface");
    InterfaceConfig c;
    c.where = where(entry);
    const int meshes = int(entry["mesh"].IsDefined()) + int(entry["nodes-mesh"].IsDefined()) +
                       int(entry["faces-mesh"].IsDefined());
    if (meshes != 1)
      fail(entry, "an interface names exactly one coupling mesh: `mesh: NAME` with `location:`, or `nodes-mesh: "
                  "NAME` (vertices at the points) or `faces-mesh: NAME` (at the face centres)");
    if (entry["mesh"].IsDefined()) {
      c.mesh = text(entry, "mesh", "the interface");
      c.location = location(entry);
    } else {
      if (entry["location"].IsDefined())
        fail(entry["location"], "'location' goes with `mesh:`; nodes-mesh and faces-mesh already say where the "
                                "vertices are");
      const bool nodes = entry["nodes-mesh"].IsDefined();
      c.mesh = text(entry, nodes ? "nodes-mesh" : "faces-mesh", "the interface");
      c.location = nodes ? Location::Points : Location::FaceCentres;
    }
    c.patch = text(entry, "patch", "the interface");
    c.read = data(entry, "read-data");
    c.write = data(entry, "write-data");
    if (c.read.empty() && c.write.empty())
      fail(entry, "interface '" + c.mesh + "' reads and writes nothing; add `read-data: [...]` or `write-data: [...]`");
    return c;
  }

  [[noreturn]] void needsInterfaces(const std::string &participant, const YAML::Node &at) const
  {
    fail(at, "participant '" + participant + "' needs a list of interfaces, e.g.\n  interfaces:\n    - mesh: " +
                 participant + "-Mesh\n      patch: flap\n      location: points\n      read-data: [Displacement]");
  }

  static std::string example(const std::string &key)
  {
    if (key == "participant") return "Fluid";
    if (key == "patch") return "flap";
    return "Fluid-Mesh";
  }

  const std::string &file() const { return _file; }

private:
  std::string _file;
};

} // namespace

const char *kindName(DataKind kind)
{
  switch (kind) {
  case DataKind::Force: return "Force";
  case DataKind::Stress: return "Stress";
  case DataKind::Displacement: return "Displacement";
  case DataKind::DisplacementDelta: return "DisplacementDelta";
  }
  return "?";
}

const char *locationName(Location location)
{
  return location == Location::FaceCentres ? "face-centres" : "points";
}

AdapterConfig readAdapterConfig(const std::string &file, const std::optional<std::string> &couplingConfig)
{
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile &) {
    throw AdapterError("cannot open the adapter file '" + file + "': check the path after --adapter");
  } catch (const YAML::Exception &e) {
    throw AdapterError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  Reader r(file);
  if (!root.IsMap())
    throw AdapterError(file + ": an adapter file is a map with participant, coupling-config and interfaces (see "
                              "docs/adapter-guide.md)");
  r.checkKeys(root, {"participant", "participants", "coupling-config", "precice-config-file", "interfaces"},
              "the adapter file");
  AdapterConfig c;
  c.file = file;

  // The participant and its interfaces: `participant:` + `interfaces:`, or the CalculiX
  // adapter's `participants: NAME: interfaces:` (one entry, or the one `participant:` names).
  YAML::Node interfaces;
  if (root["participants"].IsDefined()) {
    const YAML::Node all = root["participants"];
    if (root["interfaces"].IsDefined())
      r.fail(root["interfaces"], "'interfaces' goes either at the top (with `participant:`) or under "
                                 "`participants: NAME:`, not both");
    if (!all.IsMap() || all.size() == 0)
      r.fail(all, "'participants' must map participant names to their interfaces, e.g. `participants: {Solid: "
                  "{interfaces: [...]}}`");
    std::vector<std::string> names;
    for (const auto &p : all)
      names.push_back(p.first.as<std::string>());
    if (root["participant"].IsDefined()) {
      c.participant = r.text(root, "participant", "the adapter file");
      if (!all[c.participant].IsDefined())
        r.fail(root["participant"], "participant '" + c.participant + "' is not under 'participants'" +
                                        suggest(c.participant, names, "they are: " + joinNames(names)));
    } else if (names.size() == 1) {
      c.participant = names.front();
    } else {
      r.fail(all, "'participants' lists " + joinNames(names) + "; say which one this solver is with `participant: " +
                      names.front() + "`");
    }
    const YAML::Node mine = all[c.participant];
    r.checkKeys(mine, {"interfaces"}, "participant '" + c.participant + "'");
    // mine is const: assigning its missing key would throw, so check first.
    if (!mine["interfaces"].IsDefined())
      r.needsInterfaces(c.participant, mine);
    interfaces = mine["interfaces"];
  } else {
    c.participant = r.text(root, "participant", "the adapter file");
    interfaces = root["interfaces"];
  }
  if (!interfaces.IsDefined() || !interfaces.IsSequence() || interfaces.size() == 0)
    r.needsInterfaces(c.participant, interfaces.IsDefined() ? interfaces : root);
  std::set<std::string> meshes;
  for (const auto &entry : interfaces) {
    InterfaceConfig i = r.interface(entry);
    if (!meshes.insert(i.mesh).second)
      r.fail(entry, "mesh '" + i.mesh + "' is named by two interfaces; give each interface its own coupling mesh");
    c.interfaces.push_back(std::move(i));
  }

  // The coupling configuration, relative to the adapter file.
  if (couplingConfig) {
    c.couplingConfig = *couplingConfig;
  } else {
    if (root["coupling-config"].IsDefined() && root["precice-config-file"].IsDefined())
      r.fail(root["precice-config-file"], "give the coupling configuration once: coupling-config or "
                                          "precice-config-file");
    const std::string key = root["precice-config-file"].IsDefined() ? "precice-config-file" : "coupling-config";
    if (!root[key].IsDefined())
      r.fail(root, "the adapter file names no coupling configuration; add `coupling-config: ../couplet-config.xml`");
    const std::filesystem::path path(r.text(root, key, "the adapter file"));
    c.couplingConfig =
        (path.is_absolute() ? path : std::filesystem::path(file).parent_path() / path).lexically_normal().string();
  }
  return c;
}

} // namespace couplet::adapter
