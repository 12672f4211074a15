#include "sph/vtp_writer.hpp"

#include <bit>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string_view>

#include "sph/atomic_file.hpp"
#include "sph/xml_escape.hpp"

namespace sph {

// The file declares byte_order="LittleEndian" and we dump memory as is.
static_assert(std::endian::native == std::endian::little, "VTP writer assumes little-endian");

namespace {

constexpr char kBase64Alphabet[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void append_base64(std::string& out, std::span<const std::byte> bytes) {
  const auto byte = [&](std::size_t i) { return std::to_integer<std::uint32_t>(bytes[i]); };
  const std::size_t n = bytes.size();
  out.reserve(out.size() + (n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += kBase64Alphabet[v >> 18 & 63];
    out += kBase64Alphabet[v >> 12 & 63];
    out += kBase64Alphabet[v >> 6 & 63];
    out += kBase64Alphabet[v & 63];
  }
  if (const std::size_t rest = n - i; rest > 0) {
    const std::uint32_t v = byte(i) << 16 | (rest == 2 ? byte(i + 1) << 8 : 0);
    out += kBase64Alphabet[v >> 18 & 63];
    out += kBase64Alphabet[v >> 12 & 63];
    out += rest == 2 ? kBase64Alphabet[v >> 6 & 63] : '=';
    out += '=';
  }
}

// VTK decodes header and payload as one base64 stream, so they are encoded together (encoding
// them separately would put '=' padding in the middle of the stream).
template <class T>
void append_data_array(std::string& xml, std::string_view type, std::string_view name,
                       int components, const std::vector<T>& values) {
  xml += "        <DataArray type=\"";
  xml += type;
  xml += "\" Name=\"" + xml_escape(name) + "\" NumberOfComponents=\"" + std::to_string(components) +
         "\" format=\"binary\">\n          ";
  const std::uint64_t payload = values.size() * sizeof(T);
  std::vector<std::byte> block(sizeof payload + payload);
  std::memcpy(block.data(), &payload, sizeof payload);
  if (payload > 0) std::memcpy(block.data() + sizeof payload, values.data(), payload);
  append_base64(xml, block);
  xml += "\n        </DataArray>\n";
}

void check(const VtpPolyData& data) {
  if (data.points.size() % 3 != 0)
    throw std::invalid_argument("vtp: points must hold 3 coordinates per point");
  const std::size_t n = data.size();
  if (!data.ids.empty() && data.ids.size() != n)
    throw std::invalid_argument("vtp: ids size does not match the number of points");
  std::set<std::string_view> names;
  if (!data.ids.empty()) names.insert("id");
  for (const auto& a : data.arrays) {
    if (a.components < 1)
      throw std::invalid_argument("vtp: array '" + a.name + "' has no components");
    if (a.values.size() != n * static_cast<std::size_t>(a.components))
      throw std::invalid_argument("vtp: array '" + a.name + "' size does not match points");
    if (!names.insert(a.name).second)
      throw std::invalid_argument("vtp: duplicate array name '" + a.name + "'");
  }
}

}  // namespace

std::string base64_encode(std::span<const std::byte> bytes) {
  std::string out;
  append_base64(out, bytes);
  return out;
}

std::string vtp_document(const VtpPolyData& data) {
  check(data);
  const std::string n = std::to_string(data.size());
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml +=
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  xml += "  <PolyData>\n";
  xml += "    <Piece NumberOfPoints=\"" + n + "\" NumberOfVerts=\"" + n +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";

  xml += "      <PointData>\n";
  for (const auto& a : data.arrays)
    append_data_array(xml, "Float64", a.name, a.components, a.values);
  if (!data.ids.empty()) append_data_array(xml, "UInt64", "id", 1, data.ids);
  xml += "      </PointData>\n";

  xml += "      <Points>\n";
  append_data_array(xml, "Float64", "Points", 3, data.points);
  xml += "      </Points>\n";

  // One vertex cell per point, or ParaView shows nothing in the default Surface representation.
  std::vector<std::int64_t> connectivity(data.size());
  std::vector<std::int64_t> offsets(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  xml += "      <Verts>\n";
  append_data_array(xml, "Int64", "connectivity", 1, connectivity);
  append_data_array(xml, "Int64", "offsets", 1, offsets);
  xml += "      </Verts>\n";

  xml += "    </Piece>\n";
  xml += "  </PolyData>\n";
  xml += "</VTKFile>\n";
  return xml;
}

template <int D>
VtpPolyData to_vtp_polydata(const ParticleStorage<D>& particles) {
  const std::size_t n = particles.size();
  const auto pad3 = [n](const std::vector<Vec<D>>& v) {
    std::vector<double> out(3 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < D; ++c) out[3 * i + c] = v[i][c];
    return out;
  };

  VtpPolyData data;
  data.points = pad3(particles.vector("position"));
  for (const auto& name : particles.written_scalars())
    data.arrays.push_back({name, 1, particles.scalar(name)});
  for (const auto& name : particles.written_vectors())
    if (name != "position") data.arrays.push_back({name, 3, pad3(particles.vector(name))});
  data.ids = particles.ids();
  return data;
}

void write_vtp(const std::filesystem::path& file, const VtpPolyData& data) {
  write_file_atomically(file, vtp_document(data));
}

template <int D>
void write_vtp(const std::filesystem::path& file, const ParticleStorage<D>& particles) {
  write_vtp(file, to_vtp_polydata(particles));
}

template VtpPolyData to_vtp_polydata<2>(const ParticleStorage<2>&);
template VtpPolyData to_vtp_polydata<3>(const ParticleStorage<3>&);
template void write_vtp<2>(const std::filesystem::path&, const ParticleStorage<2>&);
template void write_vtp<3>(const std::filesystem::path&, const ParticleStorage<3>&);

}  // namespace sph
