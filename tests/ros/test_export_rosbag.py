"""`morphplan export --rosbag` writes the planner's topics for a plan and /odom, /tf and
/joint_states for a flight; python3-rosbag reads back the expected topics, counts and times,
and `rosbag play` replays them to a roscore of the test's own."""
import csv
import os

from ros_harness import generous_pipeline, DEMO_SCENE, Latest, RosTest, check, plan_samples, run_cli, wait_for


def main():
    with RosTest("export_rosbag") as t:
        pipeline = generous_pipeline(t.scratch)
        import rosbag
        from nav_msgs.msg import Path

        plan_json, track_csv = os.path.join(t.scratch, "plan.json"), os.path.join(t.scratch, "track.csv")
        bag_path = os.path.join(t.scratch, "flight.bag")
        run_cli(["plan", "--scene", DEMO_SCENE, "--pipeline", pipeline, "--out", plan_json])
        run_cli(["track", "--trajectory", plan_json, "--controller", "geometric", "--out", track_csv])
        samples = plan_samples(plan_json)
        with open(track_csv) as f:
            rows = list(csv.DictReader(f))
        r = run_cli(["export", "--rosbag", bag_path, plan_json, track_csv])
        check("track_rows %d" % len(rows) in r.stdout, "export reports %d track rows" % len(rows))

        counts, first = {}, {}
        with rosbag.Bag(bag_path) as bag:
            for topic, msg, stamp in bag.read_messages():
                counts[topic] = counts.get(topic, 0) + 1
                first.setdefault(topic, (msg, stamp))
                if topic == "/odom":
                    last_odom = (msg, stamp)
        want = {"/morphplan_planner/path": 1, "/morphplan_planner/trajectory": 1, "/morphplan_planner/radius": 1,
                "/morphplan_planner/markers": 1, "/morphplan_planner/status": 1,
                "/odom": len(rows), "/tf": len(rows), "/joint_states": len(rows)}
        check(counts == want, "topics and counts %s" % counts)
        traj = first["/morphplan_planner/trajectory"][0]
        check(len(traj.points) == len(samples), "the trajectory holds all %d samples" % len(samples))
        check([p.transforms[0].translation.x for p in traj.points] == [s["p"][0] for s in samples],
              "the trajectory samples are the plan's")
        check(len(first["/morphplan_planner/radius"][0].points) == len(samples), "the radius trajectory too")
        msg, stamp = last_odom
        check(abs(stamp.to_sec() - (1.0 + float(rows[-1]["t"]))) < 1e-6 and
              msg.pose.pose.position.x == float(rows[-1]["p_x"]), "odometry at the track's times and positions")

        run_cli(["export", "--rosbag", os.path.join(t.scratch, "no", "x.bag"), plan_json], expect=2)
        run_cli(["export", "--rosbag", bag_path, os.path.join(t.scratch, "missing.json")], expect=2)

        path = Latest("/morphplan_planner/path", Path)
        t.start(["rosbag", "play", "--quiet", "--delay=1", "-u", "0.2", bag_path], "rosbag_play")
        wait_for(lambda: path.count() > 0, 30, "the replayed path")
        check(len(path.last().poses) == len(samples), "rosbag play replays the path")


if __name__ == "__main__":
    main()
