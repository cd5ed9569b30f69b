#pragma once
// What VTK reports while it reads or writes one file (internal to io/mesh). VTK's errors go to
// observers or to its logger and output window, and readers often return partial data after
// them; this collects them so that they become FileErrors, and keeps them off the terminal.
#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <mutex>
#include <string>

class vtkAlgorithm;

namespace pf::mesh_formats {

class VtkMessages {
 public:
  // Serializes VTK file access of this library and silences VTK's logging to stderr for the
  // lifetime of the object; messages logged on this thread meanwhile are collected.
  VtkMessages();
  ~VtkMessages();
  VtkMessages(const VtkMessages&) = delete;
  VtkMessages& operator=(const VtkMessages&) = delete;

  // Collects the errors of `algorithm` and of its executive; warnings are dropped.
  void watch(vtkAlgorithm& algorithm);
  // An observer for VTK's other error hooks (e.g. the XML readers' parser observer).
  vtkCommand* error_observer() { return errors_; }

  // Errors, and logged warnings that report an error (e.g. "Error reading binary data!").
  void add(const std::string& message);
  bool any() const { return !first_.empty(); }
  const std::string& first() const { return first_; }

 private:
  std::unique_lock<std::recursive_mutex> lock_;
  VtkMessages* outer_ = nullptr;
  vtkSmartPointer<vtkCommand> errors_;
  vtkSmartPointer<vtkCommand> warnings_;
  std::string first_;
};

}  // namespace pf::mesh_formats
