#include "io/volume/itk_image_io.h"

#include "io/volume/gdcm_warnings.h"

#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageSeriesReader.h>
#include <itkNiftiImageIO.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <new>
#include <regex>

namespace pf::itk_io {
namespace {

using FloatImage = itk::Image<float, 3>;

// ITK prints warnings (e.g. the series reader's "non uniform sampling") on stderr; what the
// user must know is reported in Volume::warnings instead.
class SilencedItkWarnings {
 public:
  SilencedItkWarnings() : previous_(itk::Object::GetGlobalWarningDisplay()) {
    itk::Object::SetGlobalWarningDisplay(false);
  }
  ~SilencedItkWarnings() { itk::Object::SetGlobalWarningDisplay(previous_); }
  SilencedItkWarnings(const SilencedItkWarnings&) = delete;
  SilencedItkWarnings& operator=(const SilencedItkWarnings&) = delete;

 private:
  bool previous_;
  SilencedGdcmWarnings gdcm_;
};

std::string component_type_name(itk::IOComponentEnum type) {
  using C = itk::IOComponentEnum;
  const auto sized = [](const char* kind, std::size_t bytes) {
    return std::string(kind) + std::to_string(8 * bytes);
  };
  switch (type) {
    case C::UCHAR:
      return "uint8";
    case C::CHAR:
      return "int8";
    case C::USHORT:
      return "uint16";
    case C::SHORT:
      return "int16";
    case C::UINT:
      return "uint32";
    case C::INT:
      return "int32";
    case C::ULONG:
      return sized("uint", sizeof(unsigned long));
    case C::LONG:
      return sized("int", sizeof(long));
    case C::ULONGLONG:
      return "uint64";
    case C::LONGLONG:
      return "int64";
    case C::FLOAT:
      return "float32";
    case C::DOUBLE:
      return "float64";
    default:
      return itk::ImageIOBase::GetComponentTypeAsString(type);
  }
}

// ITK's descriptions span lines and carry "ITK ERROR: Class(0x55d0...): "; the user gets one
// plain line.
std::string one_line(const std::string& description) {
  static const std::regex prefix(R"(ITK ERROR: \w+\(0x[0-9a-f]+\): )");
  std::string text = std::regex_replace(description, prefix, "");
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  const auto last = text.find_last_not_of(' ');
  return last == std::string::npos ? std::string() : text.substr(0, last + 1);
}

Image to_plain_image(const FloatImage& image, std::string stored_pixel_type) {
  Image plain;
  const auto region = image.GetLargestPossibleRegion();
  for (int axis = 0; axis < 3; ++axis) plain.size[axis] = static_cast<int>(region.GetSize()[axis]);
  const float* buffer = image.GetBufferPointer();
  plain.voxels.assign(buffer, buffer + region.GetNumberOfPixels());
  plain.voxel_to_lps.fill(0.0);
  plain.voxel_to_lps[15] = 1.0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      plain.voxel_to_lps[4 * r + c] = image.GetDirection()(r, c) * image.GetSpacing()[c];
    plain.voxel_to_lps[4 * r + 3] = image.GetOrigin()[r];
  }
  plain.stored_pixel_type = std::move(stored_pixel_type);
  return plain;
}

// Runs an ITK pipeline, turning every failure (including running out of memory on a header
// that claims a huge image) into ItkReadError.
template <typename Read>
auto guarded(Read&& read) {
  const SilencedItkWarnings silenced;
  try {
    return read();
  } catch (const itk::ExceptionObject& e) {
    throw ItkReadError(one_line(e.GetDescription()));
  } catch (const std::bad_alloc&) {
    throw ItkReadError("not enough memory for the image");
  }
}

Image read_single_file(const std::string& path, itk::ImageIOBase* io,
                       const std::string& stored_pixel_type) {
  const auto reader = itk::ImageFileReader<FloatImage>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path);
  reader->Update();
  return to_plain_image(*reader->GetOutput(), stored_pixel_type);
}

}  // namespace

Image read_nifti(const std::string& path) {
  return guarded([&] {
    const auto io = itk::NiftiImageIO::New();
    return read_single_file(path, io, "");
  });
}

Image read_dicom_file(const std::string& path) {
  return guarded([&] {
    const auto io = itk::GDCMImageIO::New();
    Image image = read_single_file(path, io, "");
    image.stored_pixel_type = component_type_name(io->GetInternalComponentType());
    return image;
  });
}

Image read_dicom_series(const std::vector<std::string>& files) {
  return guarded([&] {
    const auto io = itk::GDCMImageIO::New();
    const auto reader = itk::ImageSeriesReader<FloatImage>::New();
    reader->SetImageIO(io);
    reader->SetFileNames(files);
    reader->Update();
    return to_plain_image(*reader->GetOutput(),
                          component_type_name(io->GetInternalComponentType()));
  });
}

bool is_dicom_file(const std::string& path) {
  return guarded([&] { return itk::GDCMImageIO::New()->CanReadFile(path.c_str()); });
}

}  // namespace pf::itk_io
