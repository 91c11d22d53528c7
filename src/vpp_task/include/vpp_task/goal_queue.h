// GoalQueue: the goals an action server has received and not yet started, in arrival order
// (never by their stamps), at most `capacity` of them. Thread-safe; pop waits.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace vpp_task {

template <class Goal>
class GoalQueue {
 public:
  explicit GoalQueue(std::size_t capacity) : capacity_(capacity) {}

  // False when `capacity` goals already wait, or the queue is closed.
  bool push(const std::string& id, Goal goal) {
    {
      std::lock_guard<std::mutex> l(mutex_);
      if (closed_ || waiting_.size() >= capacity_) return false;
      waiting_.emplace_back(id, std::move(goal));
    }
    cv_.notify_one();
    return true;
  }

  // The oldest goal, waiting for one; false once closed.
  bool pop(Goal* goal) {
    std::unique_lock<std::mutex> l(mutex_);
    cv_.wait(l, [this] { return closed_ || !waiting_.empty(); });
    if (closed_) return false;
    *goal = std::move(waiting_.front().second);
    waiting_.pop_front();
    return true;
  }

  // Takes the waiting goal `id` out; false when none waits by that id.
  bool remove(const std::string& id, Goal* goal) {
    std::lock_guard<std::mutex> l(mutex_);
    for (auto it = waiting_.begin(); it != waiting_.end(); ++it) {
      if (it->first != id) continue;
      *goal = std::move(it->second);
      waiting_.erase(it);
      return true;
    }
    return false;
  }

  std::vector<std::string> ids() const {
    std::lock_guard<std::mutex> l(mutex_);
    std::vector<std::string> out;
    for (const auto& w : waiting_) out.push_back(w.first);
    return out;
  }

  // Wakes pop for good; later pushes are refused.
  void close() {
    {
      std::lock_guard<std::mutex> l(mutex_);
      closed_ = true;
    }
    cv_.notify_all();
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<std::string, Goal>> waiting_;
  bool closed_ = false;
};

// The node that sent an actionlib goal, from its id: actionlib's clients (C++ and Python)
// make ids "<caller node>-<count>-<stamp>". Empty for an id of another form.
inline std::string goalCaller(const std::string& goal_id) {
  const auto stamp = goal_id.rfind('-');
  if (stamp == std::string::npos || stamp == 0) return "";
  const auto count = goal_id.rfind('-', stamp - 1);
  if (count == std::string::npos || count == 0) return "";
  return goal_id.substr(0, count);
}

}  // namespace vpp_task
