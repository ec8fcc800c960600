"""The planner node on a PointCloud2 map published by the test plans the same path as the node
on the .bt map: the .bt node's ~map_cloud is received and republished by the test on a topic of
its own, a second node builds its OctoMap from that, and both get the same odometry and goal."""
from ros_harness import (generous_pipeline, DEMO_GOAL, DEMO_MAP, DEMO_START, Latest, RosTest, check, pose_goal,
                         run_cli, status_of, wait_for)


def main():
    resolution = float(run_cli(["scene", "info", DEMO_MAP, "--field", "resolution"]).stdout.strip())
    occupied = int(run_cli(["scene", "info", DEMO_MAP, "--field", "occupied"]).stdout.strip())
    with RosTest("cloud_map") as t:
        pipeline = generous_pipeline(t.scratch)
        import rospy
        from geometry_msgs.msg import PoseStamped
        from nav_msgs.msg import Odometry, Path
        from sensor_msgs.msg import PointCloud2
        from std_msgs.msg import String

        t.node("morphplan_planner_node", "from_bt", {"pipeline": pipeline, "map": DEMO_MAP},
               [("~odom", "/test_odom")])
        t.node("morphplan_planner_node", "from_cloud",
               {"pipeline": pipeline, "cloud_topic": "/test_map", "cloud_resolution": resolution},
               [("~odom", "/test_odom")])
        cloud = Latest("/from_bt/map_cloud", PointCloud2)
        wait_for(lambda: cloud.count() > 0, 60, "the .bt node's map cloud")
        n = cloud.last().width * cloud.last().height
        check(n >= occupied, "%d cloud points for %d occupied leaves" % (n, occupied))

        cloud_pub = rospy.Publisher("/test_map", PointCloud2, queue_size=1, latch=True)
        odom_pub = rospy.Publisher("/test_odom", Odometry, queue_size=1, latch=True)
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        status = {name: Latest("/%s/status" % name, String) for name in ("from_bt", "from_cloud")}
        path = {name: Latest("/%s/path" % name, Path) for name in ("from_bt", "from_cloud")}
        wait_for(lambda: cloud_pub.get_num_connections() > 0, 30, "the cloud node to subscribe")
        m = cloud.last()
        m.header.stamp = rospy.Time.now()
        cloud_pub.publish(m)
        rebuilt = Latest("/from_cloud/map_cloud", PointCloud2)  # published once its map is built
        wait_for(lambda: rebuilt.count() > 0, 60, "the cloud node to build its map")
        check(rebuilt.last().data == m.data, "its map holds exactly the published voxels")
        odom = Odometry()
        odom.header.frame_id = "world"
        odom.header.stamp = rospy.Time.now()
        odom.pose.pose.position.x, odom.pose.pose.position.y, odom.pose.pose.position.z = DEMO_START
        odom.pose.pose.orientation.w = 1.0
        odom_pub.publish(odom)
        wait_for(lambda: goal_pub.get_num_connections() >= 2 and odom_pub.get_num_connections() >= 2, 30,
                 "both nodes to subscribe")
        wait_for(lambda: all(p.sub.get_num_connections() > 0 for p in path.values()), 10, "path subscriptions")
        rospy.sleep(0.5)  # the latched odometry reaches both nodes before the goal
        goal_pub.publish(pose_goal(DEMO_GOAL))
        wait_for(lambda: all(s.count() > 0 for s in status.values()), 120, "both plans")
        for name, s in status.items():
            check(status_of(s.last())["status"] == "success", "%s plans successfully" % name)
        wait_for(lambda: all(p.count() > 0 for p in path.values()), 10, "both paths")
        a, b = ([(q.pose.position.x, q.pose.position.y, q.pose.position.z) for q in path[n].last().poses]
                for n in ("from_bt", "from_cloud"))
        check(len(a) > 100 and a == b, "the cloud map gives the same path as the .bt (%d samples)" % len(a))
        check(abs(a[0][0] - DEMO_START[0]) < 1e-9 and abs(a[0][1] - DEMO_START[1]) < 1e-9,
              "both start at the odometry")


if __name__ == "__main__":
    main()
