"""Planner + sim + robot_state_publisher from ros/launch/planner_sim.launch close the loop: the
planner plans from the simulator's odometry, the simulator flies the plan, and for 5 s the
odometry follows the trajectory within 0.05 m; TF and the morph joint states are published."""
import bisect

from ros_harness import generous_pipeline, DEMO_GOAL, DEMO_START, Latest, RosTest, check, pose_goal, wait_for

FOLLOW_S = 5.0
TOLERANCE_M = 0.05


def reference_at(traj, tau):
    """Trajectory position at tau (s from its stamp), linear between the 10 ms samples."""
    times = [p.time_from_start.to_sec() for p in traj.points]
    i = min(max(bisect.bisect_right(times, tau) - 1, 0), len(times) - 2)
    u = min(max((tau - times[i]) / (times[i + 1] - times[i]), 0.0), 1.0)
    a, b = traj.points[i].transforms[0].translation, traj.points[i + 1].transforms[0].translation
    return [a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.z + u * (b.z - a.z)]


def main():
    with RosTest("closed_loop") as t:
        import rospy
        from geometry_msgs.msg import PoseStamped
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import JointState
        from tf2_msgs.msg import TFMessage
        from trajectory_msgs.msg import MultiDOFJointTrajectory

        pipeline = generous_pipeline(t.scratch)
        t.start(["roslaunch", "--wait", "morphplan", "planner_sim.launch", "pipeline:=" + pipeline], "roslaunch")
        odom = Latest("/odom", Odometry)
        traj = Latest("/morphplan_planner/trajectory", MultiDOFJointTrajectory)
        joints = Latest("/joint_states", JointState)
        tf = Latest("/tf", TFMessage)
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        wait_for(lambda: odom.count() > 20, 60, "odometry from the sim node")
        wait_for(lambda: goal_pub.get_num_connections() > 0, 30, "the planner to subscribe to the goal")
        wait_for(lambda: traj.sub.get_num_connections() > 0, 10, "the trajectory subscription")
        hover = odom.last().pose.pose.position
        check(abs(hover.x - DEMO_START[0]) < 0.02 and abs(hover.y - DEMO_START[1]) < 0.02 and
              abs(hover.z - DEMO_START[2]) < 0.02, "the sim hovers at the scene start")

        goal_pub.publish(pose_goal(DEMO_GOAL))
        wait_for(lambda: traj.count() > 0, 60, "a trajectory")
        plan = traj.last()
        first = plan.points[0].transforms[0].translation
        check(abs(first.x - hover.x) < 0.02 and abs(first.y - hover.y) < 0.02 and abs(first.z - hover.z) < 0.02,
              "the plan starts at the odometry")
        start = plan.header.stamp
        wait_for(lambda: (odom.last().header.stamp - start).to_sec() >= FOLLOW_S, 60, "5 s of flight")

        worst, n = 0.0, 0
        for m in list(odom.messages):
            tau = (m.header.stamp - start).to_sec()
            if tau < 0.0 or tau > FOLLOW_S:
                continue
            ref = reference_at(plan, tau)
            p = m.pose.pose.position
            worst = max(worst, ((p.x - ref[0]) ** 2 + (p.y - ref[1]) ** 2 + (p.z - ref[2]) ** 2) ** 0.5)
            n += 1
        print("%d odometry messages over %.1f s, max error %.4f m" % (n, FOLLOW_S, worst), flush=True)
        check(n >= 0.9 * FOLLOW_S * 100, "odometry at 100 Hz of simulated time")
        check(worst <= TOLERANCE_M, "the odometry follows the trajectory within %.2f m (max %.4f m)" %
              (TOLERANCE_M, worst))
        moved = odom.last().pose.pose.position
        check(((moved.x - hover.x) ** 2 + (moved.y - hover.y) ** 2) ** 0.5 > 1.0, "the robot has flown")
        names = joints.last().name
        check(set(names) == {"morph", "morph_2", "morph_3", "morph_4"}, "joint states of morph and its mimics")
        frames = {(x.header.frame_id, x.child_frame_id) for m in tf.messages for x in m.transforms}
        check(("world", "base_link") in frames, "TF world -> base_link")
        check(len(frames) > 1, "robot_state_publisher publishes the ring's links (%d frame pairs)" % len(frames))


if __name__ == "__main__":
    main()
