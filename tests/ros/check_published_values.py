#!/usr/bin/python3
"""Publishes odometry for each vehicle at known points and stamps and checks
that undertow-ros answers with exactly what env_current_eval (and
env_wave_eval) give there, bit for bit, through Undertow's Python package."""
import json
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import TwistStamped, WrenchStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock

sys.path.insert(0, os.environ["UNDERTOW_PYTHON"])
import undertow  # noqa: E402


def load(path):
    with open(path) as f:
        m = json.load(f)
    if "config_file" in m:
        with open(os.path.join(os.path.dirname(path), m["config_file"])) as f:
            m["config"] = json.load(f)
    return undertow.open(m["plugin"], m.get("config", {})), m.get("config", {})


def model_t(stamp, config):
    # The node's clock (tools/ros/model_clock.hpp), the same expression.
    epoch = 0.0
    if "epoch" in config:
        raise unittest.SkipTest("this check uses models without an epoch")
    return (float(stamp.secs) - epoch) + float(stamp.nsecs) * 1e-9


class PublishedValues(unittest.TestCase):
    SIM_START = 600

    def setUp(self):
        self.sim_time = rospy.get_param("/use_sim_time", False)
        if self.sim_time:
            # The simulator's clock: from 600 s, at the wall's pace, 100 ticks a second.
            self.clock = rospy.Publisher("/clock", Clock, queue_size=10)
            threading.Thread(target=self.tick, daemon=True).start()
        rospy.init_node("check_published_values", anonymous=True)
        self.vehicles = rospy.get_param("~vehicles")
        self.currents, self.currents_config = load(rospy.get_param("~model"))
        waves = rospy.get_param("~waves_model", "")
        self.waves, self.waves_config = load(waves) if waves else (None, None)
        self.got = {}
        self.lock = threading.Lock()
        self.subs = []
        for name in self.vehicles:
            self.subs.append(rospy.Subscriber(f"/{name}/undertow/current_velocity", TwistStamped,
                                              self.keep, (name, "current")))
            if self.waves:
                self.subs.append(rospy.Subscriber(f"/{name}/undertow/wave_wrench", WrenchStamped,
                                                  self.keep, (name, "wrench")))
        self.origin = []
        self.subs.append(rospy.Subscriber("/hydrodynamics/current_velocity", TwistStamped,
                                          lambda m: self.origin.append(m)))
        self.pubs = {n: rospy.Publisher(f"/{n}/pose_gt", Odometry, queue_size=100)
                     for n in self.vehicles}

    def tick(self):
        start = time.monotonic()
        while not rospy.is_shutdown():
            c = Clock()
            c.clock = rospy.Time.from_sec(self.SIM_START + round(time.monotonic() - start, 2))
            try:
                self.clock.publish(c)
            except rospy.ROSException:
                pass
            time.sleep(0.01)

    def keep(self, msg, key):
        with self.lock:
            self.got[(key[0], key[1], msg.header.stamp.secs, msg.header.stamp.nsecs)] = msg

    def wait_for(self, keys, seconds=20.0):
        end = rospy.get_time() + seconds
        while rospy.get_time() < end and not rospy.is_shutdown():
            with self.lock:
                if all(k in self.got for k in keys):
                    return True
            rospy.sleep(0.05)
        return False

    def test_each_value_is_the_abi_value_at_the_same_point_and_time(self):
        # Wait until the node subscribes to every vehicle.
        end = rospy.get_time() + 20
        while any(p.get_num_connections() == 0 for p in self.pubs.values()):
            self.assertLess(rospy.get_time(), end, "undertow-ros never subscribed")
            rospy.sleep(0.05)
        sent = []
        for k in range(6):
            for j, name in enumerate(self.vehicles):
                m = Odometry()
                m.header.frame_id = "world"
                m.child_frame_id = f"{name}/base_link"
                m.header.stamp = rospy.Time(1000 + 37 * k + j, 123456789 * (k + 1) % 1000000000)
                m.pose.pose.position.x = -150.25 + 61.5 * k + 13.0 * j
                m.pose.pose.position.y = 42.125 - 17.75 * k
                m.pose.pose.position.z = -3.0 - 0.5 * k
                yaw = 0.3 * k + j
                m.pose.pose.orientation.z = math.sin(yaw / 2)
                m.pose.pose.orientation.w = math.cos(yaw / 2)
                sent.append((name, m))
        # Publish until every answer is in (a subscriber may miss the first).
        keys = [(n, "current", m.header.stamp.secs, m.header.stamp.nsecs) for n, m in sent]
        if self.waves:
            keys += [(n, "wrench", m.header.stamp.secs, m.header.stamp.nsecs) for n, m in sent]
        for _ in range(5):
            for name, m in sent:
                self.pubs[name].publish(m)
            if self.wait_for(keys, 4.0):
                break
        self.assertTrue(self.wait_for(keys, 1.0), "not every odometry message was answered")
        for name, m in sent:
            p = m.pose.pose.position
            t = model_t(m.header.stamp, self.currents_config)
            want = self.currents.current(t, [[p.x, p.y, p.z]])[0]
            got = self.got[(name, "current", m.header.stamp.secs, m.header.stamp.nsecs)]
            self.assertEqual(got.header.frame_id, "world")
            for a, b in zip((got.twist.linear.x, got.twist.linear.y, got.twist.linear.z), want):
                self.assertEqual(float(a).hex(), float(b).hex(), f"{name} at t {t}")
            if self.waves:
                q = m.pose.pose.orientation
                state = {"position": [p.x, p.y, p.z], "orientation": [q.w, q.x, q.y, q.z],
                         "linear_velocity": [0.0, 0.0, 0.0], "angular_velocity": [0.0, 0.0, 0.0]}
                tw = model_t(m.header.stamp, self.waves_config)
                want = self.waves.wave_wrench(tw, state)
                got = self.got[(name, "wrench", m.header.stamp.secs, m.header.stamp.nsecs)]
                self.assertEqual(got.header.frame_id, f"{name}/base_link")
                f, tq = got.wrench.force, got.wrench.torque
                for a, b in zip((f.x, f.y, f.z, tq.x, tq.y, tq.z), want):
                    self.assertEqual(float(a).hex(), float(b).hex(), f"{name} wrench at t {tw}")

    def test_the_world_current_is_the_abi_value_at_the_origin(self):
        end = rospy.get_time() + 20
        while not self.origin:
            self.assertLess(rospy.get_time(), end, "nothing on /hydrodynamics/current_velocity")
            rospy.sleep(0.05)
        m = self.origin[-1]
        if self.sim_time:
            # Stamped with the simulator's clock, not the wall's.
            self.assertGreaterEqual(m.header.stamp.secs, self.SIM_START)
            self.assertLess(m.header.stamp.secs, self.SIM_START + 100)
        want = self.currents.current(model_t(m.header.stamp, self.currents_config), [[0.0, 0.0, 0.0]])[0]
        for a, b in zip((m.twist.linear.x, m.twist.linear.y, m.twist.linear.z), want):
            self.assertEqual(float(a).hex(), float(b).hex())


if __name__ == "__main__":
    rostest.rosrun("undertow_ros_tests", "published_values_are_the_abi_values", PublishedValues)
