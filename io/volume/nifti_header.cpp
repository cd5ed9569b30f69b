#include "io/volume/nifti_header.h"

#include "io/file_error.h"

#include <Eigen/Geometry>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace pf::nifti {
namespace {

constexpr std::size_t kNifti1HeaderBytes = 348;
constexpr std::int32_t kNifti2HeaderBytes = 540;
// Relative tolerance on the cosine between sform columns: float storage gives ~1e-7.
constexpr double kOrthogonalityTolerance = 1e-4;
// Below this the sform and qform are the same transform written twice (float rounding).
constexpr double kAgreementToleranceMm = 1e-2;

// Reads fixed-offset fields of the header in the file's byte order.
class FieldReader {
 public:
  FieldReader(const unsigned char* bytes, bool swap) : bytes_(bytes), swap_(swap) {}

  std::int16_t int16(std::size_t offset) const { return value<std::int16_t>(offset); }
  std::int32_t int32(std::size_t offset) const { return value<std::int32_t>(offset); }
  double float32(std::size_t offset) const { return value<float>(offset); }

 private:
  template <typename T>
  T value(std::size_t offset) const {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes_ + offset, sizeof(T));
    if (swap_) std::reverse(raw, raw + sizeof(T));
    T result;
    std::memcpy(&result, raw, sizeof(T));
    return result;
  }
  const unsigned char* bytes_;
  bool swap_;
};

std::int32_t raw_int32(const unsigned char* bytes, bool swap) {
  return FieldReader(bytes, swap).int32(0);
}

bool host_is_big_endian() {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

const char* xform_code_name(int code) {
  switch (code) {
    case 1:
      return "scanner";
    case 2:
      return "aligned";
    case 3:
      return "Talairach";
    case 4:
      return "MNI 152";
    default:
      return "unknown";
  }
}

// The largest |cos| between two columns of the linear part; 1 when a column is zero.
double largest_column_cosine(const Eigen::Matrix3d& linear) {
  const Eigen::Vector3d norms = linear.colwise().norm();
  if (norms.minCoeff() <= 0.0) return 1.0;
  double worst = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      worst = std::max(worst, std::abs(linear.col(a).dot(linear.col(b))) / (norms[a] * norms[b]));
  return worst;
}

// How far apart two transforms put the corners of the voxel grid, in mm.
double corner_disagreement_mm(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b,
                              const std::array<int, 3>& size) {
  double worst = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector4d ijk(0, 0, 0, 1);
    for (int axis = 0; axis < 3; ++axis)
      if (corner & (1 << axis)) ijk[axis] = std::max(size[axis] - 1, 0);
    worst = std::max(worst, ((a - b) * ijk).head<3>().norm());
  }
  return worst;
}

double positive_or_one(double step) { return step > 0.0 ? step : 1.0; }

}  // namespace

Header parse_header(const unsigned char* bytes, std::size_t count, const std::string& path) {
  if (count < 4) throw FileError(path, "file is empty or too short for a NIfTI header");
  bool swap = false;
  if (raw_int32(bytes, false) != static_cast<std::int32_t>(kNifti1HeaderBytes)) {
    swap = true;
    if (raw_int32(bytes, true) != static_cast<std::int32_t>(kNifti1HeaderBytes)) {
      if (raw_int32(bytes, false) == kNifti2HeaderBytes ||
          raw_int32(bytes, true) == kNifti2HeaderBytes)
        throw FileError(path, "NIfTI-2 files are not supported (only NIfTI-1)");
      throw FileError(path, "not a NIfTI-1 file (the header size field is " +
                                std::to_string(raw_int32(bytes, false)) + ", expected 348)");
    }
  }
  if (count < kNifti1HeaderBytes)
    throw FileError(
        path, "file ends inside the NIfTI header (" + std::to_string(count) + " of 348 bytes)");
  const FieldReader field(bytes, swap);
  Header header;
  header.big_endian = host_is_big_endian() != swap;
  const char* magic = reinterpret_cast<const char*>(bytes + 344);
  header.analyze = std::memcmp(magic, "n+1", 4) != 0 && std::memcmp(magic, "ni1", 4) != 0;
  for (int d = 0; d < 8; ++d) header.dim[d] = field.int16(40 + 2 * d);
  header.datatype = field.int16(70);
  header.bitpix = field.int16(72);
  header.vox_offset = field.float32(108);
  for (int d = 0; d < 8; ++d) header.pixdim[d] = field.float32(76 + 4 * d);
  header.scl_slope = field.float32(112);
  header.scl_inter = field.float32(116);
  if (!header.analyze) {
    header.qform_code = field.int16(252);
    header.sform_code = field.int16(254);
    for (int c = 0; c < 3; ++c) {
      header.quatern_bcd[c] = field.float32(256 + 4 * c);
      header.qoffset[c] = field.float32(268 + 4 * c);
    }
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) header.srow(r, c) = field.float32(280 + 16 * r + 4 * c);
  }
  if (header.dim[0] < 1 || header.dim[0] > 7)
    throw FileError(path, "invalid NIfTI header: dim[0] = " + std::to_string(header.dim[0]) +
                              " (must be 1 to 7)");
  for (int d = 1; d <= header.dim[0]; ++d)
    if (header.dim[d] < 1)
      throw FileError(path, "invalid NIfTI header: dim[" + std::to_string(d) +
                                "] = " + std::to_string(header.dim[d]));
  // Where the voxels start, as a byte offset: a float in the header, so it may be anything.
  if (!(header.vox_offset >= 0.0 && header.vox_offset < 1e15))
    throw FileError(path, "invalid NIfTI header: vox_offset = " + format("%g", header.vox_offset));
  return header;
}

using GzFile = std::unique_ptr<gzFile_s, int (*)(gzFile)>;

// gzread reads uncompressed files unchanged, so one path serves .nii and .nii.gz.
GzFile open_nifti(const std::string& path) {
  GzFile file(gzopen(path.c_str(), "rb"), gzclose);
  if (!file) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  return file;
}

Header read_header(const std::string& path) {
  const GzFile file = open_nifti(path);
  unsigned char bytes[kNifti1HeaderBytes];
  const int count = gzread(file.get(), bytes, sizeof bytes);
  if (count < 0) {
    int code = 0;
    throw FileError(path, std::string("corrupt gzip data: ") + gzerror(file.get(), &code));
  }
  return parse_header(bytes, static_cast<std::size_t>(count), path);
}

void check_voxel_data_complete(const Header& header, const std::string& path) {
  const std::array<int, 3> size = volume_size(header, path);
  const double data_start = std::max(header.vox_offset, static_cast<double>(kNifti1HeaderBytes));
  const std::uint64_t needed =
      static_cast<std::uint64_t>(data_start) +
      static_cast<std::uint64_t>(size[0]) * size[1] * size[2] * ((header.bitpix + 7) / 8);
  const GzFile file = open_nifti(path);
  std::vector<unsigned char> chunk(1 << 18);
  std::uint64_t available = 0;
  int count = 0;
  while (available < needed &&
         (count = gzread(file.get(), chunk.data(), static_cast<unsigned>(chunk.size()))) > 0)
    available += static_cast<std::uint64_t>(count);
  if (count < 0) {
    int code = 0;
    throw FileError(path, std::string("corrupt gzip data: ") + gzerror(file.get(), &code));
  }
  if (available < needed)
    throw FileError(path, "truncated: the header announces " + std::to_string(needed) +
                              " bytes of header and voxels but the data ends after " +
                              std::to_string(available));
}

std::array<int, 3> volume_size(const Header& header, const std::string& path) {
  // Up to four sizes of up to 32767: their product needs 64 bits.
  long long volumes = 1;
  for (int d = 4; d <= header.dim[0]; ++d) volumes *= header.dim[d];
  if (volumes > 1)
    throw FileError(path, "holds " + std::to_string(volumes) + " volumes (a " +
                              std::to_string(header.dim[0]) +
                              "-D NIfTI, e.g. a time series); only 3-D scans can be read");
  std::array<int, 3> size{1, 1, 1};
  for (int d = 1; d <= std::min(header.dim[0], 3); ++d) size[d - 1] = header.dim[d];
  return size;
}

std::string pixel_type_name(const Header& header, const std::string& path) {
  switch (header.datatype) {
    case 2:
      return "uint8";
    case 4:
      return "int16";
    case 8:
      return "int32";
    case 16:
      return "float32";
    case 64:
      return "float64";
    case 256:
      return "int8";
    case 512:
      return "uint16";
    case 768:
      return "uint32";
    case 1024:
      return "int64";
    case 1280:
      return "uint64";
    default:
      throw FileError(path, "NIfTI datatype " + std::to_string(header.datatype) +
                                " is not a scalar type (RGB, complex and bit images are not read)");
  }
}

Eigen::Matrix4d qform_ras(const Header& header) {
  // As nifti1_io.c's nifti_quatern_to_mat44: a is recovered from b, c, d; a ~ 0 means 180°.
  Eigen::Vector3d bcd = header.quatern_bcd;
  double a = 1.0 - bcd.squaredNorm();
  if (a < 1e-7) {
    bcd.normalize();
    a = 0.0;
  } else {
    a = std::sqrt(a);
  }
  const Eigen::Matrix3d rotation =
      Eigen::Quaterniond(a, bcd.x(), bcd.y(), bcd.z()).toRotationMatrix();
  const double qfac = header.pixdim[0] < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d steps(positive_or_one(header.pixdim[1]), positive_or_one(header.pixdim[2]),
                              qfac * positive_or_one(header.pixdim[3]));
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation * steps.asDiagonal();
  m.topRightCorner<3, 1>() = header.qoffset;
  return m;
}

Eigen::Matrix4d sform_ras(const Header& header) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRows<3>() = header.srow;
  return m;
}

Eigen::Matrix4d ras_to_lps(const Eigen::Matrix4d& voxel_to_ras) {
  Eigen::Matrix4d m = voxel_to_ras;
  m.row(0) *= -1.0;
  m.row(1) *= -1.0;
  return m;
}

Geometry choose_voxel_to_lps(const Header& header, const std::string& path) {
  const std::array<int, 3> size = volume_size(header, path);
  const Eigen::Matrix4d sform = ras_to_lps(sform_ras(header));
  const Eigen::Matrix4d qform = ras_to_lps(qform_ras(header));
  const double sform_cosine = largest_column_cosine(sform.topLeftCorner<3, 3>());
  const bool sform_valid = header.sform_code > 0 && sform_cosine <= kOrthogonalityTolerance;
  const bool qform_valid = header.qform_code > 0;
  const std::string sform_label =
      std::string("sform (") + xform_code_name(header.sform_code) + " space)";
  const std::string qform_label =
      std::string("qform (") + xform_code_name(header.qform_code) + " space)";

  // A transform with NaN or infinity would place the scan nowhere: refuse it by name.
  const auto require_finite = [&](const Eigen::Matrix4d& transform, const std::string& label) {
    if (!transform.allFinite())
      throw FileError(path, "the NIfTI " + label + " holds numbers that are not finite");
  };
  Geometry geometry;
  if (sform_valid) {
    require_finite(sform, sform_label);
    geometry.voxel_to_lps = sform;
    if (qform_valid) {
      const double gap = corner_disagreement_mm(sform, qform, size);
      if (gap > kAgreementToleranceMm)
        geometry.warnings.push_back(
            "the NIfTI sform and qform disagree by up to " + format("%.3g", gap) +
            " mm at the volume's corners; using the " + sform_label + " as NIfTI recommends");
    }
    return geometry;
  }
  const std::string shear_reason =
      sform_cosine >= 1.0
          ? std::string("has a zero column")
          : "is sheared (its columns are not orthogonal: largest |cos| between columns " +
                format("%.3g", sform_cosine) + ", an angle of " +
                format("%.2f", std::acos(sform_cosine) * 180.0 / std::acos(-1.0)) + " degrees)";
  if (qform_valid) {
    require_finite(qform, qform_label);
    geometry.voxel_to_lps = qform;
    if (header.sform_code > 0)
      geometry.warnings.push_back("the NIfTI sform " + shear_reason +
                                  ", which a voxel grid cannot represent; using the " +
                                  qform_label);
    return geometry;
  }
  if (header.sform_code > 0)
    throw FileError(path, "no usable transform: the NIfTI sform " + shear_reason +
                              " and there is no qform (qform_code 0)");
  // NIfTI "method 1": the ANALYZE 7.5 scaling, read like nifti1_io.c does (RAS, no offset).
  const Eigen::Vector3d steps(positive_or_one(std::abs(header.pixdim[1])),
                              positive_or_one(std::abs(header.pixdim[2])),
                              positive_or_one(std::abs(header.pixdim[3])));
  Eigen::Matrix4d ras = Eigen::Matrix4d::Identity();
  ras.topLeftCorner<3, 3>() = steps.asDiagonal();
  geometry.voxel_to_lps = ras_to_lps(ras);
  geometry.warnings.push_back(
      std::string(header.analyze ? "ANALYZE header without NIfTI transforms"
                                 : "neither NIfTI transform is set (qform_code and sform_code "
                                   "are 0)") +
      ": the orientation and position of the scan are unknown; using the voxel size from "
      "pixdim (" +
      format("%g x ", steps.x()) + format("%g x ", steps.y()) + format("%g mm", steps.z()) +
      ") with the origin at voxel 0 and axes along R, A, S");
  return geometry;
}

}  // namespace pf::nifti
