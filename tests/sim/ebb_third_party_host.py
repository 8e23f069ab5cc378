#!/usr/bin/env python3
"""A host that burin did not write, against `burin sim --machine axidraw-v3` over its pty.

Written from the EBB command reference alone (shared/reference/ebb/ebb-command-reference.txt,
firmware 3.0+), not from burin's code: every reply is compared byte for byte with the response
format the reference gives for the command, first in the legacy syntax the board boots with,
then after CU,10,1 in the future syntax. The expected step positions are the sums of the
Steps fields sent (the reference's QS: the global step counters).

    python3 ebb_third_party_host.py /path/to/burin
Exit 0 when every reply matched; otherwise each mismatch is printed with what the reference
says and what came.
"""
import os
import re
import subprocess
import sys
import termios
import time
import tty

TIMEOUT = 3.0  # s for any one reply
failures = []


class Link:
    def __init__(self, path):
        self.fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.fd)
        attrs = termios.tcgetattr(self.fd)
        attrs[3] &= ~termios.ECHO
        termios.tcsetattr(self.fd, termios.TCSANOW, attrs)
        self.pending = b""

    def send(self, command):
        os.write(self.fd, command.encode("ascii") + b"\r")

    def read_until(self, done):
        """Bytes until done(bytes) is true or TIMEOUT passes, then 50 ms more of stragglers."""
        deadline = time.monotonic() + TIMEOUT
        data = self.pending
        self.pending = b""
        while not done(data) and time.monotonic() < deadline:
            data += self._read(deadline - time.monotonic())
        quiet = time.monotonic() + 0.05
        while time.monotonic() < quiet:
            data += self._read(quiet - time.monotonic())
        return data

    def _read(self, seconds):
        import select

        ready, _, _ = select.select([self.fd], [], [], max(0.0, seconds))
        if not ready:
            return b""
        try:
            return os.read(self.fd, 256)
        except OSError:
            return b""


def expect(link, command, expected, what):
    """Sends command; the reply must be exactly `expected` (bytes) or match it (a regex)."""
    link.send(command)
    if isinstance(expected, bytes):
        got = link.read_until(lambda d: len(d) >= len(expected))
        ok = got == expected
    else:
        got = link.read_until(lambda d: expected.fullmatch(d) is not None)
        ok = expected.fullmatch(got) is not None
    if not ok:
        failures.append("%s: sent %r, the reference says %r, got %r" % (what, command, expected, got))
    return got


def status(link, future):
    """QG's status byte (two hex digits); the reply framing itself is checked."""
    pattern = re.compile(rb"QG,([0-9A-F]{2})\n" if future else rb"([0-9A-F]{2})\r\n")
    got = expect(link, "QG", pattern, "QG status byte")
    m = pattern.fullmatch(got)
    return int(m.group(1), 16) if m else -1


def wait_idle(link, future):
    """Until QG's CMD, MTR1, MTR2 and FIFO bits (3..0) are all 0; bounded."""
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        s = status(link, future)
        if s >= 0 and (s & 0x0F) == 0:
            return s
        if s < 0:
            return s
        time.sleep(0.05)
    failures.append("the board stayed busy for 10 s")
    return -1


def rate(steps_per_s):
    # LM Rate: steps/s x 2^31 / 25,000 (the 25 kHz ISR's accumulator units).
    return round(steps_per_s * 2**31 / 25000)


def main():
    burin = sys.argv[1]
    link_path = "/tmp/ebb_host_%d" % os.getpid()
    sim = subprocess.Popen(
        [burin, "sim", "--machine", "axidraw-v3", "--speed", "0", "--link", link_path, "-q"],
        stdout=subprocess.PIPE, text=True)
    try:
        first = sim.stdout.readline().strip()
        if not first.startswith("/dev/pts/"):
            print("burin sim did not print its pty: %r" % first)
            return 1
        link = Link(link_path)
        version = re.compile(rb"EBBv13_and_above EB Firmware Version \d+\.\d+\.\d+\r\n")
        # Legacy syntax (the default at boot).
        expect(link, "V", version, "V (legacy)")
        s = status(link, False)
        if s >= 0 and not s & 0x10:
            failures.append("QG after boot: PEN bit 4 (pen up) is 0; the firmware boots pen up")
        expect(link, "SP,1,50", b"OK\r\n", "SP (legacy)")
        expect(link, "SM,100,80,80", b"OK\r\n", "SM (legacy)")
        wait_idle(link, False)
        expect(link, "QS", b"80,80\n\rOK\r\n", "QS (legacy): data<NL><CR>OK<CR><NL>")
        # 400 steps per motor at 1,000 steps/s, no acceleration, both accumulators cleared.
        expect(link, "LM,%d,400,0,%d,-400,0,3" % (rate(1000), rate(1000)), b"OK\r\n", "LM (legacy)")
        wait_idle(link, False)
        expect(link, "QS", b"480,-320\n\rOK\r\n", "QS after LM (legacy)")
        # Future syntax: CU,10,1 sent in legacy mode answers a bare <NL>.
        expect(link, "CU,10,1", b"\n", "CU,10,1 from legacy mode")
        expect(link, "V", re.compile(rb"V,EBBv13_and_above EB Firmware Version \d+\.\d+\.\d+\n"),
               "V (future)")
        s = wait_idle(link, True)
        if s >= 0 and not s & 0x10:
            failures.append("QG (future): the pen is up (SP,1 sent), but bit 4 is 0")
        expect(link, "SP,0,50", b"SP\n", "SP (future)")
        expect(link, "SM,50,-80,-80", b"SM\n", "SM (future)")
        expect(link, "LM,%d,-400,0,%d,400,0,3" % (rate(2000), rate(2000)), b"LM\n", "LM (future)")
        s = wait_idle(link, True)
        if s >= 0 and s & 0x10:
            failures.append("QG (future): the pen is down (SP,0 sent), but bit 4 is 1")
        expect(link, "QS", b"QS,0,0\n", "QS (future): QS,pos1,pos2<NL>")
        expect(link, "SP,1,50", b"SP\n", "SP up (future)")
        os.close(link.fd)
    finally:
        sim.terminate()
        sim.wait(timeout=10)
    for f in failures:
        print("MISMATCH " + f)
    print("%d mismatches" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
