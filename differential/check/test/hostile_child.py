#!/usr/bin/env python3
"""A batch-protocol child (PROTOCOL.md) that serves rotate_vector correctly,
in plain Python, except for one way of misbehaving, chosen by argv[1], on
its first rotate_vector call. hostile_suite.py runs transforms_check on it
and says what the checker must make of each.

    hostile_child.py <mode>

It misbehaves on the first rotate_vector call of its process; with the
environment variable TC_HOSTILE_ONCE set (a path; hostile_suite.py sets it),
only on the first such call of the whole run (the file records it), so that
the fresh child the checker starts after a failure behaves.

Modes (what happens on that call unless said otherwise):
  correct         nothing: the twin that proves the suite can pass
  crash           SIGSEGV mid-batch
  hang            never answers
  ignore_sigterm  ignores SIGTERM, then never answers
  exit            exits 7 mid-batch
  fork            leaves a child sleeping in its process group; answers right
  setsid_crash    a child calls setsid() and keeps stdout open; then SIGSEGV
  daemon          double fork + setsid, the grandchild sleeps; answers right
  daemon_hang     a daemonized grandchild, then never answers (the suite
                  sends the checker SIGTERM meanwhile)
  flood           300 MB without a newline
  huge_valid      a right answer padded with spaces to ~100 MB
  partial         half the answer's lines and half a line, then exits
  extra_lines     a right answer plus one line, in the same write
  late_lines      a right answer, then (200 ms later) one more line
  answer_and_exit a right answer, then exits unasked
  invalid_utf8    a word of invalid UTF-8 (and a cut character) in the answer
  utf8_stderr     stderr ending in a character cut by the tail; then exits 3
  escapes         stderr with an escape sequence and NUL bytes; then exits 3
  nul             "1\\0junk" as the first number
  provides_none   provides nothing at all
  hello_flood     300 MB without a newline instead of the hello's answer
  stderr_flood    200 MB on stderr, then a right answer
"""

import math
import os
import signal
import sys
import time

MODE = sys.argv[1]
OUT = sys.stdout.buffer
SLEEP_SECONDS = 600  # longer than any test: a process left behind shows


def rotate(q, v):
    """q v q* for a unit q = [w, x, y, z], as t = 2 r x v, v + w t + r x t."""
    w, r = q[0], q[1:]

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    t = [2 * c for c in cross(r, v)]
    u = cross(r, t)
    return [v[i] + w * t[i] + u[i] for i in range(3)]


def number(x):
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(x)


def answer_lines(lines):
    out = []
    for line in lines:
        values = [float(word) for word in line.split()]
        out.append(" ".join(number(x) for x in rotate(values[:4], values[4:7])))
    return out


def send(data):
    OUT.write(data)
    OUT.flush()


def sleep_forever():
    while True:
        time.sleep(SLEEP_SECONDS)


def misbehave(count, lines):
    """The first rotate_vector call in MODE; returns True when it answered."""
    body = answer_lines(lines)
    right = ("ok %d\n" % count + "".join(b + "\n" for b in body)).encode()
    if MODE == "crash":
        send(right[: len(right) // 2])
        os.kill(os.getpid(), signal.SIGSEGV)
    if MODE == "hang":
        sleep_forever()
    if MODE == "ignore_sigterm":
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        sleep_forever()
    if MODE == "exit":
        send(right[: len(right) // 2])
        os._exit(7)
    if MODE == "fork":
        if os.fork() == 0:
            sleep_forever()
        send(right)
        return True
    if MODE == "setsid_crash":
        if os.fork() == 0:
            os.setsid()
            sleep_forever()  # holds the stdout pipe open
        time.sleep(0.1)
        os.kill(os.getpid(), signal.SIGSEGV)
    if MODE == "daemon":
        if os.fork() == 0:
            os.setsid()
            if os.fork() == 0:
                sleep_forever()
            os._exit(0)
        os.wait()
        send(right)
        return True
    if MODE == "daemon_hang":
        if os.fork() == 0:
            os.setsid()
            if os.fork() == 0:
                sleep_forever()
            os._exit(0)
        os.wait()
        sleep_forever()
    if MODE == "stderr_flood":
        chunk = b"e" * (1 << 20)
        for _ in range(200):
            sys.stderr.buffer.write(chunk)
        sys.stderr.flush()
        send(right)
        return True
    if MODE == "flood":
        chunk = b"7" * (1 << 20)
        for _ in range(300):
            send(chunk)
        sleep_forever()
    if MODE == "huge_valid":
        # 2000 lines of ~50 KB: spaces are separators, so the answer is right.
        pad = " " * ((100 << 20) // max(count, 1))
        send(("ok %d\n" % count).encode())
        for b in body:
            OUT.write((b.replace(" ", pad, 1) + "\n").encode())
        OUT.flush()
        return True
    if MODE == "partial":
        half = ("ok %d\n" % count + "".join(b + "\n" for b in body[: count // 2])).encode()
        send(half + body[count // 2].encode()[:10])
        os._exit(0)
    if MODE == "extra_lines":
        send(right + b"0 0 0\n")
        return True
    if MODE == "late_lines":
        send(right)
        time.sleep(0.2)
        send(b"0 0 0\n")
        return True
    if MODE == "answer_and_exit":
        send(right)
        os._exit(0)
    if MODE == "invalid_utf8":
        send(("ok %d\n" % count).encode() + b"\xff\xfe\xe2\x82 0 0\n" + b"".join(
            (b + "\n").encode() for b in body[1:]))
        return True
    if MODE == "utf8_stderr":
        # 2-byte characters then one 3-byte one: the checker's 600-byte
        # stderr excerpt starts in the middle of a character.
        sys.stderr.buffer.write("\u00e9".encode() * 3000 + "\u20ac".encode())
        sys.stderr.flush()
        os._exit(3)
    if MODE == "escapes":
        sys.stderr.buffer.write(b"\x1b[2J\x1b]0;owned\x07 nul:\x00\x00 bell\x07 done\n")
        sys.stderr.flush()
        os._exit(3)
    if MODE == "nul":
        first = body[0].split(" ", 1)
        send(("ok %d\n" % count).encode() + b"1\x00junk " + first[1].encode() + b"\n" + b"".join(
            (b + "\n").encode() for b in body[1:]))
        return True
    send(right)  # "correct"
    return True


def already_misbehaved():
    """True if TC_HOSTILE_ONCE names a file that exists; creates it if not."""
    once = os.environ.get("TC_HOSTILE_ONCE")
    if not once:
        return False
    try:
        os.close(os.open(once, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
        return False
    except FileExistsError:
        return True


def main():
    stdin = sys.stdin.buffer
    if stdin.readline().strip() != b"transforms_check/1":
        return 3
    if MODE == "hello_flood":
        chunk = b"p" * (1 << 20)
        for _ in range(300):
            send(chunk)
        sleep_forever()
    send(b"provides\n" if MODE == "provides_none" else b"provides rotate_vector\n")
    first = True
    while True:
        line = stdin.readline()
        if not line or line.strip() == b"quit":
            return 0
        _, name, count = line.decode().split()
        count = int(count)
        lines = [stdin.readline().decode() for _ in range(count)]
        if name != "rotate_vector":
            send(b"error not provided: " + name.encode() + b"\n")
            continue
        if first and not already_misbehaved():
            first = False
            misbehave(count, lines)
            continue
        send(("ok %d\n" % count + "".join(b + "\n" for b in answer_lines(lines))).encode())


if __name__ == "__main__":
    sys.exit(main())
