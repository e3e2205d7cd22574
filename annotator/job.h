// job.h — background work: one worker thread per job, cancellable, with
// progress the UI reads every frame and a result it reads once done.
//
// [SECTION] JobControl (what the worker sees)
// [SECTION] Job<T> (what the UI holds)
//
// Contract
// - A Job starts its worker in the constructor and joins it in the
//   destructor (after asking it to cancel): a Job never outlives its thread
//   and no thread outlives its Job.
// - The worker reports progress through JobControl::report(); the UI reads a
//   consistent {fraction, message} pair with progress() (no tearing: both
//   travel under one mutex).
// - Cancellation is cooperative: cancel() sets a flag the worker polls with
//   cancelled(); a worker that returns after cancel() still publishes its
//   result, and state() says Cancelled.
// - The result is published as shared_ptr<const T> once the worker returns;
//   an exception thrown by the worker is caught and kept as an exception_ptr
//   (error_message() gives its what()). Nothing escapes the worker thread.
// - GUI code never starts a std::thread itself: all background work is a Job.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace hdcg {

// [SECTION] JobControl
struct JobProgress {
  float fraction = 0;   // 0..1; < 0 when the worker cannot tell (indeterminate)
  std::string message;  // "reading example_0012.json"
};

class JobControl {
 public:
  bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }
  void report(float fraction, std::string message = {});  // thread-safe; called by the worker
  JobProgress progress() const;                           // thread-safe; read by the UI
  void cancel() { cancel_ = true; }

 private:
  std::atomic<bool> cancel_{false};
  mutable std::mutex m_;
  JobProgress p_;
};

inline void JobControl::report(float fraction, std::string message) {
  std::lock_guard<std::mutex> l(m_);
  p_.fraction = fraction;
  if (!message.empty()) p_.message = std::move(message);
}

inline JobProgress JobControl::progress() const {
  std::lock_guard<std::mutex> l(m_);
  return p_;
}

// [SECTION] Job<T>
enum class JobState { Running, Done, Failed, Cancelled };

template <class T>
class Job {
 public:
  using Work = std::function<T(JobControl&)>;
  Job(std::string name, Work work);  // starts the worker at once
  ~Job();                            // cancel(), then join
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  const std::string& name() const { return name_; }
  void cancel() { control_.cancel(); }
  void wait();                                       // blocks until the worker returned (tests, screenshots)
  bool running() const { return state() == JobState::Running; }
  JobState state() const { return state_.load(std::memory_order_acquire); }
  JobProgress progress() const { return control_.progress(); }
  std::shared_ptr<const T> result() const;           // null until Done/Cancelled, or when Failed
  std::exception_ptr error() const;                  // set when Failed
  std::string error_message() const;                 // what() of the error, "" when none

 private:
  std::string name_;
  JobControl control_;
  std::atomic<JobState> state_{JobState::Running};
  mutable std::mutex m_;
  std::shared_ptr<const T> result_;
  std::exception_ptr error_;
  std::thread worker_;  // last: started after every other member exists
};

template <class T>
Job<T>::Job(std::string name, Work work) : name_(std::move(name)) {
  worker_ = std::thread([this, work = std::move(work)] {
    std::shared_ptr<const T> r;
    std::exception_ptr e;
    try {
      r = std::make_shared<const T>(work(control_));
    } catch (...) {
      e = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> l(m_);
      result_ = std::move(r);
      error_ = e;
    }
    state_.store(e ? JobState::Failed : control_.cancelled() ? JobState::Cancelled : JobState::Done,
                 std::memory_order_release);
  });
}

template <class T>
Job<T>::~Job() {
  control_.cancel();
  if (worker_.joinable()) worker_.join();
}

template <class T>
void Job<T>::wait() {
  if (worker_.joinable()) worker_.join();
}

template <class T>
std::shared_ptr<const T> Job<T>::result() const {
  std::lock_guard<std::mutex> l(m_);
  return result_;
}

template <class T>
std::exception_ptr Job<T>::error() const {
  std::lock_guard<std::mutex> l(m_);
  return error_;
}

template <class T>
std::string Job<T>::error_message() const {
  std::exception_ptr e = error();
  if (!e) return "";
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "unknown error";
  }
}

}  // namespace hdcg
