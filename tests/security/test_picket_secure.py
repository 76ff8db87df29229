#!/usr/bin/env python3
"""scripts/picket_secure.py's pure parts: the rights table, the documents and configs it writes, and its
refusals of bad input (openssl is not run here; tests/security/test_secure_fleet.cpp runs it for real)"""

import os
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import picket_secure as ps  # noqa: E402

NS = "{https://cdds.io/config}"


class Rights(unittest.TestCase):
    def test_robot_publishes_only_its_own_wheels_and_the_shared_fleet_topics(self):
        pub, sub = ps.process_rights("robot-7")
        self.assertEqual(pub, ["robot/7/wheels", "fleet/robots", "fleet/claims", "fleet/telemetry"])
        self.assertEqual(sub, ["robot/7/sonar", "robot/7/rgbd", "fleet/robots", "fleet/claims", "sim/events"])

    def test_sim_writes_sensors_truth_events_and_reads_wheels_presence_overrides(self):
        pub, sub = ps.process_rights("sim")
        self.assertIn("sim/truth", pub)
        self.assertNotIn("robot/*/wheels", pub)
        self.assertIn("robot/*/wheels", sub)
        self.assertIn("fleet/robots", sub)

    def test_monitor_and_recorder_only_read(self):
        self.assertEqual(ps.process_rights("monitor"), ([], ["*"]))
        self.assertEqual(ps.process_rights("recorder"), ([], ["*"]))

    def test_bridge_drives_only_the_robots_it_was_given(self):
        self.assertEqual(ps.process_rights("bridge", [3, 1])[0], ["robot/1/wheels", "robot/3/wheels"])
        self.assertEqual(ps.process_rights("bridge")[0], [])

    def test_unknown_names_and_bad_ids_are_refused(self):
        for name in ("robot-", "robot-x", "admin", ""):
            with self.assertRaises(ps.SecureError):
                ps.process_rights(name)
        for bad in ("0", "-1", "x", "2147483648", "1.5"):
            with self.assertRaises(ps.SecureError):
                ps.check_robot_id(bad)
        self.assertEqual(ps.check_robot_id(" 12 "), 12)
        for bad in ("231", "-1", "x"):
            with self.assertRaises(ps.SecureError):
                ps.check_domain(bad)


class Documents(unittest.TestCase):
    def test_permissions_grant_exactly_the_given_topics_and_deny_the_rest(self):
        doc = ps.permissions_xml("robot-2", "CN=robot-2,O=picket", ["robot/2/wheels"], ["robot/2/sonar"],
                                 "2026-01-01T00:00:00", "2027-01-01T00:00:00")
        grant = ET.fromstring(doc).find("permissions/grant")
        self.assertEqual(grant.find("subject_name").text, "CN=robot-2,O=picket")
        self.assertEqual([t.text for t in grant.findall("allow_rule/publish/topics/topic")], ["robot/2/wheels"])
        self.assertEqual([t.text for t in grant.findall("allow_rule/subscribe/topics/topic")], ["robot/2/sonar"])
        self.assertEqual(grant.find("default").text, "DENY")

    def test_a_monitor_grant_has_no_publish_rule(self):
        doc = ps.permissions_xml("monitor", "CN=monitor,O=picket", [], ["*"], "a", "b")
        self.assertIsNone(ET.fromstring(doc).find("permissions/grant/allow_rule/publish"))

    def test_subjects_are_escaped(self):
        doc = ps.permissions_xml("x", "CN=a&b<c>,O=picket", [], ["*"], "a", "b")
        self.assertEqual(ET.fromstring(doc).find("permissions/grant/subject_name").text, "CN=a&b<c>,O=picket")

    def test_governance_protects_discovery_and_liveliness_and_keeps_outsiders_out(self):
        for protection, kind in (("encrypt", "ENCRYPT"), ("sign", "SIGN"), ("none", "NONE")):
            rule = ET.fromstring(ps.governance_xml(protection)).find("domain_access_rules/domain_rule")
            self.assertEqual(rule.find("allow_unauthenticated_participants").text, "false")
            self.assertEqual(rule.find("enable_join_access_control").text, "true")
            self.assertEqual(rule.find("discovery_protection_kind").text, "ENCRYPT")
            self.assertEqual(rule.find("liveliness_protection_kind").text, "ENCRYPT")
            topic = rule.find("topic_access_rules/topic_rule")
            self.assertEqual(topic.find("data_protection_kind").text, kind)
            self.assertEqual(topic.find("enable_write_access_control").text, "true")
            self.assertEqual(int(rule.find("domains/id_range/max").text), 230)


class Configs(unittest.TestCase):
    def test_a_process_config_is_the_loopback_config_plus_its_security(self):
        root = ET.fromstring(ps.config_xml("/s", "robot-4"))
        base = ET.parse(ps.LOOPBACK_CONFIG).getroot()
        domains = root.findall(NS + "Domain")
        self.assertEqual(len(domains), 1)
        self.assertEqual(domains[0].get("Id"), "any")
        # every setting of the loopback config is kept
        for elem in base.find(NS + "Domain"):
            self.assertIsNotNone(domains[0].find(elem.tag), elem.tag)
        sec = domains[0].find(NS + "Security")
        self.assertEqual(sec.find(NS + "Authentication/" + NS + "IdentityCertificate").text,
                         "file:/s/identities/robot-4.pem")
        self.assertEqual(sec.find(NS + "AccessControl/" + NS + "Permissions").text, "file:/s/permissions/robot-4.p7s")

    def test_a_domain_specific_config_leaves_other_domains_plain(self):
        root = ET.fromstring(ps.config_xml("/s", "bridge", domain=5))
        domains = root.findall(NS + "Domain")
        self.assertEqual([d.get("Id") for d in domains], ["any", "5"])
        self.assertIsNone(domains[0].find(NS + "Security"))
        self.assertIsNotNone(domains[1].find(NS + "Security"))

    def test_a_base_config_with_two_domains_is_refused(self):
        with tempfile.NamedTemporaryFile("w", suffix=".xml", delete=False) as f:
            f.write("<CycloneDDS>\n  <Domain Id=\"0\">\n  </Domain>\n  <Domain Id=\"1\">\n  </Domain>\n</CycloneDDS>\n")
        try:
            with self.assertRaises(ps.SecureError):
                ps.config_xml("/s", "sim", base_path=f.name)
        finally:
            os.remove(f.name)

    def test_a_namespace_host_config_gets_the_same_security(self):
        with tempfile.TemporaryDirectory() as d:
            sec = ps.security_dir(d)
            os.makedirs(os.path.join(sec, "configs"))
            ps.save_state(sec, {"protection": "encrypt", "drive": [], "domain": 0,
                                "processes": {"robot-2": os.path.join(sec, "configs", "robot-2.xml")}})
            base = os.path.join(d, "host-r2.xml")
            with open(base, "w") as f:
                f.write(open(ps.LOOPBACK_CONFIG).read().replace("${PICKET_DDS_INTERFACE:-lo}", "veth-r2"))
            root = ET.parse(ps.config_from(d, "robot-2", base)).getroot()
            dom = root.find(NS + "Domain")
            self.assertEqual(dom.find(NS + "General/" + NS + "Interfaces/" + NS + "NetworkInterface").get("name"),
                             "veth-r2")
            self.assertIsNotNone(dom.find(NS + "Security"))
            with self.assertRaises(ps.SecureError):
                ps.config_from(d, "robot-3", base)

    def test_add_robot_without_an_authority_is_a_clear_error(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(ps.SecureError) as e:
                ps.add_robot(d, 3)
            self.assertIn("prepare", str(e.exception))

    def test_bad_protection_is_refused_before_anything_is_written(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(ps.SecureError):
                ps.prepare(d, [1], protection="rot13")
            self.assertFalse(os.path.exists(os.path.join(d, "security")))


if __name__ == "__main__":
    unittest.main()
