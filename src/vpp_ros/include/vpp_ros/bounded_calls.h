// Service calls that cannot hold their caller: each call runs on a thread of its own and is
// given up after a timeout (wall time), left to finish on its own copy of the request; the
// calls given up on and not answered yet are counted per service, and with `max_abandoned`
// of them still waiting a call to that service is refused at once, so a server that never
// answers costs at most that many threads. Connections are persistent (no master lookup per
// call) and remade after a failure.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace vpp_ros {

class BoundedCalls {
 public:
  BoundedCalls(double timeout_s, int max_abandoned, std::string log_name)
      : timeout_s_(timeout_s), max_abandoned_(max_abandoned), log_name_(std::move(log_name)) {}

  // One call; false with the reason in `why` when it failed, was refused or timed out.
  // A call on a reused connection that fails is made once more on a new one (the server
  // restarted since the connection was made).
  template <class Service>
  bool callOnce(const std::string& name, Service& s, std::string* why);

  // callOnce, and when that fails, once more after the service is back (waited for up to
  // the timeout, at least 5 s: a respawned node takes seconds to serve again). For
  // stateless requests only: the first may still be running.
  template <class Service>
  bool callTwice(const std::string& name, Service& s, std::string* why);

  // The calls to `name` given up on and not answered yet.
  int abandoned(const std::string& name);
  double timeout() const { return timeout_s_; }

 private:
  template <class Service>
  ros::ServiceClient client(const std::string& name, bool* reused);
  void forget(const std::string& name);
  std::shared_ptr<std::atomic<int>> abandonedCounter(const std::string& name);

  const double timeout_s_;
  const int max_abandoned_;
  const std::string log_name_;
  std::mutex mutex_;  // clients_ and abandoned_
  std::map<std::string, ros::ServiceClient> clients_;
  std::map<std::string, std::shared_ptr<std::atomic<int>>> abandoned_;
};

template <class Service>
ros::ServiceClient BoundedCalls::client(const std::string& name, bool* reused) {
  std::lock_guard<std::mutex> l(mutex_);
  ros::ServiceClient& c = clients_[name];
  *reused = c.isValid();
  if (!*reused) c = ros::NodeHandle().serviceClient<Service>(name, true);
  return c;
}

template <class Service>
bool BoundedCalls::callOnce(const std::string& name, Service& s, std::string* why) {
  const std::shared_ptr<std::atomic<int>> abandoned = abandonedCounter(name);
  if (*abandoned >= max_abandoned_) {
    *why = "not called: " + std::to_string(abandoned->load()) + " earlier calls have not been answered";
    ROS_ERROR("%s: %s: %s", log_name_.c_str(), name.c_str(), why->c_str());
    return false;
  }
  struct Call {
    Service service;
    std::promise<bool> answered;
    std::mutex mutex;
    bool finished = false, given_up = false;  // under mutex
  };
  auto call = std::make_shared<Call>();
  call->service = s;
  std::future<bool> done = call->answered.get_future();
  bool reused = false;
  ros::ServiceClient c = client<Service>(name, &reused);
  std::thread([c, call, abandoned]() mutable {
    const bool ok = c.call(call->service);
    std::lock_guard<std::mutex> l(call->mutex);
    call->finished = true;
    if (call->given_up) --*abandoned;
    call->answered.set_value(ok);
  }).detach();
  if (done.wait_for(std::chrono::duration<double>(timeout_s_)) != std::future_status::ready) {
    std::lock_guard<std::mutex> l(call->mutex);
    if (!call->finished) {
      call->given_up = true;
      ++*abandoned;
      forget(name);  // the next call on a connection of its own, not queued behind this one
      char buf[64];
      std::snprintf(buf, sizeof buf, "no answer within %g s", timeout_s_);
      *why = buf;
      ROS_ERROR("%s: %s: %s", log_name_.c_str(), name.c_str(), buf);
      return false;
    }
  }
  if (!done.get()) {
    forget(name);
    if (reused) return callOnce(name, s, why);
    *why = "the call failed (no server, the connection dropped, or the server's callback threw: see its log)";
    return false;
  }
  s.response = call->service.response;
  return true;
}

template <class Service>
bool BoundedCalls::callTwice(const std::string& name, Service& s, std::string* why) {
  if (callOnce(name, s, why)) return true;
  const double wait = std::max(5.0, timeout_s_);
  ROS_WARN("%s: the call to %s failed or timed out; waiting up to %.0f s for it and asking once more",
           log_name_.c_str(), name.c_str(), wait);
  if (!ros::service::waitForService(name, ros::Duration(wait))) {
    *why = "not advertised again within " + std::to_string(static_cast<int>(wait)) + " s";
    return false;
  }
  return callOnce(name, s, why);
}

}  // namespace vpp_ros
