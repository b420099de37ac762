// SPDX-License-Identifier: BSD-3-Clause
#include "PhysCamMemory.h"

#include "PhysCamFiles.h"

#include <fstream>
#include <limits>
#include <sys/resource.h>
#include <unistd.h>

namespace physcam
{

std::uint64_t MappedAddressSpaceBytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 7, "VmSize:") == 0)
    {
      // "VmSize:   123456 kB"
      const std::string kib = line.substr(7);
      const std::size_t digit = kib.find_first_of("0123456789");
      if (digit == std::string::npos)
      {
        return 0;
      }
      std::uint64_t value = 0;
      for (std::size_t i = digit; i < kib.size() && kib[i] >= '0' && kib[i] <= '9'; ++i)
      {
        value = value * 10 + static_cast<std::uint64_t>(kib[i] - '0');
      }
      return value * 1024;
    }
  }
  return 0;
}

std::uint64_t AvailableMemoryBytes()
{
  std::uint64_t available = std::numeric_limits<std::uint64_t>::max();
  std::ifstream info("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (info >> key >> kib >> unit)
  {
    if (key == "MemAvailable:")
    {
      available = kib * 1024;
      break;
    }
  }
  if (available == std::numeric_limits<std::uint64_t>::max())
  {
    const long pages = ::sysconf(_SC_AVPHYS_PAGES);
    const long size = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && size > 0)
    {
      available = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size);
    }
  }
  rlimit limit;
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
  {
    // What the process already maps counts against the limit.
    const std::uint64_t mapped = MappedAddressSpaceBytes();
    const std::uint64_t cap = static_cast<std::uint64_t>(limit.rlim_cur);
    available = std::min(available, cap > mapped ? cap - mapped : 0);
  }
  return available;
}

std::string CheckMemory(std::uint64_t bytes, const std::string& what)
{
  const std::uint64_t available = AvailableMemoryBytes();
  if (bytes <= available)
  {
    return "";
  }
  return what + " needs " + files::FormatBytes(bytes) + ", more than the " +
    files::FormatBytes(available) + " this machine has available";
}

} // namespace physcam
