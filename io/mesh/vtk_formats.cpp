// PLY, legacy .vtk, .vtp and .vtu through VTK's readers and writers. VTK's complaints become
// FileErrors (see vtk_messages.h); nothing reaches the terminal.
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/mesh/mesh_formats.h"
#include "io/mesh/mesh_in_child.h"
#include "io/mesh/ply_structure.h"
#include "io/mesh/vtk_mesh_conversion.h"
#include "io/mesh/vtk_messages.h"

#include <vtkDataSet.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace pf::mesh_formats {

namespace {

template <typename Reader>
Mesh read_with(Reader& reader, const VtkMessages& messages, const std::string& path) {
  reader.Update();
  if (messages.any()) throw FileError(path, messages.first());
  vtkDataSet* data = vtkDataSet::SafeDownCast(reader.GetOutputDataObject(0));
  if (data == nullptr) throw FileError(path, "VTK read no data from the file");
  return from_vtk_dataset(*data, path);
}

template <typename Reader>
Mesh read_xml_file_with(const std::string& path) {
  VtkMessages messages;
  auto reader = vtkSmartPointer<Reader>::New();
  messages.watch(*reader);
  // The XML parser and the readers of the pieces report through observers of their own.
  reader->SetParserErrorObserver(messages.error_observer());
  reader->SetReaderErrorObserver(messages.error_observer());
  reader->SetFileName(path.c_str());
  return read_with(*reader, messages, path);
}

// Runs `writer` on `data` (VTK's XML writers are no vtkWriter, hence the template); throws
// FileError naming `path` when VTK reports a failure.
template <typename Writer>
void run_writer(Writer& writer, vtkDataObject& data, const std::string& path) {
  VtkMessages messages;
  messages.watch(writer);
  writer.SetInputData(&data);
  const int written = writer.Write();
  if (messages.any() || written == 0 || writer.GetErrorCode() != 0) {
    throw FileError(path, messages.any() ? messages.first() : "VTK could not write the file");
  }
}

template <typename Writer>
void write_file_with(const std::string& path, Writer& writer, vtkDataObject& data) {
  replace_file_atomically(path, [&](const std::string& temporary) {
    writer.SetFileName(temporary.c_str());
    run_writer(writer, data, path);
  });
}

// Legacy readers read only the first scalars, vectors, ... unless told otherwise.
template <typename Reader>
void read_all_attributes(Reader& reader) {
  reader.ReadAllScalarsOn();
  reader.ReadAllVectorsOn();
  reader.ReadAllNormalsOn();
  reader.ReadAllTensorsOn();
  reader.ReadAllColorScalarsOn();
  reader.ReadAllTCoordsOn();
  reader.ReadAllFieldsOn();
}

// vtkPLYWriter ignores failed writes: check that the whole binary body reached the file
// (header, then 3 floats per vertex, then a byte count and 3 ints per triangle).
bool has_binary_ply_size(const std::string& file, Eigen::Index vertices, Eigen::Index triangles) {
  std::ifstream in(file, std::ios::binary);
  std::string header(4096, '\0');
  in.read(&header[0], static_cast<std::streamsize>(header.size()));
  header.resize(static_cast<std::size_t>(in.gcount()));
  const std::string end = "end_header\n";
  const std::size_t body = header.find(end);
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  return body != std::string::npos && !error &&
         size == body + end.size() + 12 * static_cast<std::uintmax_t>(vertices) +
                     13 * static_cast<std::uintmax_t>(triangles);
}

}  // namespace

Mesh read_ply(const std::string& path) {
  // Our own check first gives the clear message; the child keeps VTK's crashes away.
  check_ply_structure(path);
  return read_mesh_in_child(path, "VTK's PLY reader", [&] {
    VtkMessages messages;
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    messages.watch(*reader);
    // Keep the file's vertices: VTK would split those with several per-face texture coordinates.
    reader->SetDuplicatePointsForFaceTexture(false);
    reader->SetFileName(path.c_str());
    return read_with(*reader, messages, path);
  });
}

void write_ply(const std::string& path, const Mesh& mesh) {
  Mesh surface;
  surface.vertices = mesh.vertices;
  surface.triangles = surface_to_write(path, mesh);
  auto writer = vtkSmartPointer<vtkPLYWriter>::New();
  writer->SetFileTypeToBinary();
  writer->AddComment(kSpaceTag);
  const vtkSmartPointer<vtkPolyData> polydata = to_vtk_polydata(surface);
  replace_file_atomically(path, [&](const std::string& temporary) {
    // vtkPLYWriter appends ".ply" to a file name without it, such as the temporary file's
    // (and its WriteToOutputString leaves the string empty in VTK 9.1).
    const std::string ply_temporary = temporary + ".ply";
    writer->SetFileName(ply_temporary.c_str());
    try {
      run_writer(*writer, *polydata, path);
      if (!has_binary_ply_size(ply_temporary, surface.vertices.rows(), surface.triangles.rows())) {
        throw FileError(path, "writing failed (disk full?): the PLY data is incomplete");
      }
    } catch (...) {
      std::remove(ply_temporary.c_str());
      throw;
    }
    if (std::rename(ply_temporary.c_str(), temporary.c_str()) != 0) {
      std::remove(ply_temporary.c_str());
      throw FileError(path, "cannot rename the temporary file " + ply_temporary);
    }
  });
}

Mesh read_vtk_legacy(const std::string& path) {
  return read_mesh_in_child(path, "VTK's legacy reader", [&] {
    VtkMessages messages;
    auto polydata_reader = vtkSmartPointer<vtkPolyDataReader>::New();
    messages.watch(*polydata_reader);
    polydata_reader->SetFileName(path.c_str());
    if (polydata_reader->IsFilePolyData()) {
      read_all_attributes(*polydata_reader);
      return read_with(*polydata_reader, messages, path);
    }
    auto grid_reader = vtkSmartPointer<vtkUnstructuredGridReader>::New();
    messages.watch(*grid_reader);
    grid_reader->SetFileName(path.c_str());
    if (grid_reader->IsFileUnstructuredGrid()) {
      read_all_attributes(*grid_reader);
      return read_with(*grid_reader, messages, path);
    }
    throw FileError(path, messages.any() ? messages.first()
                                         : "not a legacy VTK file with POLYDATA or "
                                           "UNSTRUCTURED_GRID");
  });
}

void write_vtk_legacy(const std::string& path, const Mesh& mesh) {
  if (mesh.has_tets()) {
    auto writer = vtkSmartPointer<vtkUnstructuredGridWriter>::New();
    writer->SetFileTypeToBinary();
    writer->SetHeader(kSpaceTag);
    write_file_with(path, *writer, *to_vtk_unstructured_grid(mesh));
  } else {
    auto writer = vtkSmartPointer<vtkPolyDataWriter>::New();
    writer->SetFileTypeToBinary();
    writer->SetHeader(kSpaceTag);
    write_file_with(path, *writer, *to_vtk_polydata(mesh));
  }
}

Mesh read_vtp(const std::string& path) {
  return read_mesh_in_child(path, "VTK's XML PolyData reader",
                            [&] { return read_xml_file_with<vtkXMLPolyDataReader>(path); });
}

void write_vtp(const std::string& path, const Mesh& mesh) {
  surface_to_write(path, mesh);
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetHeaderTypeToUInt64();
  writer->SetCompressorTypeToLZ4();
  write_file_with(path, *writer, *to_vtk_polydata(mesh));
}

Mesh read_vtu(const std::string& path) {
  return read_mesh_in_child(path, "VTK's XML UnstructuredGrid reader",
                            [&] { return read_xml_file_with<vtkXMLUnstructuredGridReader>(path); });
}

void write_vtu(const std::string& path, const Mesh& mesh) {
  auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  writer->SetHeaderTypeToUInt64();
  // zlib (VTK's default) takes several times longer on large tet meshes; ParaView reads LZ4.
  writer->SetCompressorTypeToLZ4();
  write_file_with(path, *writer, *to_vtk_unstructured_grid(mesh));
}

}  // namespace pf::mesh_formats
