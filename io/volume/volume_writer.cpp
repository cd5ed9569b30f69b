#include "io/volume/volume_writer.h"

#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/volume/nifti_header.h"

#include <Eigen/Geometry>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pf {

namespace {

constexpr std::size_t kHeaderBytes = 348;
constexpr std::size_t kVoxelOffset = 352;  // header plus the 4-byte "no extensions" marker

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

// Little-endian fields at fixed offsets, whatever the host's byte order.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<unsigned char>& bytes) : bytes_(bytes) {}
  template <typename T>
  void put(std::size_t offset, T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    const std::uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    if (first == 0) std::reverse(raw, raw + sizeof(T));
    std::memcpy(bytes_.data() + offset, raw, sizeof(T));
  }

 private:
  std::vector<unsigned char>& bytes_;
};

struct VoxelType {
  std::int16_t datatype, bitpix;
};

VoxelType smallest_exact_type(const std::vector<float>& voxels) {
  bool integral = true;
  float low = 0.0f, high = 0.0f;
  for (const float value : voxels) {
    if (!std::isfinite(value) || value != std::round(value)) {
      integral = false;
      break;
    }
    low = std::min(low, value);
    high = std::max(high, value);
  }
  if (integral && low >= 0.0f && high <= 255.0f) return {2, 8};
  if (integral && low >= -32768.0f && high <= 32767.0f) return {4, 16};
  return {16, 32};
}

std::vector<unsigned char> gzip(const std::vector<unsigned char>& data, const std::string& path) {
  z_stream stream{};
  if (deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
      Z_OK)
    throw FileError(path, "cannot start gzip compression");
  std::vector<unsigned char> out(deflateBound(&stream, data.size()));
  stream.next_in = const_cast<unsigned char*>(data.data());
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = out.data();
  stream.avail_out = static_cast<uInt>(out.size());
  const int result = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (result != Z_STREAM_END) throw FileError(path, "gzip compression failed");
  return out;
}

}  // namespace

void write_volume(const std::string& path, const Volume& volume) {
  const bool compressed = ends_with(path, ".nii.gz");
  if (!compressed && !ends_with(path, ".nii"))
    throw FileError(path, "volumes are written as NIfTI: the name must end in .nii or .nii.gz");
  const std::size_t count = static_cast<std::size_t>(std::max(volume.size[0], 0)) *
                            std::max(volume.size[1], 0) * std::max(volume.size[2], 0);
  if (count == 0 || volume.voxels.size() != count)
    throw FileError(path,
                    "the volume to write is empty or its voxel count does not match its size");
  if (volume.size[0] > 32767 || volume.size[1] > 32767 || volume.size[2] > 32767)
    throw FileError(path, "NIfTI-1 holds at most 32767 voxels along an axis");

  // Our LPS matrix as NIfTI's RAS (ras_to_lps is its own inverse).
  const Eigen::Matrix4d ras = nifti::ras_to_lps(volume.voxel_to_lps);
  const Eigen::Matrix3d linear = ras.topLeftCorner<3, 3>();
  const Eigen::Vector3d spacing = linear.colwise().norm();
  if (!linear.allFinite() || spacing.minCoeff() <= 0.0)
    throw FileError(path, "the volume's voxel-to-LPS matrix is singular or not finite");
  Eigen::Matrix3d rotation = linear * spacing.cwiseInverse().asDiagonal();
  if (!(rotation.transpose() * rotation).isIdentity(1e-6))
    throw FileError(path,
                    "the voxel grid is sheared (its axes are not orthogonal); NIfTI's "
                    "qform cannot store it");
  // A left-handed grid is a proper rotation with the third axis flipped (qfac = -1).
  const double qfac = rotation.determinant() < 0 ? -1.0 : 1.0;
  rotation.col(2) *= qfac;
  Eigen::Quaterniond quaternion(rotation);
  if (quaternion.w() < 0) quaternion.coeffs() *= -1.0;

  const VoxelType type = smallest_exact_type(volume.voxels);
  std::vector<unsigned char> bytes(kVoxelOffset + count * (type.bitpix / 8), 0);
  ByteWriter out(bytes);
  out.put<std::int32_t>(0, static_cast<std::int32_t>(kHeaderBytes));
  const std::int16_t dim[8] = {3,
                               static_cast<std::int16_t>(volume.size[0]),
                               static_cast<std::int16_t>(volume.size[1]),
                               static_cast<std::int16_t>(volume.size[2]),
                               1,
                               1,
                               1,
                               1};
  for (int d = 0; d < 8; ++d) out.put<std::int16_t>(40 + 2 * d, dim[d]);
  out.put<std::int16_t>(70, type.datatype);
  out.put<std::int16_t>(72, type.bitpix);
  const float pixdim[8] = {static_cast<float>(qfac),
                           static_cast<float>(spacing.x()),
                           static_cast<float>(spacing.y()),
                           static_cast<float>(spacing.z()),
                           1.0f,
                           1.0f,
                           1.0f,
                           1.0f};
  for (int d = 0; d < 8; ++d) out.put<float>(76 + 4 * d, pixdim[d]);
  out.put<float>(108, static_cast<float>(kVoxelOffset));
  out.put<float>(112, 1.0f);  // scl_slope: values as stored
  bytes[123] = 2;             // xyzt_units: millimetres
  const char description[] = "PlasticFit";
  std::memcpy(bytes.data() + 148, description, sizeof description);
  out.put<std::int16_t>(252, 1);  // qform_code: scanner
  out.put<std::int16_t>(254, 1);  // sform_code: scanner
  out.put<float>(256, static_cast<float>(quaternion.x()));
  out.put<float>(260, static_cast<float>(quaternion.y()));
  out.put<float>(264, static_cast<float>(quaternion.z()));
  for (int r = 0; r < 3; ++r) {
    out.put<float>(268 + 4 * r, static_cast<float>(ras(r, 3)));
    for (int c = 0; c < 4; ++c) out.put<float>(280 + 16 * r + 4 * c, static_cast<float>(ras(r, c)));
  }
  std::memcpy(bytes.data() + 344, "n+1", 4);

  for (std::size_t v = 0; v < count; ++v) {
    const float value = volume.voxels[v];
    const std::size_t at = kVoxelOffset + v * (type.bitpix / 8);
    if (type.datatype == 2) {
      bytes[at] = static_cast<unsigned char>(value);
    } else if (type.datatype == 4) {
      out.put<std::int16_t>(at, static_cast<std::int16_t>(value));
    } else {
      out.put<float>(at, value);
    }
  }
  const std::vector<unsigned char> file = compressed ? gzip(bytes, path) : bytes;
  write_file_atomically(path, [&](std::ostream& stream) {
    stream.write(reinterpret_cast<const char*>(file.data()),
                 static_cast<std::streamsize>(file.size()));
  });
}

}  // namespace pf
