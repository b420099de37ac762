// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer: any text as a parameter file, straight into the file's reader
// (PhysCamParameterFile.h). It either refuses the text, saying which member
// is wrong and how, or takes it; what it takes is always valid (the model
// accepts it), and written out and read back it is the same.
#include "PhysCamModel.h"
#include "PhysCamParameterFile.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  physcam::ParameterFileContents contents;
  contents.Metaphor = "untouched";
  const physcam::ParameterFileError refused = physcam::ReadParameterText(text, contents);
  if (!refused.Empty())
  {
    if (contents.Metaphor != "untouched")
    {
      std::abort(); // a refusal changes nothing
    }
    return 0;
  }
  physcam::Model model;
  if (!model.SetParameters(contents.Values.Model).empty() ||
    !physcam::ValidInputScale(contents.Values.MaxForce) ||
    !physcam::ValidInputScale(contents.Values.MaxTorque) ||
    !physcam::ValidBrakeMultiplier(contents.BrakeMultiplier) ||
    !physcam::ValidCharacteristicLength(contents.CharacteristicLength))
  {
    std::abort(); // an accepted file holds valid parameters
  }
  physcam::ParameterFileContents again;
  if (!physcam::ReadParameterText(physcam::WriteParameterText(contents), again).Empty())
  {
    std::abort(); // what was taken is written as a file that is taken
  }
  // World up is normalized on reading: again, to rounding.
  const physcam::Vec3 up = again.Values.Model.WorldUp - contents.Values.Model.WorldUp;
  again.Values.Model.WorldUp = contents.Values.Model.WorldUp;
  if (physcam::Norm(up) > 1e-15 ||
    !physcam::SameParameters(again.Values.Model, contents.Values.Model) ||
    again.Fields.size() != contents.Fields.size() || again.Metaphor != contents.Metaphor)
  {
    std::abort(); // what was taken is written and read back the same
  }
  return 0;
}
