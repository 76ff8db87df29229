#!/usr/bin/env python3
"""picket_secure: DDS Security material for one fleet, made with openssl.

  picket_secure.py prepare --dir RUN --robots 1,2,3 [--protection encrypt|sign|none] [--drive 2]
  picket_secure.py add-robot --dir RUN --id 5
  picket_secure.py show --dir RUN

`prepare` creates, under RUN/security/: a fleet certificate authority (ca/ca.pem, ca/ca.key), one
identity (certificate + private key) per process (sim, monitor, recorder, bridge, teleop, robot-N), the
fleet's governance (signed), one permissions document per process (signed) and one Cyclone DDS config per
process (configs/<name>.xml): the project's loopback config (idl/cyclonedds-loopback.xml) with a
<Security> section added. Each process is started with CYCLONEDDS_URI=file://<its config>.
`add-robot` issues the identity, permissions and config of one more robot with the same authority.

Rights (see docs/SECURITY.md): robot N publishes robot/N/wheels, fleet/robots, fleet/claims and
fleet/telemetry and subscribes to robot/N/sonar, robot/N/rgbd, fleet/robots, fleet/claims and
sim/events; the sim publishes robot/*/sonar, robot/*/rgbd, sim/truth and sim/events and subscribes to
robot/*/wheels, fleet/robots and intruder/*/wheels; the monitor subscribes to everything and publishes
nothing; the bridge subscribes to everything and publishes robot/N/wheels only for the robots named
with --drive; the recorder (the fleet's truth record) only reads; teleop publishes intruder/*/wheels.
fleet/robots, fleet/claims and fleet/telemetry are written by every robot: DDS permissions cannot tell
one key from another, so who may speak for robot N there is decided by the processes (identity by
writer), not by these files.

Used as a module by the fleet CLI:  prepare(run_dir, robot_ids) -> {process name: config path},
add_robot(run_dir, robot_id) -> config path, config_from(run_dir, name, base_config) -> config path (a
network namespace host's config with the process's security added), configs(run_dir).
"""

import argparse
import datetime
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LOOPBACK_CONFIG = os.path.join(ROOT, "idl", "cyclonedds-loopback.xml")
ORGANISATION = "picket"
PROTECTIONS = ("encrypt", "sign", "none")
MAX_ROBOT_ID = 2**31 - 1
# the DDS domains the governance and the permissions cover: Cyclone's access control parser refuses
# ids above 230 (PICKET_DDS_DOMAIN allows 0..232: 231 and 232 cannot run secure)
DOMAIN_MIN, DOMAIN_MAX = 0, 230
CA_DAYS = 3650
IDENTITY_DAYS = 825
STATE_FILE = "fleet.json"


class SecureError(Exception):
    """a mistake the caller can fix (bad id, missing authority, openssl failure): one clear line"""


# ---------------------------------------------------------------- rights of each kind of process

def robot_rights(robot_id):
    """(publish, subscribe) topic patterns of robot `robot_id`"""
    n = str(robot_id)
    return (["robot/%s/wheels" % n, "fleet/robots", "fleet/claims", "fleet/telemetry"],
            ["robot/%s/sonar" % n, "robot/%s/rgbd" % n, "fleet/robots", "fleet/claims", "sim/events"])


def process_rights(name, drive_ids=()):
    """(publish, subscribe) topic patterns of a process by its name (sim, monitor, recorder, bridge,
    teleop, robot-N); DDS topic patterns are fnmatch patterns on the topic name ('*' also matches '/')"""
    if name == "sim":
        return (["robot/*/sonar", "robot/*/rgbd", "sim/truth", "sim/events"],
                ["robot/*/wheels", "fleet/robots", "intruder/*/wheels"])
    if name in ("monitor", "recorder"):
        return ([], ["*"])
    if name == "bridge":
        return (["robot/%d/wheels" % i for i in sorted(drive_ids)], ["*"])
    if name == "teleop":
        return (["intruder/*/wheels"], ["sim/truth", "sim/events"])
    m = re.fullmatch(r"robot-([0-9]+)", name)
    if m:
        return robot_rights(int(m.group(1)))
    raise SecureError("unknown process name '%s' (sim, monitor, recorder, bridge, teleop or robot-N)" % name)


def check_robot_id(value):
    """a robot id as an int, or SecureError naming the bad value"""
    try:
        rid = int(str(value).strip())
    except ValueError:
        raise SecureError("robot id '%s' is not an integer" % value) from None
    if rid < 1 or rid > MAX_ROBOT_ID:
        raise SecureError("robot id %d out of range 1..%d" % (rid, MAX_ROBOT_ID))
    return rid


# ---------------------------------------------------------------- openssl

def openssl(*args, stdin=None):
    """runs openssl; SecureError with its message when it fails"""
    try:
        p = subprocess.run(["openssl"] + list(args), input=stdin, capture_output=True, text=True)
    except FileNotFoundError:
        raise SecureError("openssl is not installed (Debian package 'openssl')") from None
    if p.returncode != 0:
        raise SecureError("openssl %s failed: %s" % (args[0], (p.stderr or p.stdout).strip()))
    return p.stdout


def write_private(path, text):
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(text)


def new_key(path):
    """an EC P-256 private key (ECDSA-SHA256 is one of the two algorithms Cyclone's PKI-DH accepts and
    its handshakes are cheaper than RSA-2048's), readable by the owner only"""
    write_private(path, openssl("genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256"))


def subject_of(cert_path):
    """the certificate's subject as the permissions document must spell it (RFC 2253)"""
    out = openssl("x509", "-in", cert_path, "-noout", "-subject", "-nameopt", "RFC2253").strip()
    return out[len("subject="):].strip() if out.startswith("subject=") else out


def make_authority(ca_dir, label):
    os.makedirs(ca_dir, exist_ok=True)
    key, cert = os.path.join(ca_dir, "ca.key"), os.path.join(ca_dir, "ca.pem")
    new_key(key)
    openssl("req", "-x509", "-new", "-key", key, "-sha256", "-days", str(CA_DAYS),
            "-subj", "/O=%s/CN=%s" % (ORGANISATION, label),
            # the authority signs the governance and permissions documents too (S/MIME): digitalSignature
            "-addext", "basicConstraints=critical,CA:TRUE", "-addext", "keyUsage=critical,keyCertSign,cRLSign,digitalSignature",
            "-out", cert)
    return cert, key


def issue_identity(sec, name):
    """key and certificate of process `name`, signed by the fleet's authority"""
    ident = os.path.join(sec, "identities")
    os.makedirs(ident, exist_ok=True)
    key, csr, cert = (os.path.join(ident, name + ext) for ext in (".key", ".csr", ".pem"))
    new_key(key)
    openssl("req", "-new", "-key", key, "-subj", "/O=%s/CN=%s" % (ORGANISATION, name), "-out", csr)
    ca_cert, ca_key = os.path.join(sec, "ca", "ca.pem"), os.path.join(sec, "ca", "ca.key")
    openssl("x509", "-req", "-in", csr, "-CA", ca_cert, "-CAkey", ca_key, "-CAcreateserial",
            "-CAserial", os.path.join(sec, "ca", "ca.srl"), "-days", str(IDENTITY_DAYS), "-sha256", "-out", cert)
    os.remove(csr)
    return cert, key


def sign(sec, xml_path):
    """an S/MIME signature of `xml_path` by the fleet's authority (what Cyclone's access control reads)"""
    out = xml_path[:-len(".xml")] + ".p7s"
    openssl("smime", "-sign", "-in", xml_path, "-text", "-out", out,
            "-signer", os.path.join(sec, "ca", "ca.pem"), "-inkey", os.path.join(sec, "ca", "ca.key"))
    return out


# ---------------------------------------------------------------- documents

DDS_HEAD = ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"\n'
            '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/%s">\n')


def governance_xml(protection):
    """the fleet's governance: no unauthenticated participant joins; discovery and liveliness are
    encrypted; every topic has read and write access control; data and metadata as `protection` says"""
    kind = {"encrypt": "ENCRYPT", "sign": "SIGN", "none": "NONE"}[protection]
    return (DDS_HEAD % "omg_shared_ca_governance.xsd" + """  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>%d</min><max>%d</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>%s</metadata_protection_kind>
          <data_protection_kind>%s</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
""" % (DOMAIN_MIN, DOMAIN_MAX, kind, kind))


def xml_escape(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def permissions_xml(name, subject, publish, subscribe, not_before, not_after):
    """one grant: `subject` may publish and subscribe to exactly these topic patterns; the rest is denied"""
    def topics(patterns):
        return "".join("<topic>%s</topic>" % xml_escape(t) for t in patterns)
    rule = ("      <allow_rule>\n"
            "        <domains><id_range><min>%d</min><max>%d</max></id_range></domains>\n" % (DOMAIN_MIN, DOMAIN_MAX))
    if publish:
        rule += "        <publish><topics>%s</topics></publish>\n" % topics(publish)
    if subscribe:
        rule += "        <subscribe><topics>%s</topics></subscribe>\n" % topics(subscribe)
    rule += "      </allow_rule>\n"
    return (DDS_HEAD % "omg_shared_ca_permissions.xsd" + """  <permissions>
    <grant name="%s">
      <subject_name>%s</subject_name>
      <validity><not_before>%s</not_before><not_after>%s</not_after></validity>
%s      <default>DENY</default>
    </grant>
  </permissions>
</dds>
""" % (xml_escape(name), xml_escape(subject), not_before, not_after, rule))


def security_section(sec, name):
    def uri(*parts):
        return "file:" + os.path.join(sec, *parts)
    return """    <Security>
      <Authentication>
        <IdentityCA>%s</IdentityCA>
        <IdentityCertificate>%s</IdentityCertificate>
        <PrivateKey>%s</PrivateKey>
      </Authentication>
      <AccessControl>
        <PermissionsCA>%s</PermissionsCA>
        <Governance>%s</Governance>
        <Permissions>%s</Permissions>
      </AccessControl>
      <Cryptographic/>
    </Security>
""" % (uri("ca", "ca.pem"), uri("identities", name + ".pem"), uri("identities", name + ".key"),
       uri("ca", "ca.pem"), uri("governance.p7s"), uri("permissions", name + ".p7s"))


def config_xml(sec, name, domain=None, base_path=LOOPBACK_CONFIG):
    """the project's loopback config with this process's <Security> added: to its one <Domain Id="any">
    (every participant of the process is secure), or, with `domain`, in a <Domain Id="domain"> of its own
    so that the process's participants in other domains stay plain (the ROS bridge's ROS-facing one)"""
    with open(base_path) as f:
        base = f.read()
    if base.count("  </Domain>") != 1 or base.count("</CycloneDDS>") != 1:
        raise SecureError("%s: expected exactly one <Domain> element, found %d" % (base_path, base.count("</Domain>")))
    head = "<!-- generated by scripts/picket_secure.py for '%s' from %s -->\n" % (name, base_path)
    base = base.replace("<CycloneDDS", head + "<CycloneDDS", 1)
    if domain is None:
        return base.replace("  </Domain>", security_section(sec, name) + "  </Domain>")
    return base.replace("</CycloneDDS>", '  <Domain Id="%d">\n%s  </Domain>\n</CycloneDDS>'
                        % (domain, security_section(sec, name)))


# ---------------------------------------------------------------- fleet state

def security_dir(run_dir):
    return os.path.join(os.path.abspath(run_dir), "security")


def load_state(sec):
    path = os.path.join(sec, STATE_FILE)
    if not os.path.exists(path):
        raise SecureError("%s: no fleet authority here (run 'prepare' first)" % sec)
    with open(path) as f:
        return json.load(f)


def save_state(sec, state):
    tmp = os.path.join(sec, STATE_FILE + ".tmp")
    with open(tmp, "w") as f:
        json.dump(state, f, indent=2)
    os.replace(tmp, os.path.join(sec, STATE_FILE))


def add_process(sec, state, name):
    """identity, signed permissions and config of one process; returns the config path"""
    cert, _ = issue_identity(sec, name)
    publish, subscribe = process_rights(name, state.get("drive", []))
    now = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0, tzinfo=None)
    # a day of slack before: clocks of the fleet's processes need not agree to the second
    not_before = (now - datetime.timedelta(days=1)).isoformat()
    not_after = (now + datetime.timedelta(days=IDENTITY_DAYS)).isoformat()
    perm_dir = os.path.join(sec, "permissions")
    os.makedirs(perm_dir, exist_ok=True)
    perm = os.path.join(perm_dir, name + ".xml")
    with open(perm, "w") as f:
        f.write(permissions_xml(name, subject_of(cert), publish, subscribe, not_before, not_after))
    sign(sec, perm)
    conf_dir = os.path.join(sec, "configs")
    os.makedirs(conf_dir, exist_ok=True)
    conf = os.path.join(conf_dir, name + ".xml")
    # the bridge also has a ROS-facing participant in another domain: security for the fleet's domain only
    with open(conf, "w") as f:
        f.write(config_xml(sec, name, state.get("domain", 0) if name == "bridge" else None))
    state["processes"][name] = conf
    save_state(sec, state)
    return conf


def check_domain(value):
    try:
        d = int(value)
    except (TypeError, ValueError):
        raise SecureError("domain '%s' is not an integer" % value) from None
    if d < DOMAIN_MIN or d > DOMAIN_MAX:
        raise SecureError("domain %d: DDS Security here covers domains %d..%d" % (d, DOMAIN_MIN, DOMAIN_MAX))
    return d


def prepare(run_dir, robot_ids, protection="encrypt", drive_ids=(), extra=("recorder", "bridge", "teleop"), domain=None):
    """A new fleet authority under run_dir/security and one identity, permissions document and config
    for the sim, the monitor, each robot id and the `extra` processes; {process name: config path}.
    `protection`: what topic data gets (encrypt, sign, none: authenticated and access-controlled only).
    `domain`: the fleet's DDS domain (default PICKET_DDS_DOMAIN, else 0); only the bridge's config names it."""
    if protection not in PROTECTIONS:
        raise SecureError("protection '%s': expected one of %s" % (protection, ", ".join(PROTECTIONS)))
    ids = sorted({check_robot_id(i) for i in robot_ids})
    drive = sorted({check_robot_id(i) for i in drive_ids})
    check_domain(domain if domain is not None else (os.environ.get("PICKET_DDS_DOMAIN") or 0))
    sec = security_dir(run_dir)
    if os.path.exists(os.path.join(sec, STATE_FILE)):
        raise SecureError("%s already holds a fleet authority; use add-robot, or a new run folder" % sec)
    os.makedirs(sec, exist_ok=True)
    os.chmod(sec, 0o700)
    make_authority(os.path.join(sec, "ca"), "picket fleet authority %s" % os.path.basename(os.path.dirname(sec)))
    gov = os.path.join(sec, "governance.xml")
    with open(gov, "w") as f:
        f.write(governance_xml(protection))
    sign(sec, gov)
    if domain is None:
        domain = os.environ.get("PICKET_DDS_DOMAIN") or 0
    state = {"protection": protection, "drive": drive, "domain": check_domain(domain), "processes": {}}
    save_state(sec, state)
    for name in ["sim", "monitor"] + list(extra) + ["robot-%d" % i for i in ids]:
        add_process(sec, state, name)
    return dict(state["processes"])


def add_robot(run_dir, robot_id):
    """Identity, permissions and config of robot `robot_id`, issued by the fleet's existing authority
    (picket add); the config path. An id that already has one gets the same config back."""
    rid = check_robot_id(robot_id)
    sec = security_dir(run_dir)
    state = load_state(sec)
    name = "robot-%d" % rid
    if name in state["processes"] and os.path.exists(state["processes"][name]):
        return state["processes"][name]
    return add_process(sec, state, name)


def config_from(run_dir, name, base_path):
    """A secure config of process `name` built on another base config than the loopback one (a network
    namespace host's, picket up --netns); its path. The identity and permissions are the prepared ones."""
    sec = security_dir(run_dir)
    state = load_state(sec)
    if name not in state["processes"]:
        raise SecureError("%s: no identity for '%s' (prepare or add-robot first)" % (sec, name))
    stem = os.path.splitext(os.path.basename(base_path))[0]
    conf = os.path.join(sec, "configs", "%s.%s.xml" % (name, stem))
    with open(conf, "w") as f:
        f.write(config_xml(sec, name, state.get("domain", 0) if name == "bridge" else None, base_path))
    return conf


def configs(run_dir):
    """{process name: config path} of a prepared fleet"""
    return dict(load_state(security_dir(run_dir))["processes"])


# ---------------------------------------------------------------- command line

def parse_ids(text):
    return [check_robot_id(t) for t in text.split(",") if t.strip()] if text else []


def main(argv):
    ap = argparse.ArgumentParser(prog="picket_secure.py", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("prepare", help="new authority, identities, governance, permissions, configs")
    p.add_argument("--dir", required=True, help="run folder (material goes to DIR/security)")
    p.add_argument("--robots", default="", help="robot ids, comma-separated")
    p.add_argument("--protection", default="encrypt", choices=PROTECTIONS, help="topic data protection")
    p.add_argument("--drive", default="", help="robot ids the bridge may drive, comma-separated")
    p.add_argument("--domain", default=None, help="the fleet's DDS domain (default PICKET_DDS_DOMAIN, else 0)")
    a = sub.add_parser("add-robot", help="identity, permissions and config of one more robot")
    a.add_argument("--dir", required=True)
    a.add_argument("--id", required=True)
    s = sub.add_parser("show", help="print {process: config} as JSON")
    s.add_argument("--dir", required=True)
    args = ap.parse_args(argv)
    try:
        if args.cmd == "prepare":
            out = prepare(args.dir, parse_ids(args.robots), args.protection, parse_ids(args.drive),
                          domain=args.domain)
        elif args.cmd == "add-robot":
            out = {"robot-%d" % check_robot_id(args.id): add_robot(args.dir, args.id)}
        else:
            out = configs(args.dir)
    except SecureError as e:
        print("picket_secure: %s" % e, file=sys.stderr)
        return 2
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
