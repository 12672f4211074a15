// VTK XML PolyData (.vtp) output of particle sets, for ParaView.
//
// Data is inline base64 ("binary" format, UInt64 byte-count header): exact doubles, about a third
// larger than raw, and a single self-contained file per body and output time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "sph/particle_storage.hpp"

namespace sph {

// One Float64 PointData array, point-major: values[i * components + c].
struct VtpArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

// Everything one .vtp file holds, already flattened to three components.
struct VtpPolyData {
  std::vector<double> points;      // x, y, z per point
  std::vector<VtpArray> arrays;    // written in this order
  std::vector<std::uint64_t> ids;  // empty, or one per point (array "id", UInt64)

  std::size_t size() const { return points.size() / 3; }
};

// Standard base64 (RFC 4648) with '=' padding, no line breaks.
std::string base64_encode(std::span<const std::byte> bytes);

// The complete XML text. Throws std::invalid_argument on inconsistent sizes or duplicate names.
std::string vtp_document(const VtpPolyData& data);

// Flattens a particle set: Points from "position" (z = 0 in 2D); every written scalar and vector
// (vectors padded to 3 components) except "position", which the Points already carry; the ids.
template <int D>
VtpPolyData to_vtp_polydata(const ParticleStorage<D>& particles);

// Both write atomically (see atomic_file.hpp) and create missing directories.
void write_vtp(const std::filesystem::path& file, const VtpPolyData& data);
template <int D>
void write_vtp(const std::filesystem::path& file, const ParticleStorage<D>& particles);

extern template VtpPolyData to_vtp_polydata<2>(const ParticleStorage<2>&);
extern template VtpPolyData to_vtp_polydata<3>(const ParticleStorage<3>&);
extern template void write_vtp<2>(const std::filesystem::path&, const ParticleStorage<2>&);
extern template void write_vtp<3>(const std::filesystem::path&, const ParticleStorage<3>&);

}  // namespace sph
