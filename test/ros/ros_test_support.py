"""Shared pieces of the rostest scripts: thread-safe message collection and waiting on a condition."""
import threading
import time


class TopicCollector:
    """Mixin for unittest.TestCase: `self.lock`, `collector(list)` callbacks and `wait_for`."""

    def init_collector(self):
        self.lock = threading.Lock()

    def collector(self, lst):
        def cb(m):
            with self.lock:
                lst.append(m)
        return cb

    def wait_for(self, pred, timeout, what, poll=0.02):
        """Polls pred() under the lock until it returns something true; fails the test after timeout [s]."""
        deadline = time.time() + timeout
        r = None
        while time.time() < deadline:
            with self.lock:
                r = pred()
            if r:
                return r
            time.sleep(poll)
        self.assertTrue(r, "timed out waiting for " + what)
