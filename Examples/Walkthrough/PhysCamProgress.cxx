// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamProgress.h"

#include "vtkObject.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <cstdio>
#include <unistd.h>

namespace physcam
{
namespace walkthrough
{

ProgressLine::ProgressLine(std::string label)
  : Label(std::move(label))
  , Start(std::chrono::steady_clock::now())
{
}

ProgressLine::~ProgressLine()
{
  if (this->Shown && isatty(STDERR_FILENO))
  {
    std::fputc('\n', stderr);
  }
}

void ProgressLine::Update(double fraction, const std::string& detail)
{
  const auto now = std::chrono::steady_clock::now();
  if (now - this->Start < std::chrono::seconds(1) ||
    (this->Shown && now - this->LastShown < std::chrono::milliseconds(500) && fraction < 1.0))
  {
    return;
  }
  const bool terminal = isatty(STDERR_FILENO);
  const int percent = static_cast<int>(100.0 * std::max(0.0, std::min(1.0, fraction)));
  const std::string what = detail.empty() ? std::to_string(percent) + "%" : detail;
  std::fprintf(stderr, terminal ? "\rphyscam-walkthrough: %s %s\033[K" : "physcam-walkthrough: %s %s\n",
    this->Label.c_str(), what.c_str());
  std::fflush(stderr);
  this->Shown = true;
  this->LastShown = now;
}

void ReportProgress(vtkObject* algorithm, const std::string& label)
{
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(new ProgressLine(label));
  command->SetClientDataDeleteCallback([](void* line) { delete static_cast<ProgressLine*>(line); });
  command->SetCallback(
    [](vtkObject*, unsigned long, void* line, void* data)
    {
      if (data)
      {
        static_cast<ProgressLine*>(line)->Update(*static_cast<double*>(data));
      }
    });
  algorithm->AddObserver(vtkCommand::ProgressEvent, command);
}

} // namespace walkthrough
} // namespace physcam
