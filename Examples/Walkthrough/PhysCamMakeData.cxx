// SPDX-License-Identifier: BSD-3-Clause
/**
 * physcam-make-data: writes the walkthrough's built-in data.
 *
 *   physcam-make-data FOLDER
 *
 * FOLDER/building.vtp (the building), FOLDER/building-viscosity.vti (its
 * viscosity field) and FOLDER/phantom.vti (a 3D Shepp-Logan phantom): what
 * Data/ ships, remade from PhysCamBuilding.cxx. The test data.generator
 * checks that Data/ is what this program makes.
 */
#include "PhysCamBuilding.h"

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 2 || argv[1][0] == '-')
  {
    std::fprintf(stderr, "usage: physcam-make-data FOLDER\n"
                         "writes building.vtp, building-viscosity.vti and phantom.vti\n");
    return argc == 2 && std::string(argv[1]) == "--help" ? 0 : 2;
  }
  const std::string error = physcam::walkthrough::WriteBuiltInData(argv[1]);
  if (!error.empty())
  {
    std::fprintf(stderr, "physcam-make-data: %s\n", error.c_str());
    return 1;
  }
  std::printf("physcam-make-data: building.vtp, building-viscosity.vti and phantom.vti in %s\n",
    argv[1]);
  return 0;
}
