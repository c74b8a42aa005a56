#!/usr/bin/python3
"""rostest: dynamic_reconfigure changes reach the physics thread at a step boundary, are reported on
parameter_changes, move Cd, and refused values are refused (running value restored) while the run goes on."""
import sys
import threading
import time
import unittest

from ros_test_support import TopicCollector

import dynamic_reconfigure.client
import rospy
import rostest
from ibmfem.msg import Coefficients, ParameterChange, Status


class ReconfigureTest(TopicCollector, unittest.TestCase):
    def setUp(self):
        self.init_collector()
        self.coef, self.changes, self.status = [], [], []
        rospy.Subscriber("/ibmfem/coefficients", Coefficients, self.collector(self.coef), queue_size=10000)
        rospy.Subscriber("/ibmfem/parameter_changes", ParameterChange, self.collector(self.changes), queue_size=100)
        rospy.Subscriber("/ibmfem/status", Status, self.collector(self.status), queue_size=1000)
        self.client = dynamic_reconfigure.client.Client("/ibmfem/ibmfem_node", timeout=30)


    def change(self, name):
        return self.wait_for(lambda: [c for c in self.changes if c.name == name], 20, "a change of " + name)[-1]

    def test_live_changes(self):
        # Steady state after the 0.5 s ramp: Cd at U0 = 1.
        self.wait_for(lambda: self.coef and self.coef[-1].sim_time > 4.0, 60, "t > 4 s")
        self.assertAlmostEqual(self.client.get_configuration(timeout=10)["inflow_speed"], 1.0)
        with self.lock:
            before = [c.cd for c in self.coef[-25:]]
        cd0 = sum(before) / len(before)
        self.assertGreater(cd0, 0.5)

        self.client.update_configuration({"inflow_speed": 1.5})
        ch = self.change("inflow_speed")
        self.assertTrue(ch.accepted, ch.reason)
        self.assertAlmostEqual(ch.old_value, 1.0)
        self.assertAlmostEqual(ch.new_value, 1.5)
        t_change = ch.header.stamp.to_sec()
        # Within 10 steps (dt = 0.02 s) the coefficients report U0 = 1.5 and Cd (referred to U = 1) rises
        # by well over half: the force scales with U0^2 = 2.25.
        after = self.wait_for(lambda: [c for c in self.coef if t_change + 1e-6 < c.sim_time <= t_change + 0.2 + 1e-9]
                              if self.coef[-1].sim_time > t_change + 0.2 else None, 30, "10 steps after the change")
        print("Cd before %.4f; after the change at t = %.3f s: %s" % (cd0, t_change, ["%.3f" % c.cd for c in after]))
        self.assertTrue(all(abs(c.inflow_speed - 1.5) < 1e-12 for c in after))
        self.assertGreater(after[-1].cd, 1.5 * cd0)

        # Refused: U0 = 100 breaks the CFL limit at the fixed dt.
        self.client.update_configuration({"inflow_speed": 100.0})
        ch = self.wait_for(lambda: [c for c in self.changes if c.name == "inflow_speed" and c.new_value == 100.0],
                           20, "the refusal")[-1]
        self.assertFalse(ch.accepted)
        self.assertIn("CFL", ch.reason)
        step_then = self.status[-1].step
        self.wait_for(lambda: self.status[-1].step > step_then + 20, 30, "the run to go on")
        self.assertEqual(self.status[-1].state, Status.RUNNING)
        with self.lock:
            self.assertAlmostEqual(self.coef[-1].inflow_speed, 1.5)
        self.wait_for(lambda: abs(self.client.get_configuration(timeout=10)["inflow_speed"] - 1.5) < 1e-9, 10,
                      "the server to show the running value again")

        # Refused: Young's modulus of a rigid body.
        self.client.update_configuration({"youngs_modulus": 500.0})
        ch = self.wait_for(lambda: [c for c in self.changes if c.name == "youngs_modulus"], 20, "E refusal")[-1]
        self.assertFalse(ch.accepted)
        self.assertIn("rigid", ch.reason)

        # Pause and resume: the step count stands still while paused.
        self.client.update_configuration({"paused": True})
        self.wait_for(lambda: self.status and self.status[-1].state == Status.PAUSED, 20, "PAUSED")
        s0 = self.status[-1].step
        time.sleep(1.0)
        self.assertEqual(self.status[-1].step, s0)
        self.client.update_configuration({"paused": False})
        self.wait_for(lambda: self.status[-1].step > s0, 20, "resumed steps")


if __name__ == "__main__":
    rospy.init_node("test_reconfigure", anonymous=True)
    rostest.rosrun("ibmfem", "test_reconfigure", ReconfigureTest, sys.argv)
