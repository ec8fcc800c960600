"""What every ROS test shares: its own roscore on a free localhost port, with ROS_MASTER_URI and
ROS_HOME in a scratch folder, the nodes it starts, and their clean stop by process id.

Run under /usr/bin/python3 (Debian's rospy). The test's CMakeLists passes the paths in the
environment: MORPHPLAN_CLI, MORPHPLAN_ROS_PACKAGE_DIR, MORPHPLAN_SOURCE_DIR.
"""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xmlrpc.client

SOURCE = os.environ["MORPHPLAN_SOURCE_DIR"]
CLI = os.environ["MORPHPLAN_CLI"]
PACKAGE_DIR = os.environ["MORPHPLAN_ROS_PACKAGE_DIR"]
DEMO_SCENE = os.path.join(SOURCE, "configs/scenes/geb079_demo.yaml")
DEMO_MAP = os.path.join(SOURCE, "configs/maps/geb079.bt")
DEFAULT_PIPELINE = os.path.join(SOURCE, "configs/pipelines/default.yaml")
DEMO_START = (1.6, 3.0, 1.2)
DEMO_GOAL = (21.4, -3.8, 1.2)


def generous_pipeline(scratch):
    """configs/pipelines/default.yaml with time budgets far above its run time. The node and the
    CLI must give the same samples; on a loaded machine the shipped 1 s front-end budget can
    run out in one of them and not the other, so the comparison would measure the load."""
    with open(DEFAULT_PIPELINE) as f:
        lines = f.read().split("\n")
    budget = [i for i, line in enumerate(lines) if line.startswith("time_budget_s:")]
    if len(budget) != 1:
        fail("%s: expected one time_budget_s line" % DEFAULT_PIPELINE)
    lines[budget[0]] = "time_budget_s: {frontend: 30.0, optimizer: 30.0, total: 90.0}"
    path = os.path.join(scratch, "default_generous.yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return path


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def fail(message):
    print("FAIL: " + message, flush=True)
    raise SystemExit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok: " + message, flush=True)


class RosTest:
    """A roscore of its own plus the processes a test starts; use as a context manager."""

    def __init__(self, name):
        self.scratch = tempfile.mkdtemp(prefix="morphplan_ros_%s_" % name)
        self.port = free_port()
        self.env = dict(os.environ)
        self.env.update({
            "ROS_MASTER_URI": "http://127.0.0.1:%d" % self.port,
            "ROS_HOME": self.scratch,
            "ROS_LOG_DIR": os.path.join(self.scratch, "log"),
            "ROS_HOSTNAME": "127.0.0.1",
            "ROS_PACKAGE_PATH": os.path.dirname(PACKAGE_DIR),
        })
        self.env.pop("ROS_IP", None)
        # rospy in this process reads the same variables at init_node.
        os.environ.update({k: self.env[k] for k in
                           ("ROS_MASTER_URI", "ROS_HOME", "ROS_LOG_DIR", "ROS_HOSTNAME", "ROS_PACKAGE_PATH")})
        os.environ.pop("ROS_IP", None)
        self.procs = []

    def __enter__(self):
        self.start(["roscore", "-p", str(self.port)], "roscore")
        master = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"])
        deadline = time.time() + 30
        while True:
            try:
                code, _, _ = master.getSystemState("/morphplan_test")
                if code == 1:
                    break
            except OSError:
                pass
            if time.time() > deadline or self.procs[0].poll() is not None:
                fail("roscore did not start on port %d (log in %s)" % (self.port, self.scratch))
            time.sleep(0.1)
        import rospy
        rospy.init_node("morphplan_test", anonymous=True, disable_signals=True)
        return self

    def start(self, argv, logname):
        """Starts a process in its own session, output in the scratch folder."""
        log = open(os.path.join(self.scratch, logname + ".log"), "w")
        proc = subprocess.Popen(argv, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
        proc.logname = logname
        self.procs.append(proc)
        return proc

    def node(self, executable, name, params, remaps=()):
        """Starts one of our nodes with private parameters (`_key:=value`) and remappings."""
        argv = [os.path.join(PACKAGE_DIR, executable), "__name:=" + name]
        argv += ["_%s:=%s" % (k, v) for k, v in params.items()]
        argv += ["%s:=%s" % r for r in remaps]
        return self.start(argv, name)

    def log(self, logname):
        with open(os.path.join(self.scratch, logname + ".log")) as f:
            return f.read()

    def __exit__(self, *exc):
        if exc[0] is not None:
            for p in self.procs:
                print("---- %s log:\n%s" % (p.logname, self.log(p.logname)[-3000:]), flush=True)
        try:
            import rospy
            rospy.signal_shutdown("test done")
        except Exception:  # rospy was never initialised
            pass
        # Nodes first, roscore last; each by its own process id (its session holds its children).
        for p in reversed(self.procs):
            if p.poll() is None:
                os.kill(p.pid, signal.SIGINT)
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()
        if exc[0] is None:
            shutil.rmtree(self.scratch, ignore_errors=True)  # kept with its logs when the test failed
        else:
            print("scratch folder kept: " + self.scratch, flush=True)
        return False


def wait_for(predicate, timeout, what):
    deadline = time.time() + timeout
    while not predicate():
        if time.time() > deadline:
            fail("timed out after %.0f s waiting for %s" % (timeout, what))
        time.sleep(0.01)


def pose_goal(position, frame="world"):
    from geometry_msgs.msg import PoseStamped
    import rospy
    g = PoseStamped()
    g.header.frame_id = frame
    g.header.stamp = rospy.Time.now()
    g.pose.position.x, g.pose.position.y, g.pose.position.z = position
    g.pose.orientation.w = 1.0
    return g


class Latest:
    """Keeps every message of a topic."""

    def __init__(self, topic, msg_type):
        import rospy
        self.messages = []
        self.sub = rospy.Subscriber(topic, msg_type, self.messages.append, queue_size=1000)

    def count(self):
        return len(self.messages)

    def last(self):
        return self.messages[-1]


def run_cli(args, expect=0):
    r = subprocess.run([CLI] + args, capture_output=True, text=True)
    if r.returncode != expect:
        fail("morphplan %s exited %d, expected %d: %s" % (" ".join(args), r.returncode, expect, r.stderr))
    return r


def read_json(path):
    with open(path) as f:
        return json.load(f)


def plan_samples(plan_path):
    """The plan JSON's 100 Hz samples (stored column-wise) as one dict per sample."""
    cols = read_json(plan_path)["trajectory"]["samples"]
    keys = ("t", "p", "v", "a", "q", "omega", "r", "r_dot", "r_ddot")
    return [dict(zip(keys, values)) for values in zip(*(cols[k] for k in keys))]


def status_of(msg):
    return json.loads(msg.data)
