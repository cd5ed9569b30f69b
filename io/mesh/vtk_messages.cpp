#include "io/mesh/vtk_messages.h"

#include <vtkAlgorithm.h>
#include <vtkExecutive.h>
#include <vtkLogger.h>

namespace pf::mesh_formats {

namespace {

std::recursive_mutex vtk_file_access;
thread_local VtkMessages* active_messages = nullptr;

class Forward : public vtkCommand {
 public:
  static Forward* New() { return new Forward; }
  void Execute(vtkObject*, unsigned long, void* message) override {
    if (target != nullptr && message != nullptr) target->add(static_cast<const char*>(message));
  }
  VtkMessages* target = nullptr;
};

class Ignore : public vtkCommand {
 public:
  static Ignore* New() { return new Ignore; }
  void Execute(vtkObject*, unsigned long, void*) override {}
};

void collect_logged_message(void*, const vtkLogger::Message& message) {
  if (active_messages == nullptr || message.message == nullptr) return;
  const std::string text = message.message;
  if (message.verbosity <= vtkLogger::VERBOSITY_ERROR || text.find("rror") != std::string::npos) {
    active_messages->add(text);
  }
}

// The stderr level VTK had before this library first touched it, restored after each use.
vtkLogger::Verbosity original_stderr_verbosity() {
  static const vtkLogger::Verbosity original = [] {
    const vtkLogger::Verbosity level = vtkLogger::GetCurrentVerbosityCutoff();
    vtkLogger::AddCallback("plasticfit-mesh-io", collect_logged_message, nullptr,
                           vtkLogger::VERBOSITY_WARNING);
    return level;
  }();
  return original;
}

}  // namespace

VtkMessages::VtkMessages()
    : lock_(vtk_file_access),
      errors_(vtkSmartPointer<Forward>::New()),
      warnings_(vtkSmartPointer<Ignore>::New()) {
  static_cast<Forward*>(errors_.GetPointer())->target = this;
  original_stderr_verbosity();
  outer_ = active_messages;
  if (outer_ == nullptr) vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  active_messages = this;
}

VtkMessages::~VtkMessages() {
  // Algorithms may outlive this object and keep the observer.
  static_cast<Forward*>(errors_.GetPointer())->target = nullptr;
  active_messages = outer_;
  if (outer_ == nullptr) vtkLogger::SetStderrVerbosity(original_stderr_verbosity());
}

void VtkMessages::watch(vtkAlgorithm& algorithm) {
  algorithm.AddObserver(vtkCommand::ErrorEvent, errors_);
  algorithm.AddObserver(vtkCommand::WarningEvent, warnings_);
  algorithm.GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors_);
  algorithm.GetExecutive()->AddObserver(vtkCommand::WarningEvent, warnings_);
}

void VtkMessages::add(const std::string& message) {
  if (!first_.empty()) return;  // the first error is the cause; later ones are consequences
  first_ = message;
  // Keep the message itself: drop "ERROR: In <file>, line <n>" and "vtkClass (0x1234): ".
  const std::size_t prefix = first_.find("): ");
  if (prefix != std::string::npos) first_ = first_.substr(prefix + 3);
  while (!first_.empty() && (first_.back() == '\n' || first_.back() == ' ')) first_.pop_back();
  if (first_.empty()) first_ = "VTK reported an error";
}

}  // namespace pf::mesh_formats
