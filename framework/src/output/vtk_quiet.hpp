#pragma once
// Shared by the VTK writers of framework/src/output: VTK's own error report
// (a page of pipeline state on stderr) says less than pdsim's OutputError,
// so it is kept off the terminal while a file is written, and the writer's
// error code becomes words for that OutputError.
#include <string>

#include <vtkErrorCode.h>
#include <vtkObject.h>

namespace pdsim {

class QuietVtk {
 public:
  QuietVtk() : shown_(vtkObject::GetGlobalWarningDisplay()) { vtkObject::GlobalWarningDisplayOff(); }
  ~QuietVtk() { vtkObject::SetGlobalWarningDisplay(shown_); }
  QuietVtk(const QuietVtk&) = delete;
  QuietVtk& operator=(const QuietVtk&) = delete;

 private:
  int shown_;
};

// Why a VTK writer failed, from its error code (an errno value or VTK's own).
inline std::string vtk_write_error(unsigned long code) {
  if (code == vtkErrorCode::OutOfDiskSpaceError) return "no space left on device";
  if (code == vtkErrorCode::CannotOpenFileError) return "cannot open the file";
  if (code != 0) return vtkErrorCode::GetStringFromErrorCode(code);  // errno codes read as strerror
  return "no file was written (disk full or not writable?)";
}

}  // namespace pdsim
