#!/usr/bin/env python3
"""ctest doctor_usb_ports: `burin doctor` against USB serial boards that look plugged in.

The VM has no USB bus, so each run gets a private mount namespace (unshare -m) where a fake
sysfs is bound over /sys and a fake /dev over /dev. The sysfs tree is what libserialport 0.1.1
reads on Linux (checked with strace): it lists /sys/class/tty, skips entries whose link target
has "virtual" in it, calls a port USB when the target has "usb" in it, then walks up from
/sys/class/tty/NAME/device one "../" at a time (at most five) until it finds busnum, devnum,
idVendor, idProduct, and then reads product, manufacturer and serial there. The two layouts
below are the kernel's: cdc_acm (the EBB) one level up, usb-serial (CH340) two levels up.
The /dev nodes are real ptys bound over files, so doctor's access check meets real modes and
groups: burin runs as an unprivileged user (setpriv) with and without the dialout group.

Expected matches come from the shipped profiles' usb_ids (read here with tomllib), not from
burin's output. Skips (exit 77) with the reason where a namespace cannot be made.
Usage: doctor_usb_ports.py BURIN_EXE SOURCE_DIR
"""
import grp
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import tomllib
import unittest
from collections import namedtuple

SKIP = 77
USER = 65534  # nobody: not root, so access(2) is the user's, not root's override
USB_ROOT = "devices/pci0000:00/0000:00:14.0/usb1"

# layout: the kernel driver's sysfs shape ("acm", "usb-serial", or "native": no USB ids).
Tty = namedtuple("Tty", "name vid pid product mode layout by_id")
BOARDS = [
    Tty("ttyACM0", "04d8", "fd92", "EiBotBoard", 0o660, "acm", "usb-SchmalzHaus_EiBotBoard-if00"),
    Tty("ttyUSB0", "1a86", "7523", "USB Serial", 0o660, "usb-serial", None),
    # A vendor the GRBL profiles list, with a product they do not (an Arduino Mega): no match.
    Tty("ttyACM1", "2341", "0042", "Arduino Mega 2560", 0o666, "acm", None),
    Tty("ttyUSB1", "1234", "5678", "Unknown Gadget", 0o666, "usb-serial", None),  # in no profile
]
NATIVE = Tty("ttyAMA0", None, None, None, 0o666, "native", None)  # a board's UART


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text + "\n")


def fake_sysfs(sys_dir):
    """The /sys/class/tty links and device directories of BOARDS, NATIVE and a virtual tty."""
    tty_class = os.path.join(sys_dir, "class", "tty")
    os.makedirs(tty_class)
    for bus_port, b in enumerate(BOARDS, start=1):
        usb_dev = f"{USB_ROOT}/1-{bus_port}"
        interface = f"{usb_dev}/1-{bus_port}:1.0"
        # cdc_acm: INTERFACE/tty/NAME, device -> the interface (USB device one level up).
        # usb-serial: INTERFACE/NAME/tty/NAME, device -> INTERFACE/NAME (two levels up).
        parent = interface if b.layout == "acm" else f"{interface}/{b.name}"
        tty = f"{parent}/tty/{b.name}"
        os.makedirs(os.path.join(sys_dir, tty))
        os.symlink(f"../../../{os.path.basename(parent)}", os.path.join(sys_dir, tty, "device"))
        for key, value in [("busnum", "1"), ("devnum", str(bus_port + 1)), ("idVendor", b.vid),
                           ("idProduct", b.pid), ("product", b.product),
                           ("manufacturer", "Maker " + b.vid), ("serial", "SN" + b.pid)]:
            write(os.path.join(sys_dir, usb_dev, key), value)
        os.symlink(f"../../{tty}", os.path.join(tty_class, b.name))
    native = f"devices/platform/fe201000.uart/tty/{NATIVE.name}"
    os.makedirs(os.path.join(sys_dir, native))
    os.symlink(f"../../{native}", os.path.join(tty_class, NATIVE.name))
    os.makedirs(os.path.join(sys_dir, "devices/virtual/tty/tty0"))
    os.symlink("../../devices/virtual/tty/tty0", os.path.join(tty_class, "tty0"))


def profile_matches(source_dir):
    """{"vvvv:pppp": {profile names}} from the shipped profiles' usb_ids."""
    matches = {}
    machines = os.path.join(source_dir, "configs", "machines")
    for file in sorted(os.listdir(machines)):
        if file.endswith(".toml"):
            with open(os.path.join(machines, file), "rb") as f:
                ids = tomllib.load(f)["machine"].get("usb_ids", [])
            for usb_id in ids:
                matches.setdefault(usb_id.lower(), set()).add(file[: -len(".toml")])
    return matches


def parse_ports(text):
    """doctor's "serial ports:" section as {path: (port line, [its indented lines])}."""
    section = text.split("\nserial ports:\n", 1)[1].split("\n\n", 1)[0]
    ports, current = {}, None
    for line in section.splitlines():
        if line.startswith("    ") and current:
            ports[current][1].append(line.strip())
        elif line.startswith("  /dev/"):
            current = line.split()[0]
            ports[current] = (line, [])
    return ports


class DoctorUsbPorts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.burin, cls.source = os.path.realpath(sys.argv[1]), os.path.realpath(sys.argv[2])
        cls.tmp = tempfile.mkdtemp(prefix="burin-doctor-usb-")
        cls.addClassCleanup(shutil.rmtree, cls.tmp)
        os.chmod(cls.tmp, 0o755)  # the unprivileged user walks into the fake /dev
        fake_sysfs(os.path.join(cls.tmp, "sys"))
        dev = os.path.join(cls.tmp, "dev")
        os.makedirs(os.path.join(dev, "serial", "by-id"))
        cls.dialout = grp.getgrnam("dialout").gr_gid
        binds = []
        for t in BOARDS + [NATIVE]:
            master, slave = os.openpty()
            cls.addClassCleanup(os.close, master)
            cls.addClassCleanup(os.close, slave)
            pts = os.ttyname(slave)
            os.chown(pts, 0, cls.dialout)  # as udev leaves a serial device: root:dialout
            os.chmod(pts, t.mode)
            write(os.path.join(dev, t.name), "")
            binds.append(f"mount --bind {pts} {shlex.quote(os.path.join(dev, t.name))}")
            if t.by_id:
                os.symlink(f"../../{t.name}", os.path.join(dev, "serial", "by-id", t.by_id))
        write(os.path.join(dev, "null"), "")
        binds.append(f"mount --bind /dev/null {shlex.quote(os.path.join(dev, 'null'))}")
        binds.append(f"mount --rbind {shlex.quote(dev)} /dev")
        binds.append(f"mount --bind {shlex.quote(os.path.join(cls.tmp, 'sys'))} /sys")
        cls.setup = " && ".join(binds)
        cls.expected = profile_matches(cls.source)

    def doctor(self, groups):
        """burin doctor in a fresh namespace, as USER with these supplementary groups."""
        user = f"setpriv --reuid={USER} --regid={USER} " + (
            f"--groups={','.join(map(str, groups))}" if groups else "--clear-groups")
        home = os.path.join(self.tmp, "home")
        env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": home,
               "XDG_DATA_DIRS": home}  # only the build tree's configs/: no installed profiles
        run = subprocess.run(
            ["unshare", "--mount", "--propagation", "private", "sh", "-c",
             f"{self.setup} && exec {user} {shlex.quote(self.burin)} doctor"],
            capture_output=True, text=True, env=env, timeout=20)
        self.assertIn("serial ports:", run.stdout, run.stderr)
        return run, parse_ports(run.stdout)

    def test_each_board_is_listed_with_its_usb_id_and_matching_profiles(self):
        run, ports = self.doctor(groups=[])
        # The oracle itself must know both boards, or the test below could not fail.
        self.assertIn("axidraw-v3", self.expected.get("04d8:fd92", set()))
        self.assertIn("generic-grbl-servo", self.expected.get("1a86:7523", set()))
        self.assertNotIn("1234:5678", self.expected)
        self.assertNotIn("2341:0042", self.expected)
        self.assertTrue(any(i.startswith("2341:") for i in self.expected))  # but its vendor
        self.assertEqual(set(ports), {"/dev/" + t.name for t in BOARDS + [NATIVE]},
                         run.stdout)  # the virtual tty0 is not a serial port
        for b in BOARDS:
            line, details = ports["/dev/" + b.name]
            usb_id = f"{b.vid}:{b.pid}"
            self.assertEqual(line.split()[1:3], ["usb", usb_id], run.stdout)
            self.assertIn(b.product, line)
            named = {m.group(1): m.group(2) for d in details
                     if (m := re.fullmatch(r"matches profile (\S+): burin plot SCENE "
                                           r"--machine \1 --port (\S+)", d))}
            self.assertEqual(len(named), sum(d.startswith("matches") for d in details), details)
            self.assertEqual(set(named), self.expected.get(usb_id, set()), run.stdout)
            port = "/dev/serial/by-id/" + b.by_id if b.by_id else "/dev/" + b.name
            self.assertTrue(all(p == port for p in named.values()), details)
        line, details = ports["/dev/" + NATIVE.name]
        self.assertEqual(line.split()[1], "native")
        self.assertIsNone(re.search(r"\b[0-9a-f]{4}:[0-9a-f]{4}\b", line), line)
        self.assertFalse(any(d.startswith("matches") for d in details), details)

    def test_access_check_names_the_dialout_group_only_when_it_is_missing(self):
        run, ports = self.doctor(groups=[])
        for t in BOARDS + [NATIVE]:
            details = ports["/dev/" + t.name][1]
            if t.mode & 0o006:
                self.assertIn("you may open it", details, t.name)
            else:  # root:dialout 0660 and the user is not in dialout
                self.assertIn("problem: cannot open it for reading and writing (Permission "
                              "denied); add yourself to the dialout group (sudo adduser $USER "
                              "dialout), then log in again", details, t.name)
        self.assertEqual(run.returncode, 1, run.stdout)
        self.assertIn("some problems were found", run.stdout)

        run, ports = self.doctor(groups=[self.dialout])
        for path, (_, details) in ports.items():
            self.assertIn("you may open it", details, path)
        self.assertIsNone(re.search(r"^ *problem:", run.stdout, re.M), run.stdout)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)


def skip_reason():
    if os.geteuid() != 0:
        return "needs root: a private mount namespace (unshare -m) to show fake USB boards"
    for tool in ("unshare", "setpriv", "mount"):
        if not shutil.which(tool):
            return f"{tool} (util-linux) is not installed"
    probe = subprocess.run(["unshare", "--mount", "true"], capture_output=True, text=True)
    if probe.returncode != 0:
        return "unshare --mount is refused here: " + probe.stderr.strip()
    try:
        grp.getgrnam("dialout")
    except KeyError:
        return "no dialout group on this system"
    return None


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: doctor_usb_ports.py BURIN_EXE SOURCE_DIR")
    if reason := skip_reason():
        print("SKIP:", reason)
        sys.exit(SKIP)
    unittest.main(argv=sys.argv[:1], verbosity=2)
