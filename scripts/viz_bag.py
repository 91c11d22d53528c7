#!/usr/bin/python3
"""Renders a recorded run offscreen: plays the bag (use_sim_time) into rviz under Xvfb with
software GL, records the screen as an MP4 (ffmpeg x11grab) and writes PNG keyframes, one
at each task phase found in the bag's /pick_place/feedback (observe, servo, grasp, place,
home: the middle of the phase's first occurrence), or at the start, middle and end of a
bag without task feedback (a quarter in, the middle, the end). Then the plots of plot_bag.py.

Usage: viz_bag.py --bag BAG [--out DIR] [--rate R] [--fps N] [--empty]
  --out    where the MP4 and PNGs go (default: next to the bag, <bag>_viz/)
  --empty  render rviz on the empty scene (no bag played) to DIR/empty.png: the reference
           frame the tests compare a rendered run against
Exit status 2 with a one-line reason for a missing, unreadable or empty bag.
Everything runs on its own ROS master (a free port) and X display; nothing is left running.
"""
import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
PHASES = ["observe", "servo", "grasp", "place", "home"]
WIDTH, HEIGHT = 1280, 720


def fail(msg):
    print("viz: " + msg, file=sys.stderr)
    sys.exit(2)


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def free_display():
    for n in range(90, 200):
        if not os.path.exists("/tmp/.X%d-lock" % n) and not os.path.exists("/tmp/.X11-unix/X%d" % n):
            return n
    fail("no free X display number in :90..:199")


def read_bag(path):
    """(start, end, topics, phase_times) of the bag; fails clearly when it cannot be read."""
    if not os.path.isfile(path):
        fail("no bag at %s" % path)
    import rosbag
    try:
        bag = rosbag.Bag(path)
    except Exception as e:  # rosbag raises ROSBagException, ROSBagFormatException, ...
        fail("%s is not a readable bag: %s" % (path, e))
    with bag:
        info = bag.get_type_and_topic_info()
        topics = set(info.topics.keys())
        if bag.get_message_count() == 0:
            fail("%s holds no messages" % path)
        if "/tf" not in topics:
            fail("%s has no /tf: the robot cannot be shown" % path)
        start, end = bag.get_start_time(), bag.get_end_time()
        # The run ends 2 s after the task's last result: a recorder outlives the run while
        # the launch shuts down (the idle simulator's clock runs on, ~13x real time).
        if "/pick_place/result" in topics:
            last = max(t.to_sec() for _, _, t in bag.read_messages(topics=["/pick_place/result"]))
            end = min(end, last + 2.0)
        states = []  # (t, state) at every change
        if "/pick_place/feedback" in topics:
            for _, m, t in bag.read_messages(topics=["/pick_place/feedback"]):
                if not states or states[-1][1] != m.feedback.state:
                    states.append((t.to_sec(), m.feedback.state))
    return start, end, sorted(topics), states


def keyframe_times(start, end, states):
    """{name: bag time} of the keyframes."""
    if not states:
        # "start" a quarter in: rviz needs a moment of played tf before it draws the robot.
        return {"start": start + 0.25 * (end - start), "middle": 0.5 * (start + end), "end": end - 0.05 * (end - start)}
    out = {}
    for i, (t, s) in enumerate(states):
        if s in PHASES and s not in out:
            t_next = states[i + 1][0] if i + 1 < len(states) else end
            out[s] = 0.5 * (t + t_next)
    return out


class ClockWatcher:
    """The latest /clock the player publishes (a rospy node on the session's master)."""

    def __init__(self, master_uri):
        os.environ["ROS_MASTER_URI"] = master_uri
        os.environ["ROS_IP"] = "127.0.0.1"
        import rospy
        from rosgraph_msgs.msg import Clock
        rospy.init_node("viz_bag_clock", anonymous=True, disable_signals=True)
        self.now = 0.0
        rospy.Subscriber("/clock", Clock, self.on_clock, queue_size=1)

    def on_clock(self, m):
        self.now = m.clock.to_sec()


class Session:
    """Xvfb, a ROS master, the markers node and rviz; torn down by close()."""

    def __init__(self, log_dir):
        self.procs = []
        self.display = free_display()
        self.port = free_port()
        self.env = dict(os.environ, DISPLAY=":%d" % self.display, LIBGL_ALWAYS_SOFTWARE="1",
                        ROS_MASTER_URI="http://127.0.0.1:%d" % self.port, ROS_IP="127.0.0.1",
                        ROS_HOSTNAME="127.0.0.1")
        self.env.pop("ROS_NAMESPACE", None)
        self.log = open(os.path.join(log_dir, "viz.log"), "w")
        try:
            self.bring_up()
        except BaseException:
            self.close()
            raise

    def bring_up(self):
        self.start(["Xvfb", ":%d" % self.display, "-screen", "0", "%dx%dx24" % (WIDTH, HEIGHT), "-nolisten", "tcp"])
        self.start(["roscore", "-p", str(self.port)])
        self.wait_for_master()
        import rosgraph
        master = rosgraph.Master("/viz_bag", master_uri=self.env["ROS_MASTER_URI"])
        master.setParam("/use_sim_time", True)
        with open(os.path.join(ROOT, "urdf", "iiwa14_2f85.urdf")) as f:
            master.setParam("/robot_description", f.read())
        self.start([sys.executable, os.path.join(ROOT, "scripts", "viz_markers.py"),
                    "_config_dir:=" + os.path.join(ROOT, "config")])
        rviz = self.start(["rviz", "-d", os.path.join(ROOT, "config", "vpp.rviz")])
        # rviz subscribes to its displays' topics once its window and displays are up (a
        # loaded machine takes tens of seconds); then a moment to draw.
        deadline = time.time() + 120
        while not self.rviz_subscribed(master):
            if rviz.poll() is not None:
                fail("rviz exited at start (see %s)" % self.log.name)
            if time.time() > deadline:
                fail("rviz did not come up in 120 s (see %s)" % self.log.name)
            time.sleep(0.5)
        time.sleep(3)

    @staticmethod
    def rviz_subscribed(master):
        _, subscribers, _ = master.getSystemState()
        return any(topic == "/vpp_viz/markers" and any("rviz" in n for n in nodes) for topic, nodes in subscribers)

    def subscribed_topics(self):
        import rosgraph
        _, subscribers, _ = rosgraph.Master("/viz_bag", master_uri=self.env["ROS_MASTER_URI"]).getSystemState()
        return {topic for topic, nodes in subscribers if nodes}

    def start(self, cmd, **kw):
        p = subprocess.Popen(cmd, env=self.env, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True, **kw)
        self.procs.append(p)
        return p

    def wait_for_master(self):
        for _ in range(100):
            if subprocess.run(["rosparam", "list"], env=self.env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL).returncode == 0:
                return
            time.sleep(0.2)
        fail("the ROS master on port %d did not come up" % self.port)

    def grab(self, png):
        # PNG24: always RGB (ImageMagick writes a grey frame, say the empty scene, as greyscale).
        subprocess.run(["import", "-display", ":%d" % self.display, "-window", "root", "PNG24:" + png], env=self.env,
                       check=True, stdout=self.log, stderr=subprocess.STDOUT)

    def close(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
        deadline = time.time() + 10
        for p in reversed(self.procs):
            try:
                p.wait(max(0.1, deadline - time.time()))
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
        self.log.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bag", required=True)
    ap.add_argument("--out")
    ap.add_argument("--rate", type=float, default=1.0, help="bag seconds per wall second")
    ap.add_argument("--fps", type=int, default=10)
    ap.add_argument("--empty", action="store_true")
    a = ap.parse_args()
    for tool in ["Xvfb", "rviz", "roscore", "ffmpeg", "import"]:
        if shutil.which(tool) is None:
            fail("%s is not installed (make deps installs it)" % tool)
    if a.empty:
        out = a.out or "."
        os.makedirs(out, exist_ok=True)
        s = Session(out)
        try:
            s.grab(os.path.join(out, "empty.png"))
        finally:
            s.close()
        print("viz: %s" % os.path.join(out, "empty.png"))
        return
    bag = os.path.abspath(a.bag)
    start, end, topics, states = read_bag(bag)
    out = a.out or os.path.splitext(bag)[0] + "_viz"
    os.makedirs(out, exist_ok=True)
    keys = keyframe_times(start, end, states)
    s = Session(out)
    try:
        video = os.path.join(out, "run.mp4")
        duration = (end - start) / a.rate + 1.0
        ffmpeg = s.start(["ffmpeg", "-y", "-loglevel", "error", "-f", "x11grab", "-framerate", str(a.fps),
                          "-video_size", "%dx%d" % (WIDTH, HEIGHT), "-i", ":%d" % s.display, "-t", "%.2f" % duration,
                          "-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p", "-r", str(a.fps),
                          "-fps_mode", "cfr", video])
        # What rviz and the markers node draw from (rosbag play publishes its own /clock); the
        # player holds its first message until each has its subscriber connected, so that rviz
        # has the bag's tf from its start (on a loaded machine connections take seconds).
        subscribed = s.subscribed_topics()
        play_topics = [t for t in topics if t != "/clock" and t in subscribed]
        if not play_topics:
            fail("rviz subscribes to none of the bag's topics (%s)" % ", ".join(topics))
        player = s.start(["rosbag", "play", "--clock", "-q", "--wait-for-subscribers", "-r", str(a.rate), "-u",
                          "%.3f" % (end - start), bag, "--topics"] + play_topics)
        # Keyframes: a screenshot when the played clock passes each one's time.
        pending = sorted((t, name) for name, t in keys.items())
        clock = ClockWatcher(s.env["ROS_MASTER_URI"])
        while player.poll() is None:
            while pending and clock.now >= pending[0][0]:
                s.grab(os.path.join(out, "key_%s.png" % pending.pop(0)[1]))
            time.sleep(0.02)
        while pending:  # past the bag's end: the last frame
            s.grab(os.path.join(out, "key_%s.png" % pending.pop(0)[1]))
        if player.returncode != 0:
            fail("rosbag play failed (see %s)" % os.path.join(out, "viz.log"))
        ffmpeg.wait(timeout=duration + 60)
        if ffmpeg.returncode != 0 or not os.path.isfile(video):
            fail("ffmpeg did not write %s (see %s)" % (video, os.path.join(out, "viz.log")))
    finally:
        s.close()
    print("viz: %s (%.1f s of bag at %.1fx, %d fps) and keyframes %s" % (video, end - start, a.rate, a.fps,
                                                                        ", ".join(sorted(keys))))
    plots = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot_bag.py"), bag, out])
    if plots.returncode != 0:
        fail("plot_bag.py failed")


if __name__ == "__main__":
    main()
