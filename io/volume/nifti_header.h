#pragma once
// Our own parse of the 348-byte NIfTI-1 header and the choice of its voxel-to-world transform.
// ITK's NiftiImageIO falls back to the qform silently when it dislikes the sform, and throws
// without naming the file when neither is usable; the user must be told which transform was
// used and why, so the decision is made here from the raw fields and ITK only reads the voxels.
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace pf::nifti {

struct Header {
  bool big_endian = false;
  bool analyze = false;      // no NIfTI magic: an ANALYZE 7.5 header (no transforms)
  std::array<int, 8> dim{};  // dim[0] = number of dimensions, dim[1..] = sizes
  int datatype = 0;
  int bitpix = 0;
  double vox_offset = 0.0;         // where the voxels start in a .nii
  std::array<double, 8> pixdim{};  // pixdim[0] is qfac
  double scl_slope = 0.0, scl_inter = 0.0;
  int qform_code = 0, sform_code = 0;
  Eigen::Vector3d quatern_bcd = Eigen::Vector3d::Zero();
  Eigen::Vector3d qoffset = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, 4> srow = Eigen::Matrix<double, 3, 4>::Zero();
};

// Reads the header of a .nii or .nii.gz file. Throws FileError naming the file when it
// is not a NIfTI-1 header (NIfTI-2 is rejected with its own message).
Header read_header(const std::string& path);
Header parse_header(const unsigned char* bytes, std::size_t count, const std::string& path);

// Voxel counts along i, j, k. Throws FileError for more than one volume (4-D and up).
std::array<int, 3> volume_size(const Header& header, const std::string& path);

// Throws FileError when the (decompressed) file ends before vox_offset + all voxels: ITK pads
// a short file with zeros instead of failing.
void check_voxel_data_complete(const Header& header, const std::string& path);

// "uint8", "int16", ...; throws FileError for non-scalar types (RGB, complex, bit).
std::string pixel_type_name(const Header& header, const std::string& path);

// The two transforms as stored in the file: voxel index to RAS millimetres.
Eigen::Matrix4d qform_ras(const Header& header);
Eigen::Matrix4d sform_ras(const Header& header);
// NIfTI world space is RAS; ITK's (and ours) is LPS: negate the x and y rows.
Eigen::Matrix4d ras_to_lps(const Eigen::Matrix4d& voxel_to_ras);

struct Geometry {
  Eigen::Matrix4d voxel_to_lps = Eigen::Matrix4d::Identity();
  std::vector<std::string> warnings;  // which transform was used and why, when not obvious
};

// sform if valid (code > 0, orthogonal columns); qform if the sform is sheared or absent;
// warns when both are valid and disagree (sform wins), and falls back to the ANALYZE-style
// pixdim diagonal when both codes are 0. Throws FileError when a transform is claimed but
// none is usable (a sheared sform without a qform).
Geometry choose_voxel_to_lps(const Header& header, const std::string& path);

}  // namespace pf::nifti
