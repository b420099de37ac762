// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer: any text as a parameter file. Load either refuses it with an
// error naming the file, leaving the parameters as they were, or takes it;
// what it takes is always valid (the model accepts it).
#include "PhysCamModel.h"
#include "vtkPhysicalCameraParameters.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const std::string path = "/tmp/physcam-fuzz-" + std::to_string(getpid()) + ".json";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
  {
    return 0;
  }
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  vtkNew<vtkPhysicalCameraParameters> p;
  p->ApplyPreset("walk");
  const vtkMTimeType before = p->GetMTime();
  std::string error;
  vtkNew<vtkCallbackCommand> capture;
  capture->SetClientData(&error);
  capture->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<std::string*>(client) = call ? static_cast<const char*>(call) : "";
  });
  p->AddObserver(vtkCommand::ErrorEvent, capture);
  if (p->Load(path.c_str()))
  {
    physcam::Model model;
    if (!model.SetParameters(p->GetPreset().Model).empty())
    {
      std::abort(); // a loaded file must hold valid parameters
    }
  }
  else if (error.find(path) == std::string::npos || p->GetMTime() != before ||
    std::string(p->GetMetaphorName()) != "walk")
  {
    std::abort(); // a refusal names the file and changes nothing
  }
  return 0;
}
