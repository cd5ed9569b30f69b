#pragma once
// Writing a pf::Volume (a label map of a fitted organ, or any scalar volume) as NIfTI-1 with
// its exact geometry, so that other tools (3D Slicer, ITK-SNAP, FSL) overlay it on the scan.
#include "core/types/volume.h"

#include <string>

namespace pf {

// Writes .nii or .nii.gz (gzip), atomically (io/atomic_file.h). The voxel-to-LPS matrix is
// stored as RAS in both the sform and the qform (code 1, scanner space), so every reader agrees
// on it; read_volume gives the same matrix back to float precision. The voxel type is the
// smallest that holds every value exactly: uint8, int16, else float32. Throws FileError naming
// the file for another extension, an empty volume, a sheared grid (NIfTI's qform cannot hold
// it) and every write failure.
void write_volume(const std::string& path, const Volume& volume);

}  // namespace pf
