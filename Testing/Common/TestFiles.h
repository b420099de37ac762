// SPDX-License-Identifier: BSD-3-Clause
// Whole files as text, for tests that write inputs and check what stayed.
#ifndef PhysCamTestFiles_h
#define PhysCamTestFiles_h

#include <fstream>
#include <sstream>
#include <string>

namespace physcam
{
namespace testing
{

inline std::string ReadText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

} // namespace testing
} // namespace physcam

#endif
