"""The planner node on the geb079 demo scene answers a goal with a path, a trajectory and a
radius trajectory, sample-for-sample equal to `morphplan plan` on the same inputs; the ~plan
service returns the same path."""
import os
import time

from ros_harness import (generous_pipeline, DEMO_GOAL, DEMO_SCENE, Latest, RosTest, check, pose_goal, plan_samples,
                         run_cli, status_of, wait_for)


def main():
    with RosTest("planner") as t:
        pipeline = generous_pipeline(t.scratch)
        import rospy
        from geometry_msgs.msg import PoseStamped
        from nav_msgs.msg import Path
        from nav_msgs.srv import GetPlan
        from std_msgs.msg import String
        from trajectory_msgs.msg import JointTrajectory, MultiDOFJointTrajectory

        plan_json = os.path.join(t.scratch, "plan.json")
        run_cli(["plan", "--scene", DEMO_SCENE, "--pipeline", pipeline, "--goal", "%g,%g,%g" % DEMO_GOAL,
                 "--out", plan_json])
        samples = plan_samples(plan_json)

        t.node("morphplan_planner_node", "morphplan_planner", {"pipeline": pipeline, "map": DEMO_SCENE})
        path, traj, radius = (Latest("/morphplan_planner/path", Path),
                              Latest("/morphplan_planner/trajectory", MultiDOFJointTrajectory),
                              Latest("/morphplan_planner/radius", JointTrajectory))
        status = Latest("/morphplan_planner/status", String)
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        rospy.wait_for_service("/morphplan_planner/plan", timeout=30)
        wait_for(lambda: goal_pub.get_num_connections() > 0, 10, "the node to subscribe to the goal")
        wait_for(lambda: path.sub.get_num_connections() > 0 and radius.sub.get_num_connections() > 0, 10,
                 "subscriptions")

        sent = time.time()
        goal_pub.publish(pose_goal(DEMO_GOAL))
        wait_for(lambda: traj.count() and radius.count() and path.count() and status.count(), 60, "the plan")
        latency = time.time() - sent
        summary = status_of(status.last())
        print("goal answered in %.2f s (planner wall time %.2f s)" % (latency, summary["wall_time_s"]), flush=True)
        check(summary["status"] == "success", "status reports success")

        pts, rpts, poses = traj.last().points, radius.last().points, path.last().poses
        check(len(pts) == len(samples) == len(rpts) == len(poses),
              "%d trajectory, %d radius, %d path samples, %d in plan JSON" % (len(pts), len(rpts), len(poses),
                                                                              len(samples)))
        check(traj.last().header.stamp == radius.last().header.stamp, "trajectory and radius share a stamp")
        mismatches = 0
        for s, p, r, pose in zip(samples, pts, rpts, poses):
            tf, vel, acc = p.transforms[0], p.velocities[0], p.accelerations[0]
            got = [p.time_from_start.to_sec(), tf.translation.x, tf.translation.y, tf.translation.z,
                   vel.linear.x, vel.linear.y, vel.linear.z, acc.linear.x, acc.linear.y, acc.linear.z,
                   tf.rotation.w, tf.rotation.x, tf.rotation.y, tf.rotation.z,
                   vel.angular.x, vel.angular.y, vel.angular.z,
                   r.positions[0], r.velocities[0], r.accelerations[0],
                   pose.pose.position.x, pose.pose.position.y, pose.pose.position.z]
            want = [s["t"]] + s["p"] + s["v"] + s["a"] + s["q"] + s["omega"] + [s["r"], s["r_dot"], s["r_ddot"]] + s["p"]
            # time_from_start is integer nanoseconds; everything else is float64 end to end.
            if abs(got[0] - want[0]) > 1e-9 or got[1:] != want[1:]:
                mismatches += 1
        check(mismatches == 0, "every sample equals morphplan plan's (%d mismatches)" % mismatches)

        plan = rospy.ServiceProxy("/morphplan_planner/plan", GetPlan)
        req = GetPlan._request_class()
        req.goal = pose_goal(DEMO_GOAL)
        served = plan(req).plan.poses
        check([(q.pose.position.x, q.pose.position.y, q.pose.position.z) for q in served] ==
              [tuple(s["p"]) for s in samples], "the ~plan service returns the same path")


if __name__ == "__main__":
    main()
