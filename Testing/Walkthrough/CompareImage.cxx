// SPDX-License-Identifier: BSD-3-Clause
/**
 * PhysCamCompareImage IMAGE BASELINE: compares a PNG the walkthrough wrote with
 * Testing/Baselines/BASELINE.png by VTK's image difference (threshold 10, as in
 * the other image tests). PHYSCAM_UPDATE_BASELINES=1 rewrites the baseline.
 */
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkTesting.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: PhysCamCompareImage IMAGE BASELINE-NAME\n");
    return 2;
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(argv[1]))
  {
    std::fprintf(stderr, "PhysCamCompareImage: '%s' is not a PNG image\n", argv[1]);
    return 1;
  }
  reader->SetFileName(argv[1]);
  reader->Update();
  const std::string baseline = std::string(PHYSCAM_BASELINE_DIR) + "/" + argv[2] + ".png";
  const char* update = std::getenv("PHYSCAM_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(baseline.c_str());
    writer->SetInputConnection(reader->GetOutputPort());
    writer->Write();
    std::printf("PhysCamCompareImage: rewrote %s\n", baseline.c_str());
    return 0;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(PHYSCAM_TEST_OUTPUT_DIR);
  const int result = testing->RegressionTest(reader, 10.0);
  std::printf("PhysCamCompareImage: %s against %s: %s\n", argv[1], baseline.c_str(),
    result == vtkTesting::PASSED ? "matches" : "differs");
  return result == vtkTesting::PASSED ? 0 : 1;
}
