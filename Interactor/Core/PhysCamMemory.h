// SPDX-License-Identifier: BSD-3-Clause
/**
 * What memory the machine can give, so that an allocation whose size follows
 * a user's number (a grid's dimensions, a voxel size) is refused with its
 * size in the message instead of failing inside an allocator or the kernel.
 * Plain C++ (Linux), no VTK.
 */
#ifndef PhysCamMemory_h
#define PhysCamMemory_h

#include <cstdint>
#include <string>

namespace physcam
{

/// Bytes this process can still allocate: the kernel's MemAvailable, and no
/// more than the address-space limit (ulimit -v) leaves.
std::uint64_t AvailableMemoryBytes();

/// Bytes of address space this process maps now (its VmSize), 0 when unknown.
std::uint64_t MappedAddressSpaceBytes();

/// "" when bytes fit in AvailableMemoryBytes(); else "<what> needs N GiB, more than the M GiB
/// this machine has available".
std::string CheckMemory(std::uint64_t bytes, const std::string& what);

} // namespace physcam

#endif
