// SPDX-License-Identifier: LGPL-3.0-or-later
#include "config/CaseValidator.hpp"

#include "config/CaseNode.hpp"
#include "common/Suggest.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace couplet::fluid::config {

using couplet::common::didYouMean;
using couplet::common::joinNames;
using couplet::common::suggest;
namespace {

/// Where a value is: its dotted path and the line of its key.
struct Place {
  std::string path; ///< "" for the whole file
  SourceLine where;
  std::string key;  ///< the key as written (a patch name for the entries of a map)
  std::string quoted() const { return "'" + path + "'"; }
};

std::string number(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

/// The doc string up to its first full stop, for messages.
std::string firstSentence(const std::string &doc)
{
  const std::size_t end = doc.find(". ");
  std::string s = end == std::string::npos ? doc : doc.substr(0, end + 1);
  if (!s.empty() && s.back() == '.')
    s.pop_back();
  return s;
}

bool inRange(double v, const Range &r)
{
  if (r.lower && (r.lower->inclusive ? v < r.lower->value : v <= r.lower->value))
    return false;
  if (r.upper && (r.upper->inclusive ? v > r.upper->value : v >= r.upper->value))
    return false;
  return true;
}

class Validator {
public:
  Validator(std::string file, std::map<std::string, SourceLine> &lines) : _file(std::move(file)), _lines(lines) {}

  void check(const YAML::Node &node, const KeySpec &spec, const Place &at)
  {
    const SourceLine valueLine{_file, lineOf(node, at.where.line)};
    auto fail = [&](const std::string &what) {
      throw FluidError(valueLine, what + "; write e.g. `" + at.key + ": " + spec.snippetValue() + "`");
    };
    switch (spec.kind) {
    case ValueKind::Real:
    case ValueKind::Integer: {
      const bool whole = spec.kind == ValueKind::Integer;
      std::optional<double> v;
      if (whole) {
        if (const auto i = asInteger(node))
          v = *i;
      } else {
        v = asReal(node);
      }
      const std::string range = spec.range.lower || spec.range.upper ? " " + rangeOnly(spec.range) : "";
      if (!v)
        fail(at.quoted() + " must be " + (whole ? "a whole number" : "a number") + range + ", not " + render(node));
      if (!inRange(*v, spec.range))
        fail(at.quoted() + " is " + number(*v) + ", but it must be" + range);
      return;
    }
    case ValueKind::Boolean:
      if (!asBoolean(node))
        fail(at.quoted() + " must be true or false, not " + render(node));
      return;
    case ValueKind::Path:
      if (!asScalar(node))
        fail(at.quoted() + " must be a path, not " + render(node));
      return;
    case ValueKind::Word: {
      const auto w = asScalar(node);
      if (!w)
        fail(at.quoted() + " must be one of " + joinNames(spec.wordNames()) + ", not " + render(node));
      if (!spec.word(*w))
        fail(at.quoted() + " is '" + *w + "', which is not known" +
             suggest(*w, spec.wordNames(), "it must be one of: " + joinNames(spec.wordNames())));
      return;
    }
    case ValueKind::Vector: {
      const auto v = asVector(node);
      if (!v)
        fail(at.quoted() + " must be a vector of 3 numbers [x, y, z], not " + render(node));
      if (spec.range.unit && v->norm() == 0.0)
        fail(at.quoted() + " is [0, 0, 0], but it gives a direction: it must be non-zero");
      return;
    }
    case ValueKind::NameList: {
      const auto names = asNames(node);
      if (!names)
        fail(at.quoted() + " must be a list of names [a, b], not " + render(node));
      if (names->empty())
        fail(at.quoted() + " is an empty list; name at least one patch");
      std::set<std::string> seen;
      for (const std::string &n : *names)
        if (!seen.insert(n).second)
          fail(at.quoted() + " names '" + n + "' twice; name each patch once");
      return;
    }
    case ValueKind::Section:
      checkSection(node, spec, at, valueLine);
      return;
    case ValueKind::Map:
      checkMap(node, spec, at, valueLine);
      return;
    case ValueKind::Typed:
      checkTyped(node, spec, at, valueLine);
      return;
    }
  }

private:
  static std::string rangeOnly(const Range &r)
  {
    Range plain = r;
    plain.above.clear();
    plain.unit = false;
    return plain.text();
  }

  /// "in 'pimple'" or "at the top level of the case file".
  static std::string owner(const Place &at)
  {
    return at.path.empty() ? "at the top level of the case file" : "in " + at.quoted();
  }

  std::string childPath(const Place &at, const std::string &key) const
  {
    return at.path.empty() ? key : at.path + "." + key;
  }

  /// Entries of a map with scalar keys, each once; records their lines.
  std::vector<MapEntry> entriesOf(const YAML::Node &node, const Place &at)
  {
    std::vector<MapEntry> entries = mapEntries(node, _file);
    std::map<std::string, int> seen;
    for (const MapEntry &e : entries) {
      if (!e.scalarKey)
        throw FluidError(e.where, "the key " + e.key + " " + owner(at) + " is not a name; keys are plain words");
      const auto [it, fresh] = seen.emplace(e.key, e.where.line);
      if (!fresh)
        throw FluidError(e.where, "the key '" + e.key + "' is given twice " + owner(at) + " (lines " +
                                      std::to_string(it->second) + " and " + std::to_string(e.where.line) +
                                      "); keep one of them");
      _lines[childPath(at, e.key)] = e.where;
    }
    return entries;
  }

  /// The keys of a Section or of a Typed entry's type: unknown, required, "greater than".
  void checkKeys(const std::vector<MapEntry> &entries, const std::vector<KeySpec> &keys, const Place &at,
                 const std::string &ownerText, const std::string &skip = "")
  {
    std::vector<std::string> names;
    for (const KeySpec &k : keys)
      names.push_back(k.name);
    if (!skip.empty())
      names.insert(names.begin(), skip);
    for (const MapEntry &e : entries) {
      if (e.key == skip)
        continue;
      const KeySpec *spec = nullptr;
      for (const KeySpec &k : keys)
        if (k.name == e.key)
          spec = &k;
      if (!spec) {
        const std::string close = didYouMean(e.key, names);
        throw FluidError(e.where, "unknown key '" + e.key + "' " + ownerText +
                                      (close.empty() ? "; remove it, or use one of the keys there: "
                                                     : close + " The keys there are: ") +
                                      joinNames(names));
      }
      check(e.value, *spec, Place{childPath(at, e.key), e.where, e.key});
    }
    auto find = [&](const std::string &key) -> const MapEntry * {
      for (const MapEntry &e : entries)
        if (e.key == key)
          return &e;
      return nullptr;
    };
    for (const KeySpec &k : keys)
      if (k.required && !find(k.name)) {
        const std::string where = at.path.empty() ? "the case file has no '" + k.name + "' section"
                                                  : at.quoted() + " has no '" + k.name + "'";
        throw FluidError(at.where, where + " (required: " + firstSentence(k.doc) + "); add `" + k.snippet() + "`");
      }
    for (const KeySpec &k : keys) {
      if (k.range.above.empty())
        continue;
      const KeySpec *sibling = nullptr;
      for (const KeySpec &s : keys)
        if (s.name == k.range.above)
          sibling = &s;
      const MapEntry *mine = find(k.name), *theirs = find(k.range.above);
      const auto value = [](const MapEntry *e, const KeySpec &s) {
        return e ? asReal(e->value) : (s.defaultValue.empty() ? std::nullopt : asReal(YAML::Load(s.defaultValue)));
      };
      const auto a = value(mine, k), b = sibling ? value(theirs, *sibling) : std::nullopt;
      if (a && b && !(*a > *b))
        throw FluidError(mine ? mine->where : at.where,
                         "'" + childPath(at, k.name) + "' is " + number(*a) + ", but it must be greater than '" +
                             childPath(at, k.range.above) + "' (" + number(*b) + (theirs ? "" : ", its default") +
                             "); write e.g. `" + k.name + ": " + number(*b + (*b == 0 ? 1 : std::abs(*b))) + "`");
    }
  }

  void checkSection(const YAML::Node &node, const KeySpec &spec, const Place &at, const SourceLine &valueLine)
  {
    if (node.IsScalar() && !spec.words.empty()) {
      const std::string &w = node.Scalar();
      if (!spec.word(w))
        throw FluidError(valueLine, at.quoted() + " is '" + w + "', which is not a shorthand" +
                                        suggest(w, spec.wordNames(), "write a map, e.g. `" + at.key + ": " +
                                                                         spec.snippetValue() + "`, or one of: " +
                                                                         joinNames(spec.wordNames())));
      return;
    }
    if (!node.IsMap() && !node.IsNull())
      throw FluidError(valueLine, (at.path.empty() ? "the case file" : at.quoted()) + " must be a map of keys (" +
                                      joinNames(spec.keyNames()) + "), not " + render(node) +
                                      (at.path.empty() ? "" : "; write e.g. `" + at.key + ": " + spec.snippetValue() + "`"));
    checkKeys(entriesOf(node, at), spec.keys, at, owner(at));
  }

  void checkMap(const YAML::Node &node, const KeySpec &spec, const Place &at, const SourceLine &valueLine)
  {
    if (!node.IsMap() && !node.IsNull())
      throw FluidError(valueLine, at.quoted() + " must be a map of " + spec.keys.front().name + " names, not " +
                                      render(node) + "; write e.g. `" + at.key + ": " + spec.snippetValue() + "`");
    for (const MapEntry &e : entriesOf(node, at))
      check(e.value, spec.keys.front(), Place{childPath(at, e.key), e.where, e.key});
  }

  void checkTyped(const YAML::Node &node, const KeySpec &spec, const Place &at, const SourceLine &valueLine)
  {
    const std::vector<std::string> types = spec.wordNames();
    auto typeOf = [&](const std::string &w, const SourceLine &line) -> const WordSpec & {
      const WordSpec *type = spec.word(w);
      if (!type)
        throw FluidError(line, at.quoted() + " has the type '" + w + "', which is not known" +
                                   suggest(w, types, "the types are: " + joinNames(types)));
      return *type;
    };
    if (node.IsScalar()) {
      const WordSpec &type = typeOf(node.Scalar(), valueLine);
      std::string needed;
      for (const KeySpec &p : type.parameters)
        if (p.required)
          needed += ", " + p.snippet();
      if (!needed.empty())
        throw FluidError(valueLine, at.quoted() + " of type '" + type.word + "' needs parameters; write `" +
                                        at.key + ": {type: " + type.word + needed + "}`");
      return;
    }
    if (!node.IsMap())
      throw FluidError(valueLine, at.quoted() + " must be a type (" + joinNames(types) +
                                      ") or a map {type: ..., ...}, not " + render(node) + "; write e.g. `" +
                                      at.key + ": " + spec.snippetValue() + "`");
    const std::vector<MapEntry> entries = entriesOf(node, at);
    const MapEntry *typeEntry = nullptr;
    for (const MapEntry &e : entries)
      if (e.key == "type")
        typeEntry = &e;
    if (!typeEntry)
      throw FluidError(valueLine, at.quoted() + " has no 'type'; add one of " + joinNames(types) + ", e.g. `" +
                                      at.key + ": {type: " + types.front() + ", ...}`");
    const auto word = asScalar(typeEntry->value);
    if (!word)
      throw FluidError(typeEntry->where, at.quoted() + ": 'type' must be one of " + joinNames(types) + ", not " +
                                             render(typeEntry->value));
    const WordSpec &type = typeOf(*word, typeEntry->where);
    checkKeys(entries, type.parameters, at,
              "in " + at.quoted() + " of type '" + type.word + "'" +
                  (type.parameters.empty() ? " (it takes no parameters: write `" + at.key + ": " + type.word + "`)"
                                           : ""),
              "type");
  }

  std::string _file;
  std::map<std::string, SourceLine> &_lines;
};

} // namespace

void CaseValidator::validate(const YAML::Node &root, const KeySpec &schema, const std::string &file,
                             std::map<std::string, SourceLine> &lines)
{
  const SourceLine start{file, 1};
  if (!root.IsDefined() || root.IsNull())
    throw FluidError(start, "the case file is empty; it needs at least the sections mesh, fluid, time and "
                            "boundary (see docs/fluid-case-reference.md), e.g. `mesh: {file: channel.msh}`");
  Validator(file, lines).check(root, schema, Place{"", start, ""});
}

} // namespace couplet::fluid::config
