// SPDX-License-Identifier: BSD-3-Clause
/**
 * A progress line for work that takes more than a second: a VTK algorithm's
 * ProgressEvent, or a loop of the program's own, is shown on standard error
 * as "physcam-walkthrough: reading big.stl 40%". Nothing is printed for work
 * that ends within the first second; after that a line at most every half
 * second, rewritten in place on a terminal.
 */
#ifndef PhysCamProgress_h
#define PhysCamProgress_h

#include <chrono>
#include <string>

class vtkAlgorithm;
class vtkObject;

namespace physcam
{
namespace walkthrough
{

class ProgressLine
{
public:
  explicit ProgressLine(std::string label);
  ~ProgressLine(); ///< ends the line, if one was shown
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// fraction in [0, 1]; detail (e.g. "frame 12 of 200") replaces the percentage when given.
  void Update(double fraction, const std::string& detail = "");

private:
  std::string Label;
  std::chrono::steady_clock::time_point Start;
  std::chrono::steady_clock::time_point LastShown;
  bool Shown = false;
};

/// Shows algorithm's ProgressEvent as a progress line labelled label, for as long as the
/// algorithm lives.
void ReportProgress(vtkObject* algorithm, const std::string& label);

} // namespace walkthrough
} // namespace physcam

#endif
