#!/usr/bin/python3
"""System test: the system spread over three network namespaces joined by veth pairs
and a bridge, each with its own address, as three hosts would be: the env server and
the guide on 10.77.<n>.1, the channel proxy on .2, the scouts on .3. DDS discovers
across them by unicast peers (no loopback, no multicast), and the episodes are
exactly gs-eval's in one process. Where the sandbox forbids namespaces the test is
skipped (exit 77) with the reason, never passed.

usage: several_hosts_test.py BIN_DIR DOMAIN [VENDOR]
"""
import os
import shutil
import subprocess
import sys
import tempfile

from harness import ROOT  # noqa: E402
bin_dir, domain = sys.argv[1], sys.argv[2]
vendor = sys.argv[3] if len(sys.argv) > 3 else "cyclonedds"
net = int(domain) % 200  # 10.77.<net>.0/24, distinct per domain
tag = f"gs{os.getpid() % 10000}"
hosts = {"a": 1, "b": 2, "c": 3}
bridge = f"{tag}br"


def sh(*args, check=True):
    return subprocess.run(list(args), capture_output=True, text=True, check=check)


def cleanup():
    for h in hosts:
        sh("ip", "netns", "del", f"{tag}{h}", check=False)
        sh("ip", "link", "del", f"{tag}v{h}", check=False)
    sh("ip", "link", "del", bridge, check=False)


if shutil.which("ip") is None:
    print("SKIPPED: no `ip` command (iproute2) to make network namespaces with")
    sys.exit(77)
probe = sh("ip", "netns", "add", f"{tag}probe", check=False)
if probe.returncode != 0:
    print(f"SKIPPED: network namespaces are not allowed here: {probe.stderr.strip()}")
    sys.exit(77)
sh("ip", "netns", "del", f"{tag}probe")



def make_hosts():
    """Three namespaces on one bridge: the hosts."""
    sh("ip", "link", "add", bridge, "type", "bridge")
    sh("ip", "link", "set", bridge, "up")
    for h, n in hosts.items():
        ns = f"{tag}{h}"
        sh("ip", "netns", "add", ns)
        sh("ip", "link", "add", f"{tag}v{h}", "type", "veth", "peer", "name", "eth0", "netns", ns)
        sh("ip", "link", "set", f"{tag}v{h}", "master", bridge, "up")
        sh("ip", "netns", "exec", ns, "ip", "addr", "add", f"10.77.{net}.{n}/24", "dev", "eth0")
        sh("ip", "netns", "exec", ns, "ip", "link", "set", "eth0", "up")
        sh("ip", "netns", "exec", ns, "ip", "link", "set", "lo", "up")


# A container or chroot may let namespaces be made but not wired (no bridges, no veth
# pairs, no addresses): that is the machine's limit, not a failure of ours.
try:
    make_hosts()
except subprocess.CalledProcessError as e:
    cleanup()
    print(f"SKIPPED: network namespaces can be made here but not configured: `{' '.join(e.cmd)}` failed: "
          f"{(e.stderr or '').strip()}")
    sys.exit(77)

try:
    peers = "".join(f'<Peer address="10.77.{net}.{n}"/>' for n in hosts.values())
    work = tempfile.mkdtemp(prefix="gs-hosts-")
    xml = os.path.join(work, "cyclone_hosts.xml")
    with open(xml, "w") as f:
        f.write('<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any"><General>'
                '<Interfaces><NetworkInterface name="eth0"/></Interfaces><AllowMulticast>false</AllowMulticast>'
                '</General><Discovery><ParticipantIndex>auto</ParticipantIndex>'
                f'<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex><Peers>{peers}</Peers></Discovery>'
                '</Domain></CycloneDDS>\n')
    fast_xml = os.path.join(work, "fastdds_hosts.xml")
    locators = "".join(f"<locator><udpv4><address>10.77.{net}.{n}</address></udpv4></locator>" for n in hosts.values())
    with open(fast_xml, "w") as f:
        f.write('<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>'
                '<transport_descriptors><transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type>'
                '</transport_descriptor></transport_descriptors>'
                '<participant profile_name="hosts" is_default_profile="true"><rtps>'
                '<useBuiltinTransports>false</useBuiltinTransports>'
                '<userTransports><transport_id>udp</transport_id></userTransports>'
                f'<builtin><initialPeersList>{locators}</initialPeersList></builtin>'
                '</rtps></participant></profiles></dds>\n')
    launch = os.path.join(work, "hosts.yaml")
    with open(launch, "w") as f:
        f.write(f"config: {ROOT}/models/finding_treat/config.yaml\nmode: crc\nepisodes: 40\np: 0.1\n"
                f"dds: {vendor}\ndomain: {domain}\nprocesses:\n"
                f"  env_server: {{netns: {tag}a}}\n  guide: {{netns: {tag}a}}\n"
                f"  channel_proxy: {{netns: {tag}b}}\n  scout1: {{netns: {tag}c}}\n  scout2: {{netns: {tag}c}}\n")
    env = dict(os.environ, CYCLONEDDS_URI="file://" + xml, FASTRTPS_DEFAULT_PROFILES_FILE=fast_xml)
    run = subprocess.run([os.path.join(ROOT, "launch", "run"), "--launch", launch, "--bin-dir", bin_dir,
                          "--run-dir", os.path.join(work, "run"), "--timeout", "90", "--compare"],
                         env=env, capture_output=True, text=True, timeout=150)
    print(run.stdout[-1500:], run.stderr[-1500:])
    assert run.returncode == 0, "the run across namespaces failed"
    assert "(netns " + f"{tag}c)" in run.stdout
    assert "same episodes as gs-eval in one process: yes" in run.stdout
    print("several hosts: OK")
finally:
    cleanup()
