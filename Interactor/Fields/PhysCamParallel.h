// SPDX-License-Identifier: BSD-3-Clause
// Work shared out over threads, for the passes of the distance fields
// (private to Interactor/Fields).
#ifndef PhysCamParallel_h
#define PhysCamParallel_h

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace physcam
{
namespace fields
{
// work(t, begin, end) for the shares t of [0, count), on up to threads
// threads. A share whose thread cannot be started (no thread or no stack
// left to the process: std::system_error) runs on the calling thread after
// its own: the shares are independent, so the result is the same. Every
// started thread is joined before anything is thrown, and the first
// exception of a share is thrown then: a joinable thread destroyed, or an
// exception leaving a thread, would end the program.
template <typename Work>
inline void Parallel(int threads, std::int64_t count, const Work& work)
{
  if (threads <= 1 || count < 2)
  {
    work(0, 0, count);
    return;
  }
  constexpr int MaxThreads = 64;
  threads = std::min(threads, MaxThreads);
  std::exception_ptr failed[MaxThreads];
  const std::int64_t chunk = (count + threads - 1) / threads;
  const auto share = [&work, &failed, count, chunk](int t)
  {
    const std::int64_t begin = std::min(count, t * chunk);
    const std::int64_t end = std::min(count, begin + chunk);
    try
    {
      work(t, begin, end);
    }
    catch (...)
    {
      failed[t] = std::current_exception();
    }
  };
  // Shares 1 to pool.size() get a thread each, in order, until one cannot
  // be started; the rest run here.
  std::vector<std::thread> pool;
  try
  {
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 1; t < threads; ++t)
    {
      pool.emplace_back(share, t);
    }
  }
  catch (const std::exception&)
  {
  }
  share(0);
  for (int t = static_cast<int>(pool.size()) + 1; t < threads; ++t)
  {
    share(t);
  }
  for (std::thread& th : pool)
  {
    th.join();
  }
  for (int t = 0; t < threads; ++t)
  {
    if (failed[t])
    {
      std::rethrow_exception(failed[t]);
    }
  }
}

// Calls row(r) for every r from 0 to rows - 1 on the threads, handing the
// rows out one at a time, so that a thread that meets more of the band, or
// less of the machine, does not hold the others; thread 0 reports the
// progress. False when progress asked to stop.
template <typename Row>
bool ForEachRow(int threads, std::int64_t rows, const std::function<bool(double)>& progress,
  const Row& row)
{
  std::atomic<std::int64_t> next{ 0 };
  std::atomic<bool> aborted{ false };
  Parallel(threads, threads,
    [&](int t, std::int64_t, std::int64_t)
    {
      for (std::int64_t r = next++; r < rows && !aborted.load(std::memory_order_relaxed);
           r = next++)
      {
        if (t == 0 && progress && r > 0 && !progress(static_cast<double>(r) / rows))
        {
          aborted = true;
          return;
        }
        row(r);
      }
    });
  return !aborted;
}

/// The number of threads a pass runs on: threads <= 0 asks the hardware;
/// at most 16.
inline int PassThreads(int threads)
{
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  return std::min(threads, 16);
}
} // namespace fields
} // namespace physcam

#endif
