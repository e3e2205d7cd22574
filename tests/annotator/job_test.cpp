// Job<T>: a result, progress without tearing, cancellation, and an exception
// in the worker that reaches the UI as an error (never std::terminate).
#include "annotator/job.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace hdcg;

TEST(Job, PublishesItsResultOnceDone) {
  Job<std::vector<int>> job("squares", [](JobControl& c) {
    std::vector<int> v;
    for (int i = 0; i < 100; ++i) {
      v.push_back(i * i);
      c.report(static_cast<float>(i + 1) / 100, "square " + std::to_string(i));
    }
    return v;
  });
  job.wait();
  EXPECT_EQ(job.state(), JobState::Done);
  ASSERT_NE(job.result(), nullptr);
  EXPECT_EQ(job.result()->size(), 100u);
  EXPECT_EQ((*job.result())[9], 81);
  EXPECT_FLOAT_EQ(job.progress().fraction, 1.0f);
  EXPECT_EQ(job.progress().message, "square 99");
  EXPECT_EQ(job.error(), nullptr);
  EXPECT_EQ(job.error_message(), "");
}

TEST(Job, AnExceptionInTheWorkerIsKeptAsTheJobsError) {
  Job<int> job("fails", [](JobControl&) -> int { throw std::runtime_error("corpus/x.json:3: bad value"); });
  job.wait();
  EXPECT_EQ(job.state(), JobState::Failed);
  EXPECT_EQ(job.result(), nullptr);
  ASSERT_NE(job.error(), nullptr);
  EXPECT_EQ(job.error_message(), "corpus/x.json:3: bad value");
  Job<int> odd("throws an int", [](JobControl&) -> int { throw 42; });
  odd.wait();
  EXPECT_EQ(odd.state(), JobState::Failed);
  EXPECT_EQ(odd.error_message(), "unknown error");
}

TEST(Job, CancelStopsACooperativeWorker) {
  std::atomic<bool> started{false};
  Job<long> job("spins", [&](JobControl& c) {
    started = true;
    long n = 0;
    while (!c.cancelled()) ++n, std::this_thread::yield();
    return n;
  });
  while (!started) std::this_thread::yield();
  EXPECT_TRUE(job.running());
  job.cancel();
  job.wait();
  EXPECT_EQ(job.state(), JobState::Cancelled);
  ASSERT_NE(job.result(), nullptr);  // what it had when it stopped
}

TEST(Job, DestroyingARunningJobCancelsAndJoinsIt) {
  std::atomic<bool> finished{false};
  {
    Job<int> job("long", [&](JobControl& c) {
      for (int i = 0; i < 100000 && !c.cancelled(); ++i) std::this_thread::sleep_for(std::chrono::microseconds(50));
      finished = true;
      return 1;
    });
  }
  EXPECT_TRUE(finished.load());  // the destructor waited for the worker
}

TEST(Job, ProgressIsReadConsistentlyWhileTheWorkerWrites) {
  // The worker writes pairs (k/1000, "k"); every read must see a matching pair.
  Job<int> job("counts", [](JobControl& c) {
    for (int k = 0; k <= 20000; ++k) c.report(static_cast<float>(k % 1000) / 1000, std::to_string(k % 1000));
    return 0;
  });
  int checked = 0;
  while (job.running() || checked == 0) {
    JobProgress p = job.progress();
    if (!p.message.empty()) {
      EXPECT_EQ(std::to_string(static_cast<int>(p.fraction * 1000 + 0.5f)), p.message);
      ++checked;
    }
  }
  job.wait();
  EXPECT_GT(checked, 0);
}
