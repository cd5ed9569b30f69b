#pragma once
// GDCM prints its warnings and errors (e.g. "Incomplete Pixel Data found") on stderr; what the
// user must know is reported in Volume::warnings or a FileError instead.
#include <gdcmTrace.h>

namespace pf {

class SilencedGdcmWarnings {
 public:
  SilencedGdcmWarnings()
      : warnings_(gdcm::Trace::GetWarningFlag()), errors_(gdcm::Trace::GetErrorFlag()) {
    gdcm::Trace::WarningOff();
    gdcm::Trace::ErrorOff();
  }
  ~SilencedGdcmWarnings() {
    gdcm::Trace::SetWarning(warnings_);
    gdcm::Trace::SetError(errors_);
  }
  SilencedGdcmWarnings(const SilencedGdcmWarnings&) = delete;
  SilencedGdcmWarnings& operator=(const SilencedGdcmWarnings&) = delete;

 private:
  bool warnings_, errors_;
};

}  // namespace pf
