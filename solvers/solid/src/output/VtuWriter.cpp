// SPDX-License-Identifier: LGPL-3.0-or-later
#include "output/VtuWriter.hpp"

#include "output/AtomicFile.hpp"

#include <cstdint>
#include <cstring>
#include <ostream>

namespace couplet::solid::output {
namespace {

/// Standard base64 (RFC 4648) with padding.
std::string base64(const std::vector<unsigned char> &bytes)
{
  static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = bytes[i] << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

bool littleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// The data arrays of one file, ASCII inline or collected for the appended section.
class Arrays {
public:
  Arrays(std::ostream &out, VtuFormat format) : _out(out), _format(format) {}

  /// Opens a DataArray element with the given attributes and values of type T
  /// (written as @p vtkType).
  template <typename T>
  void add(const std::string &attributes, const char *vtkType, const std::vector<T> &values,
           int perLine)
  {
    _out << "        <DataArray type=\"" << vtkType << "\" " << attributes;
    if (_format == VtuFormat::AppendedBase64) {
      // One block per array: a UInt32 byte count, then the data, base64-encoded together.
      const std::uint32_t size = static_cast<std::uint32_t>(values.size() * sizeof(T));
      std::vector<unsigned char> bytes(sizeof size + size);
      std::memcpy(bytes.data(), &size, sizeof size);
      if (size > 0) {
        std::memcpy(bytes.data() + sizeof size, values.data(), size);
      }
      _out << " format=\"appended\" offset=\"" << _appended.size() << "\"/>\n";
      _appended += base64(bytes);
      return;
    }
    _out << " format=\"ascii\">\n";
    for (std::size_t i = 0; i < values.size(); ++i) {
      _out << (i % static_cast<std::size_t>(perLine) == 0 ? "          " : " ");
      if constexpr (sizeof(T) == 1) {
        _out << static_cast<int>(values[i]);
      } else {
        _out << values[i];
      }
      if ((i + 1) % static_cast<std::size_t>(perLine) == 0 || i + 1 == values.size()) {
        _out << "\n";
      }
    }
    _out << "        </DataArray>\n";
  }

  void finish()
  {
    if (_format == VtuFormat::AppendedBase64) {
      _out << "  <AppendedData encoding=\"base64\">\n   _" << _appended << "\n  </AppendedData>\n";
    }
  }

private:
  std::ostream &_out;
  VtuFormat _format;
  std::string _appended;
};

std::string arrayAttributes(const PointArray &a)
{
  std::string s = "Name=\"" + a.name + "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"";
  for (std::size_t c = 0; c < a.componentNames.size(); ++c) {
    s += " ComponentName" + std::to_string(c) + "=\"" + a.componentNames[c] + "\"";
  }
  return s;
}

} // namespace

VtuWriter::VtuWriter(const model::Model &model, VtuFormat format) : _model(model), _format(format) {}

int VtuWriter::cellType(model::ElementType type)
{
  switch (type) {
  case model::ElementType::C3D4: return 10;
  case model::ElementType::C3D10: return 24;
  case model::ElementType::C3D8:
  case model::ElementType::C3D8I: return 12;
  case model::ElementType::C3D20:
  case model::ElementType::C3D20R: return 25;
  }
  return 0;
}

void VtuWriter::write(const std::string &path, const std::vector<PointArray> &arrays) const
{
  const std::size_t n = _model.nodes.size();
  AtomicFile file(path);
  std::ofstream &out = file.stream();
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\""
      << (littleEndian() ? "LittleEndian" : "BigEndian") << "\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << _model.elements.size()
      << "\">\n";
  Arrays data(out, _format);

  out << "      <PointData>\n";
  for (const PointArray &a : arrays) {
    const std::size_t count = n * static_cast<std::size_t>(a.components);
    data.add(arrayAttributes(a), "Float64", std::vector<double>(a.values, a.values + count),
             a.components);
  }
  std::vector<std::int32_t> ids;
  ids.reserve(n);
  for (const model::Node &node : _model.nodes) {
    ids.push_back(node.id);
  }
  data.add("Name=\"node\"", "Int32", ids, 1);
  out << "      </PointData>\n      <CellData>\n";
  ids.clear();
  for (const model::Element &element : _model.elements) {
    ids.push_back(element.id);
  }
  data.add("Name=\"element\"", "Int32", ids, 1);
  out << "      </CellData>\n      <Points>\n";
  std::vector<double> x;
  x.reserve(3 * n);
  for (const model::Node &node : _model.nodes) {
    x.insert(x.end(), node.x.begin(), node.x.end());
  }
  data.add("NumberOfComponents=\"3\"", "Float64", x, 3);
  out << "      </Points>\n      <Cells>\n";
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  for (const model::Element &element : _model.elements) {
    for (int node : element.nodes) {
      connectivity.push_back(static_cast<std::int64_t>(_model.nodeIndex.at(node)));
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(static_cast<std::uint8_t>(cellType(element.type)));
  }
  data.add("Name=\"connectivity\"", "Int64", connectivity, 20);
  data.add("Name=\"offsets\"", "Int64", offsets, 1);
  data.add("Name=\"types\"", "UInt8", types, 1);
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  data.finish();
  out << "</VTKFile>\n";
  file.commit();
}

} // namespace couplet::solid::output
