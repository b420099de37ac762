// SPDX-License-Identifier: BSD-3-Clause
/**
 * Keeps the first error (or warning) message that watched VTK objects report,
 * without VTK's file-and-line prefix, instead of letting them print it: a
 * class that runs a VTK reader or filter (a camera path's file, a field's
 * walls) and the walkthrough say what went wrong in one line of their own.
 */
#ifndef PhysCamErrorText_h
#define PhysCamErrorText_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <cctype>
#include <string>

namespace physcam
{

class ErrorText
{
public:
  ErrorText()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* data)
      {
        auto* self = static_cast<ErrorText*>(client);
        if (self->Text.empty() && data)
        {
          // "ERROR: In file, line N\nClass (0x...): message": keep the message.
          std::string t = static_cast<const char*>(data);
          const std::size_t colon = t.rfind("): ");
          t = colon == std::string::npos ? t : t.substr(colon + 3);
          while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back())))
          {
            t.pop_back();
          }
          self->Text = t;
        }
      });
  }
  ErrorText(const ErrorText&) = delete;
  ErrorText& operator=(const ErrorText&) = delete;

  void Watch(vtkObject* object, bool warnings = false)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    if (warnings)
    {
      object->AddObserver(vtkCommand::WarningEvent, this->Command);
    }
  }
  void Forget(vtkObject* object) { object->RemoveObserver(this->Command); }
  const std::string& Get() const { return this->Text; }
  /// " (message)", or "" when nothing was reported.
  std::string Reason() const { return this->Text.empty() ? "" : " (" + this->Text + ")"; }

private:
  vtkNew<vtkCallbackCommand> Command;
  std::string Text;
};

} // namespace physcam

#endif
