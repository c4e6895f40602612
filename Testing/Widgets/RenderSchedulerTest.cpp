// The GUI's one render scheduler (Widgets/RenderScheduler.h) with stand-in jobs whose frame
// is the state they were made from: coarse then full, the latest request wins, a full frame
// in flight is cancelled, a coarse one finishes, cancel() shows nothing.
#include "RenderScheduler.h"

#include <QCoreApplication>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using namespace tv;

namespace {

using Scheduler = RenderScheduler<int>;

/// Delivers the worker's results until `done` holds (at most 10 s).
template <class Done> void runUntil(Done done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done() && std::chrono::steady_clock::now() < until) {
    QCoreApplication::processEvents();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

struct Shown {
  int frame;
  bool coarse;
  bool operator==(const Shown& o) const { return frame == o.frame && coarse == o.coarse; }
};

} // namespace

TEST(RenderScheduler, A_coarse_frame_is_followed_by_the_full_frame_and_each_says_which_it_was) {
  std::vector<Shown> shown;
  Scheduler s([](bool coarse) -> Scheduler::Job { return [coarse](ProgressReporter&) { return coarse ? 1 : 2; }; },
              [&](Scheduler::Scheduled&& f) { shown.push_back({f.frame, f.coarse}); });
  s.request(true);
  runUntil([&] { return shown.size() >= 2; });
  EXPECT_EQ(shown, (std::vector<Shown>{{1, true}, {2, false}}));
  EXPECT_EQ(s.started(), 2);
}

TEST(RenderScheduler, While_a_drag_goes_on_no_full_frame_follows_a_coarse_one) {
  std::vector<Shown> shown;
  Scheduler s([](bool coarse) -> Scheduler::Job { return [coarse](ProgressReporter&) { return coarse ? 1 : 2; }; },
              [&](Scheduler::Scheduled&& f) { shown.push_back({f.frame, f.coarse}); });
  s.setDragging(true);
  s.request(true);
  runUntil([&] { return !shown.empty(); });
  s.wait();
  for (int i = 0; i < 50; ++i) QCoreApplication::processEvents();
  EXPECT_EQ(shown, (std::vector<Shown>{{1, true}}));
  s.setDragging(false);
  s.request(false); // the drag's end
  runUntil([&] { return shown.size() >= 2; });
  EXPECT_EQ(shown.back(), (Shown{2, false}));
}

TEST(RenderScheduler, A_request_cancels_the_full_frame_in_flight_and_only_the_latest_state_is_shown) {
  int state = 1;
  std::vector<Shown> shown;
  std::atomic<bool> firstCancelled{false};
  Scheduler s(
      [&](bool coarse) -> Scheduler::Job {
        const int v = state;
        return [v, coarse, &firstCancelled](ProgressReporter& progress) {
          if (v == 1) { // runs until cancelled (or 10 s: then it is shown and the test fails)
            try {
              for (int i = 0; i < 10000; ++i) {
                progress.step(0, "frame");
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
              }
            } catch (const Cancelled&) {
              firstCancelled = true;
              throw;
            }
          }
          return coarse ? -v : v;
        };
      },
      [&](Scheduler::Scheduled&& f) { shown.push_back({f.frame, f.coarse}); });
  s.request(false);
  state = 2;
  s.request(false); // cancels frame 1, waits
  state = 3;
  s.request(false); // replaces the waiting request: state 2 is never rendered
  runUntil([&] { return !shown.empty(); });
  s.wait();
  for (int i = 0; i < 50; ++i) QCoreApplication::processEvents();
  EXPECT_TRUE(firstCancelled);
  EXPECT_EQ(shown, (std::vector<Shown>{{3, false}}));
  EXPECT_EQ(s.started(), 2);
}

TEST(RenderScheduler, A_coarse_frame_in_flight_finishes_so_that_a_drag_keeps_showing_frames) {
  int state = 1;
  std::atomic<bool> release{false};
  std::vector<Shown> shown;
  Scheduler s(
      [&](bool coarse) -> Scheduler::Job {
        const int v = state;
        return [v, coarse, &release](ProgressReporter& progress) {
          while (v == 1 && !release) {
            progress.step(0, "frame"); // a cancel would throw here and frame 1 would not show
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
          return coarse ? -v : v;
        };
      },
      [&](Scheduler::Scheduled&& f) { shown.push_back({f.frame, f.coarse}); });
  s.setDragging(true);
  s.request(true);
  state = 2;
  s.request(true);
  state = 3;
  s.request(true);
  release = true;
  runUntil([&] { return shown.size() >= 2; });
  EXPECT_EQ(shown, (std::vector<Shown>{{-1, true}, {-3, true}}));
}

TEST(RenderScheduler, Cancel_stops_the_frame_in_flight_and_nothing_is_shown) {
  std::vector<Shown> shown;
  std::atomic<bool> cancelled{false};
  Scheduler s(
      [&cancelled](bool) -> Scheduler::Job {
        return [&cancelled](ProgressReporter& progress) {
          try {
            for (int i = 0; i < 10000; ++i) {
              progress.step(0, "frame");
              std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
          } catch (const Cancelled&) {
            cancelled = true;
            throw;
          }
          return 1;
        };
      },
      [&](Scheduler::Scheduled&& f) { shown.push_back({f.frame, f.coarse}); });
  s.request(false);
  s.cancel(); // returns once the job has stopped
  EXPECT_TRUE(cancelled);
  for (int i = 0; i < 50; ++i) QCoreApplication::processEvents();
  EXPECT_TRUE(shown.empty());
  // An empty job (nothing to render) starts nothing.
  Scheduler none([](bool) { return Scheduler::Job(); }, [&](Scheduler::Scheduled&&) { ADD_FAILURE(); });
  none.request(false);
  EXPECT_EQ(none.started(), 0);
}
