// rostest (adapters.test): the pick_place action's server against real action clients over
// a real master: goals past max_waiting refused as QUEUE_FULL, a waiting goal canceled
// dropped untouched, the running one canceled ending CANCELED, and the goals a dead process
// left answered INTERRUPTED before the server takes new ones.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <vpp_msgs/PickPlaceAction.h>

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "vpp_ros/waits.h"
#include "vpp_task/node/goal_record.h"
#include "vpp_task/node/goal_server.h"

namespace {

using Client = actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction>;
using State = actionlib::SimpleClientGoalState;

// One client per goal: a SimpleActionClient follows only the last goal it sent.
std::unique_ptr<Client> sendGoal(const std::string& server, int tag) {
  auto c = std::make_unique<Client>(server, false);
  EXPECT_TRUE(c->waitForServer(ros::Duration(10))) << server << " never came up";
  vpp_msgs::PickPlaceGoal g;
  g.tag_id = tag;
  c->sendGoal(g);
  return c;
}

bool ends(Client& c, double s = 10) { return c.waitForResult(ros::Duration(s)); }

vpp_msgs::PickPlaceResult failed(uint8_t code, const std::string& text) {
  vpp_msgs::PickPlaceResult r;
  r.success = false;
  r.error_code = code;
  r.message = text;
  r.verified_err = -1;
  return r;
}

// The server's goals taken on another thread as the task's loop takes them: the next one
// only once the last has been finished (`finished()`).
struct Taker {
  explicit Taker(vpp_task_node::GoalServer& s)
      : server(s), thread([this, &s] {
          vpp_msgs::PickPlaceGoalConstPtr g;
          for (;;) {
            {
              std::unique_lock<std::mutex> l(mutex);
              cv.wait(l, [this] { return allowed > taken.size(); });
            }
            if (!s.next(&g)) return;
            std::lock_guard<std::mutex> l(mutex);
            taken.push_back(g->tag_id);
          }
        }) {}
  ~Taker() {  // closes the server, so that a test ended early does not hang
    server.close();
    finished();
    thread.join();
  }
  void finished() {
    std::lock_guard<std::mutex> l(mutex);
    ++allowed;
    cv.notify_all();
  }
  std::size_t count() {
    std::lock_guard<std::mutex> l(mutex);
    return taken.size();
  }
  vpp_task_node::GoalServer& server;
  std::mutex mutex;
  std::condition_variable cv;
  std::size_t allowed = 1;
  std::vector<int> taken;
  std::thread thread;
};

TEST(GoalServer, GoalsBeyondMaxWaitingAreRefusedQueueFullAndAWaitingOneCanceledIsDroppedUntouched) {
  ros::NodeHandle nh("gs_queue");
  vpp_task_node::GoalRecord record;
  vpp_task_node::GoalServer server(nh, 1, record);
  server.start("");
  Taker taker(server);
  auto running = sendGoal("gs_queue/pick_place", 1);
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return taker.count() == 1; }, 0, 10));
  auto waiting = sendGoal("gs_queue/pick_place", 2);
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return waiting->getState() == State::PENDING; }, 0, 10));
  auto refused = sendGoal("gs_queue/pick_place", 3);
  ASSERT_TRUE(ends(*refused));
  EXPECT_EQ(refused->getState(), State::REJECTED);
  EXPECT_EQ(refused->getResult()->error_code, vpp_msgs::PickPlaceResult::QUEUE_FULL);
  EXPECT_NE(refused->getResult()->message.find("2 goals are already running or waiting"), std::string::npos)
      << refused->getResult()->message;

  waiting->cancelGoal();
  ASSERT_TRUE(ends(*waiting));
  EXPECT_EQ(waiting->getState(), State::RECALLED) << "canceled before it was accepted";
  EXPECT_EQ(waiting->getResult()->error_code, vpp_msgs::PickPlaceResult::CANCELED);
  EXPECT_EQ(waiting->getResult()->message, "canceled before it started: nothing was done");

  vpp_msgs::PickPlaceResult done;
  done.success = true;
  server.finish(done);
  taker.finished();
  ASSERT_TRUE(ends(*running));
  EXPECT_EQ(running->getState(), State::SUCCEEDED);
  server.close();
  EXPECT_EQ(taker.count(), 1u) << "the canceled goal was never started";
  EXPECT_FALSE(vpp_task_node::GoalRecord().interrupted());
}

TEST(GoalServer, TheRunningGoalCanceledIsToldAndEndsCanceledUnlessItSucceeded) {
  ros::NodeHandle nh("gs_cancel");
  vpp_task_node::GoalRecord record;
  vpp_task_node::GoalServer server(nh, 2, record);
  server.start("");
  Taker taker(server);
  auto first = sendGoal("gs_cancel/pick_place", 1);
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return first->getState() == State::ACTIVE; }, 0, 10));
  EXPECT_FALSE(server.cancelRequested());
  first->cancelGoal();
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return server.cancelRequested(); }, 0, 10));
  server.finish(failed(vpp_msgs::PickPlaceResult::PLANNING_FAILED, "stopped at its next step"));
  taker.finished();
  ASSERT_TRUE(ends(*first));
  EXPECT_EQ(first->getState(), State::PREEMPTED);
  EXPECT_EQ(first->getResult()->error_code, vpp_msgs::PickPlaceResult::CANCELED);
  EXPECT_FALSE(server.cancelRequested()) << "the next goal starts uncanceled";

  auto second = sendGoal("gs_cancel/pick_place", 2);
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return second->getState() == State::ACTIVE; }, 0, 10));
  second->cancelGoal();
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return server.cancelRequested(); }, 0, 10));
  vpp_msgs::PickPlaceResult done;
  done.success = true;
  server.finish(done);
  taker.finished();
  ASSERT_TRUE(ends(*second));
  EXPECT_EQ(second->getState(), State::SUCCEEDED) << "a goal done before its cancel was seen is done";

  auto third = sendGoal("gs_cancel/pick_place", 3);
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return third->getState() == State::ACTIVE; }, 0, 10));
  server.finish(failed(vpp_msgs::PickPlaceResult::NO_OBJECT_SEEN, "nothing in view"));
  taker.finished();
  ASSERT_TRUE(ends(*third));
  EXPECT_EQ(third->getState(), State::ABORTED);
  EXPECT_EQ(third->getResult()->error_code, vpp_msgs::PickPlaceResult::NO_OBJECT_SEEN);
  server.close();
}

TEST(GoalServer, TheGoalsOfADeadProcessAreAnsweredInterruptedBeforeNewOnesAreTaken) {
  const std::string me = ros::this_node::getName();
  {
    vpp_task_node::GoalRecord dead;
    dead.setGoalActive(true);
    dead.setGoals(me + "-1-1.0", {me + "-2-1.0"});
  }
  std::mutex mutex;
  std::map<std::string, vpp_msgs::PickPlaceActionResult> answers;
  ros::NodeHandle nh("gs_orphans");
  ros::Subscriber sub = nh.subscribe<vpp_msgs::PickPlaceActionResult>(
      "pick_place/result", 10, [&](const vpp_msgs::PickPlaceActionResultConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        answers[m->status.goal_id.id] = *m;
      });
  vpp_task_node::GoalRecord record;
  ASSERT_TRUE(record.interrupted());
  vpp_task_node::GoalServer server(nh, 2, record);
  server.start("the arm was left where it stood");
  ASSERT_TRUE(vpp_ros::waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(mutex);
        return answers.size() == 2;
      },
      0, 10));
  {
    std::lock_guard<std::mutex> l(mutex);
    const auto& running = answers[me + "-1-1.0"];
    EXPECT_EQ(running.status.status, actionlib_msgs::GoalStatus::ABORTED);
    EXPECT_EQ(running.result.error_code, vpp_msgs::PickPlaceResult::INTERRUPTED);
    EXPECT_NE(running.result.message.find("the arm was left where it stood"), std::string::npos);
    const auto& waiting = answers[me + "-2-1.0"];
    EXPECT_EQ(waiting.result.error_code, vpp_msgs::PickPlaceResult::INTERRUPTED);
    EXPECT_NE(waiting.result.message.find("nothing was done"), std::string::npos);
  }
  EXPECT_TRUE(vpp_task_node::GoalRecord().orphanWaiting().empty()) << "answered once, then forgotten";
  record.setGoalActive(false);
  Taker taker(server);
  auto fresh = sendGoal("gs_orphans/pick_place", 4);
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return taker.count() == 1; }, 0, 10));
  server.finish(failed(vpp_msgs::PickPlaceResult::NO_OBJECT_SEEN, "nothing in view"));
  taker.finished();
  ASSERT_TRUE(ends(*fresh));
  EXPECT_EQ(fresh->getState(), State::ABORTED);
  server.close();
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_goal_server");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
