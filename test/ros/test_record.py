#!/usr/bin/python3
"""rostest: a recorded run of 4 simulated seconds (dt 0.02 s) holds every message it published: exact counts
per topic, the scene, both parameter changes, statuses ending with FINISHED; analyze_bag.py runs on it."""
import os
import shutil
import subprocess
import sys
import threading
import time
import unittest

import dynamic_reconfigure.client
import rosbag
import rospy
import rostest
from ibmfem.msg import Coefficients, Status

# 4 s at 10 / 20 / 5 / 5 per simulated second (the cfg defaults).
EXPECTED = {"mesh": 40, "outline": 40, "solid_state": 40, "coefficients": 80, "force": 80, "vorticity": 20,
            "vorticity_raw": 20, "scene": 1, "parameter_changes": 2}


class RecordTest(unittest.TestCase):
    def test_record_and_analyze(self):
        bag_path = rospy.get_param("~bag")
        lock = threading.Lock()
        status, coef = [], []
        rospy.Subscriber("/ibmfem/status", Status, lambda m: status.append(m), queue_size=1000)
        rospy.Subscriber("/ibmfem/coefficients", Coefficients, lambda m: coef.append(m), queue_size=1000)
        client = dynamic_reconfigure.client.Client("/ibmfem/ibmfem_node", timeout=30)

        def wait_for(pred, timeout, what):
            deadline = time.time() + timeout
            while time.time() < deadline:
                if pred():
                    return
                time.sleep(0.05)
            self.fail("timed out waiting for " + what)

        wait_for(lambda: status and status[-1].state == Status.PAUSED, 30, "PAUSED status")
        client.update_configuration({"paused": False})
        wait_for(lambda: coef and coef[-1].sim_time >= 1.0, 30, "t >= 1 s")
        client.update_configuration({"inflow_speed": 1.2})
        wait_for(lambda: status and status[-1].state == Status.FINISHED, 60, "FINISHED status")
        with lock:
            live_coef = len(coef)
        print("live: %d coefficients messages" % live_coef)

        # The final status is published only after the bag is closed.
        with rosbag.Bag(bag_path) as bag:
            counts = {t.rsplit("/", 1)[-1]: i.message_count for t, i in bag.get_type_and_topic_info().topics.items()}
            states = [m.state for _, m, _ in bag.read_messages(topics=["/ibmfem/status"])]
            changes = [(m.name, m.accepted) for _, m, _ in bag.read_messages(topics=["/ibmfem/parameter_changes"])]
            scene = [m.data for _, m, _ in bag.read_messages(topics=["/ibmfem/scene"])]
        print("bag counts:", counts)
        for name, n in EXPECTED.items():
            self.assertEqual(counts.get(name), n, name)
        self.assertEqual(states.count(Status.RUNNING), 20)
        self.assertEqual(states[-1], Status.FINISHED)
        self.assertEqual(states.count(Status.FINISHED), 1)
        self.assertGreaterEqual(states.count(Status.PAUSED), 1)
        self.assertEqual(changes, [("paused", True), ("inflow_speed", True)])
        self.assertIn("name: cylinder_coarse", scene[0])
        self.assertEqual(live_coef, EXPECTED["coefficients"])  # nothing dropped on the live side either

        out = rospy.get_param("~analysis")
        shutil.rmtree(out, ignore_errors=True)
        r = subprocess.run(["/usr/bin/python3", rospy.get_param("~analyzer"), bag_path, "--out", out, "--frames", "4"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=120)
        print(r.stdout)
        self.assertEqual(r.returncode, 0)
        self.assertIn("frequency table", r.stdout)
        self.assertIn("inflow_speed 1 -> 1.2 accepted", r.stdout)
        for f in ("coefficients.png", "parameters.png", "frequencies.csv"):
            self.assertGreater(os.path.getsize(os.path.join(out, f)), 1000 if f.endswith("png") else 10, f)
        self.assertEqual(len(os.listdir(os.path.join(out, "vorticity"))), 4)


if __name__ == "__main__":
    rospy.init_node("test_record", anonymous=True)
    rostest.rosrun("ibmfem", "test_record", RecordTest, sys.argv)
