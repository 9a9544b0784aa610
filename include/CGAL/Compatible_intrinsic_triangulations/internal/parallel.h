// Copyright (c) 2026 The Compatible Intrinsic Triangulations for CGAL authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_PARALLEL_H
#define CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_PARALLEL_H

// Small threading tools of the CIT builder and the optimizer: two independent tasks run side
// by side, and a counting semaphore for CIT builds. Both only decide where work runs, never
// what it computes, so that results do not depend on the number of threads.

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace CGAL {
namespace Compatible_intrinsic_triangulations {
namespace internal {

/// runs `main` here and `helper` on a second thread when `parallel`, else `main` then
/// `helper`; the two must touch disjoint data. An exception of either is rethrown here once
/// both have ended.
template <class Main, class Helper>
void run_beside(bool parallel, Main&& main, Helper&& helper) {
  if(!parallel) {
    main();
    helper();
    return;
  }
  std::exception_ptr failure;
  std::thread thread([&] {
    try {
      helper();
    } catch(...) {
      failure = std::current_exception();
    }
  });
  try {
    main();
  } catch(...) {
    thread.join();
    throw;
  }
  thread.join();
  if(failure)
    std::rethrow_exception(failure);
}

/// at most `count` holders at a time (a counting semaphore): the line searches of one step
/// run in their own threads and take a slot for each CIT they build, so that the slots stay
/// busy while fewer searches than slots remain; a build that finds a second slot free takes
/// it too and processes the two models at once
class Build_slots
{
public:
  explicit Build_slots(int count)
    : m_free(count) {}
  void acquire() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_available.wait(lock, [this] { return m_free > 0; });
    --m_free;
  }
  /// takes a slot if one is free at once
  bool try_acquire() {
    std::lock_guard<std::mutex> lock(m_mutex);
    if(m_free == 0)
      return false;
    --m_free;
    return true;
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      ++m_free;
    }
    m_available.notify_one();
  }

private:
  std::mutex m_mutex;
  std::condition_variable m_available;
  int m_free;
};

/// holds a slot of `slots` (none if `slots` is null) for its lifetime, and a second one if
/// asked and free at once
class Slot_holder
{
public:
  Slot_holder(Build_slots* slots, bool take_a_second_if_free)
    : m_slots(slots) {
    if(m_slots) {
      m_slots->acquire();
      m_second = take_a_second_if_free && m_slots->try_acquire();
    }
  }
  ~Slot_holder() {
    if(m_slots) {
      m_slots->release();
      if(m_second)
        m_slots->release();
    }
  }
  Slot_holder(const Slot_holder&) = delete;
  Slot_holder& operator=(const Slot_holder&) = delete;
  /// whether a second slot was free
  bool has_second() const { return m_second; }

private:
  Build_slots* m_slots;
  bool m_second = false;
};

} // namespace internal
} // namespace Compatible_intrinsic_triangulations
} // namespace CGAL

#endif // CGAL_COMPATIBLE_INTRINSIC_TRIANGULATIONS_INTERNAL_PARALLEL_H
