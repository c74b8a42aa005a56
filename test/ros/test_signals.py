#!/usr/bin/python3
"""rostest: SIGINT / SIGTERM in the middle of a recorded run leave a bag that `rosbag info` reads without
reindexing, ending with a FINISHED status naming the signal; the node exits with 0."""
import os
import signal
import subprocess
import sys
import time
import unittest

import rosbag
import roslib.packages
import rospy
import rostest
from ibmfem.msg import Status


class SignalsTest(unittest.TestCase):
    def run_and_signal(self, sig, name):
        exe = roslib.packages.find_node("ibmfem", "ibmfem_node")[0]
        bag_path = "/tmp/ibmfem_test_%s_%d.bag" % (name, os.getpid())
        for p in (bag_path, bag_path + ".active"):
            if os.path.exists(p):
                os.remove(p)
        ns = "/sig_" + name
        seen = []
        sub = rospy.Subscriber(ns + "/status", Status, lambda m: seen.append(m), queue_size=100)
        proc = subprocess.Popen([exe, "__ns:=" + ns, "__name:=node", "_scene:=" + rospy.get_param("~scene"),
                                 "_record:=true", "_bag:=" + bag_path, "_realtime_factor:=2", "_end_time:=100"])
        try:
            deadline = time.time() + 30
            while time.time() < deadline and not (seen and seen[-1].sim_time >= 2.0):
                time.sleep(0.05)
            self.assertTrue(seen and seen[-1].sim_time >= 2.0, "node did not run")
            proc.send_signal(sig)
            rc = proc.wait(timeout=20)
        finally:
            if proc.poll() is None:
                proc.kill()
            sub.unregister()
        self.assertEqual(rc, 0)
        info = subprocess.run(["rosbag", "info", bag_path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, timeout=60)
        print(info.stdout)
        self.assertEqual(info.returncode, 0)
        self.assertNotIn("reindex", info.stdout.lower())
        self.assertNotIn("unindexed", info.stdout.lower())
        self.assertIn(ns + "/coefficients", info.stdout)
        with rosbag.Bag(bag_path) as bag:  # raises ROSBagUnindexedException on an unindexed bag
            st = [m for _, m, _ in bag.read_messages(topics=[ns + "/status"])]
        self.assertGreaterEqual(st[-1].sim_time, 2.0)
        self.assertEqual(st[-1].state, Status.FINISHED)
        self.assertIn("SIG" + name.upper(), st[-1].cause)
        self.assertLess(st[-1].sim_time, 100.0)

    def test_sigint(self):
        self.run_and_signal(signal.SIGINT, "int")

    def test_sigterm(self):
        self.run_and_signal(signal.SIGTERM, "term")


if __name__ == "__main__":
    rospy.init_node("test_signals", anonymous=True)
    rostest.rosrun("ibmfem", "test_signals", SignalsTest, sys.argv)
