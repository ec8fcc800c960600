"""A goal inside a wall, outside the map or in another frame gives an error status, the node
stays up, and the next good goal is still answered."""
import json

from ros_harness import (generous_pipeline, DEMO_GOAL, DEMO_SCENE, Latest, RosTest, check, pose_goal, run_cli,
                         status_of, wait_for)

# A point in a wall of configs/maps/geb079.bt (checked below with `morphplan check`).
IN_WALL = (11.24, 0.44, 1.2)


def main():
    r = run_cli(["check", "--scene", DEMO_SCENE, "--position", "%g,%g,%g" % IN_WALL, "--radius", "0.131"], expect=1)
    check("collision" in r.stdout, "the wall goal is in collision for morphplan check")
    with RosTest("bad_goal") as t:
        pipeline = generous_pipeline(t.scratch)
        import rospy
        from geometry_msgs.msg import PoseStamped
        from std_msgs.msg import String
        from trajectory_msgs.msg import MultiDOFJointTrajectory

        node = t.node("morphplan_planner_node", "morphplan_planner", {"pipeline": pipeline, "map": DEMO_SCENE})
        status = Latest("/morphplan_planner/status", String)
        traj = Latest("/morphplan_planner/trajectory", MultiDOFJointTrajectory)
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=10)
        rospy.wait_for_service("/morphplan_planner/plan", timeout=30)
        wait_for(lambda: goal_pub.get_num_connections() > 0, 10, "the node to subscribe to the goal")
        wait_for(lambda: status.sub.get_num_connections() > 0 and traj.sub.get_num_connections() > 0, 10,
                 "subscriptions")

        def answer(goal):
            n = status.count()
            goal_pub.publish(goal)
            wait_for(lambda: status.count() > n, 60, "a status")
            return status_of(status.last())

        s = answer(pose_goal(IN_WALL))
        print("wall goal: " + json.dumps(s), flush=True)
        check(s["status"] == "goal_in_collision", "a goal in a wall reports goal_in_collision")
        check(traj.count() == 0, "no trajectory is published for it")
        s = answer(pose_goal((500.0, 0.0, 1.2)))
        check(s["status"] == "input_error" and "outside" in s["message"], "a goal outside the map is an input error")
        s = answer(pose_goal(DEMO_GOAL, frame="map"))
        check(s["status"] == "input_error" and "frame" in s["message"], "a goal in another frame is an input error")
        check(node.poll() is None, "the node is still running")
        s = answer(pose_goal(DEMO_GOAL))
        check(s["status"] == "success", "the next good goal is planned")
        wait_for(lambda: traj.count() == 1, 10, "its trajectory")
        check(len(traj.last().points) > 100, "and its trajectory is published")


if __name__ == "__main__":
    main()
