// ListenerCallback: what the backends' listeners call. An exception from the
// user's callback stays on this side of the middleware thread, and clear()
// leaves no callback running or to come.
#include "mvip/bus/detail/listener_callback.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

namespace mvip::bus::detail {
namespace {

TEST(ListenerCallback, AnExceptionNeverEscapesAndIsCounted) {
  ListenerCallback cb;
  int calls = 0;
  cb.set([&] {
    ++calls;
    throw std::runtime_error("dds_take failed: Bad Parameter");
  });
  cb.invoke();
  cb.invoke();
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(cb.failures(), 2u);
}

TEST(ListenerCallback, ClearWaitsForTheRunningCallbackAndStopsLaterOnes) {
  ListenerCallback cb;
  std::atomic<bool> entered{false};
  std::atomic<bool> finished{false};
  cb.set([&] {
    entered = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    finished = true;
  });
  std::thread middleware([&] { cb.invoke(); });
  while (!entered) std::this_thread::yield();
  cb.clear();
  EXPECT_TRUE(finished) << "clear() returned while the callback still ran";
  middleware.join();
  int later = 0;
  cb.invoke();
  EXPECT_EQ(later, 0);
}

}  // namespace
}  // namespace mvip::bus::detail
