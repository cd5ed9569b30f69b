// Debian's ITK 5.2 headers were generated for GCC alone: their compiler detection stops clang
// with "Unsupported compiler". Clang implements what the GCC branch tests for, so the sanitizer
// build (clang, for libFuzzer) includes this first in the one file that includes ITK
// (io/volume/itk_image_io.cpp, see io/volume/CMakeLists.txt): ITK then detects the compiler as
// the GCC 12 clang stands in for, and its own include of the header finds it already read.
#pragma push_macro("__clang__")
#pragma push_macro("__GNUC__")
#pragma push_macro("__GNUC_MINOR__")
#undef __clang__
#undef __GNUC__
#undef __GNUC_MINOR__
#define __GNUC__ 12
#define __GNUC_MINOR__ 2
#include <itk_compiler_detection.h>
#pragma pop_macro("__GNUC_MINOR__")
#pragma pop_macro("__GNUC__")
#pragma pop_macro("__clang__")
