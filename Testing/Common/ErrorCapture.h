// SPDX-License-Identifier: BSD-3-Clause
// Collects the ErrorEvent messages of a vtkObject, so that tests can assert
// what an error names (and that there was none).
#ifndef PhysCamErrorCapture_h
#define PhysCamErrorCapture_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class ErrorCapture
{
public:
  explicit ErrorCapture(vtkObject* object)
    : Object(object)
  {
    this->Command = vtkSmartPointer<vtkCallbackCommand>::New();
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* call)
      {
        static_cast<ErrorCapture*>(client)->Messages.emplace_back(
          call ? static_cast<const char*>(call) : "");
      });
    this->Tag = object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  ~ErrorCapture() { this->Object->RemoveObserver(this->Tag); }
  ErrorCapture(const ErrorCapture&) = delete;
  ErrorCapture& operator=(const ErrorCapture&) = delete;

  /// The number of errors so far, and whether the last one contains every word.
  size_t Count() const { return this->Messages.size(); }
  bool LastContains(std::initializer_list<const char*> words) const
  {
    if (this->Messages.empty())
    {
      return false;
    }
    for (const char* w : words)
    {
      if (this->Messages.back().find(w) == std::string::npos)
      {
        return false;
      }
    }
    return true;
  }
  const std::string& Last() const
  {
    static const std::string none = "(no error)";
    return this->Messages.empty() ? none : this->Messages.back();
  }

  std::vector<std::string> Messages;

private:
  vtkObject* Object;
  vtkSmartPointer<vtkCallbackCommand> Command;
  unsigned long Tag = 0;
};

#endif
