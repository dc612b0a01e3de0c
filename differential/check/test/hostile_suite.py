#!/usr/bin/env python3
"""The hostile-implementation suite: transforms_check run on a child that
misbehaves in one way (hostile_child.py, hostile_impl.cc), or with outputs
it cannot write, and what it must make of it: the verdict (a regex on its
output), the exit status, the time taken (at most the case's bound) and no
process left behind (every process the run started carries a tag in its
environment; none may be alive once the checker has exited). A JSON report,
when asked for, must be valid UTF-8 JSON.

    hostile_suite.py --checker <transforms_check> --child <hostile_child.py>
        --lib <libtransforms_check_hostile_impl.so> --python <python3> <case>

One CTest entry per case (label check). A case ends "seen to fail" on the
checker from before this suite when run with --checker pointing at it.
"""

import argparse
import json
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time
import uuid

# A run of --only rotate_vector through the Python child makes ~10 calls
# and takes ~1 s; the bounds leave room for a loaded 2-core machine. A
# timed-out call costs --timeout-ms (TIMEOUT_MS) more.
TIMEOUT_MS = 1000
QUICK = 20.0  # seconds: a run with at most a couple of stopped calls
REFUSED = 5.0  # seconds: a refusal before the run starts
STOPPED = 5.0  # seconds: the checker sent SIGTERM after 1.5 s, then its sweep
FLOOD = 60.0  # seconds: 300 MB through a pipe and refused at 256 MB
HUGE = 60.0  # seconds: a 100 MB answer read and parsed once (was 203 s)
# The checker's default --timeout-ms: a flood must be refused, and a huge
# answer read, before it (the Python child needs seconds to write 100 MB).
FLOOD_TIMEOUT_MS = 20000


def case(verdict, status, bound, argv=None, lib_mode=None, json=False, not_verdict=None,
         prepare=None, check=None, stdout=None, mode=None, timeout_ms=TIMEOUT_MS,
         terminate_after=None, lib_path=None):
    """mode: hostile_child.py's mode (default: the case's name);
    terminate_after: seconds after which the checker itself gets SIGTERM."""
    return dict(verdict=verdict, status=status, bound=bound, argv=argv, lib_mode=lib_mode,
                json=json, not_verdict=not_verdict, prepare=prepare, check=check, stdout=stdout,
                mode=mode, timeout_ms=timeout_ms, terminate_after=terminate_after,
                lib_path=lib_path)


FAIL = r"FAIL rotate_vector\.mju .*-- "

CASES = {
    # The twin: a right child passes, so the suite can tell.
    "correct": case(r"result: CORRECT", 0, QUICK, json=True),
    "crash": case(FAIL + r"crashed on a batch .*SIGSEGV", 1, QUICK),
    "hang": case(FAIL + r"timed out", 1, QUICK),
    "ignore_sigterm": case(FAIL + r"timed out", 1, QUICK),
    "exit": case(FAIL + r"crashed .*exit status 7", 1, QUICK),
    "fork": case(r"result: CORRECT", 0, QUICK),
    # The grandchild holds the pipe open: still a crash, not a time-out.
    "setsid_crash": case(FAIL + r"crashed .*SIGSEGV", 1, QUICK, not_verdict=r"timed out"),
    "daemon": case(r"result: CORRECT", 0, QUICK),
    # The checker itself stopped (a CTest time-out, Ctrl-C) while its child
    # hangs: it takes the child and the daemon with it, and ends by SIGTERM.
    "daemon_hang": case(r"", -signal.SIGTERM, STOPPED, timeout_ms=FLOOD_TIMEOUT_MS,
                        terminate_after=1.5),
    "flood": case(FAIL + r"malformed answer: wrote more than 256 MB", 1, FLOOD,
                  timeout_ms=FLOOD_TIMEOUT_MS),
    "huge_valid": case(r"result: CORRECT", 0, HUGE, timeout_ms=FLOOD_TIMEOUT_MS),
    "partial": case(FAIL + r"crashed .*exit status 0", 1, QUICK),
    "extra_lines": case(FAIL + r"malformed answer: .*bytes after the answer's last line", 1, QUICK),
    # The late line is the first call's fault, not the second call's.
    "late_lines": case(r"FAIL rotate_vector\.protocol .*(wrote 6 bytes after its answer|wrote more after its answer)", 1, QUICK,
                       not_verdict=FAIL),
    "answer_and_exit": case(r"FAIL rotate_vector\.protocol .*ended after its answer", 1, QUICK,
                            not_verdict=FAIL),
    "invalid_utf8": case(FAIL + r'malformed answer: .*"\\xff\\xfe\\xe2\\x82" is not a number', 1,
                         QUICK, json=True),
    "utf8_stderr": case(FAIL + r"crashed .*exit status 3 \(its stderr: \\x[0-9a-f]{2}", 1, QUICK,
                        json=True),
    "escapes": case(FAIL + r"crashed .*its stderr: \\x1b\[2J\\x1b\]0;owned\\x07 nul:\\x00", 1,
                    QUICK, json=True),
    "nul": case(FAIL + r'malformed answer: .*sample 0: "1\\x00junk" is not a number', 1, QUICK),
    "hello_flood": case(r"wrote more than 256 MB without answering the hello", 2, FLOOD,
                        timeout_ms=FLOOD_TIMEOUT_MS),
    "stderr_flood": case(r"result: CORRECT", 0, QUICK, timeout_ms=FLOOD_TIMEOUT_MS),
    "provides_none": case(r"provides none of the functions --only asks for", 2, REFUSED),
    # The C ABI runner with a hostile library.
    "lib_correct": case(r"result: CORRECT", 0, QUICK, lib_mode=""),
    "lib_print_at_load": case(r"result: CORRECT", 0, QUICK, lib_mode="print_at_load"),
    "lib_print_in_call": case(r"result: CORRECT", 0, QUICK, lib_mode="print_in_call"),
    "lib_setsid_crash": case(FAIL + r"crashed .*SIGSEGV", 1, QUICK, lib_mode="setsid_crash",
                             not_verdict=r"timed out"),
}


# --- the checker's own outputs and arguments -------------------------------------
def fifo(tmp, _lib):
    os.mkfifo(os.path.join(tmp, "report.json"))


def still_fifo(tmp):
    assert stat.S_ISFIFO(os.stat(os.path.join(tmp, "report.json")).st_mode), "the FIFO was replaced"


def symlink(tmp, _lib):
    with open(os.path.join(tmp, "real.json"), "w") as f:
        f.write("old\n")
    os.symlink("real.json", os.path.join(tmp, "report.json"))


def library_named_in_latin1(tmp, lib):
    shutil.copy(lib, os.path.join(tmp, "\udcff.so"))  # the file name's byte 0xff


def written_through(tmp):
    assert os.path.islink(os.path.join(tmp, "report.json")), "the symlink was replaced"
    with open(os.path.join(tmp, "real.json"), encoding="utf-8") as f:
        json.load(f)
    left = sorted(n for n in os.listdir(tmp) if n not in ("real.json", "report.json", "misbehaved"))
    assert not left, "left beside the report: %s" % left


CASES.update({
    # A path that is not UTF-8 is the user's, but the report must stay valid.
    "lib_path_invalid_utf8": case(r"result: CORRECT", 0, QUICK, lib_mode="", json=True,
                                  prepare=library_named_in_latin1, lib_path="{tmp}/\udcff.so"),
    "json_fifo": case(r"--json .*report\.json: exists and is not a regular file", 2, REFUSED,
                      argv=["--json", "{tmp}/report.json"], prepare=fifo, check=still_fifo, mode="correct"),
    "json_symlink": case(r"result: CORRECT", 0, QUICK, argv=["--json", "{tmp}/report.json"],
                         prepare=symlink, check=written_through, mode="correct"),
    "json_unwritable": case(r"--json /proc/report\.json: cannot create a file in /proc", 2,
                            REFUSED, argv=["--json", "/proc/report.json"], mode="correct"),
    "json_under_a_file": case(r"--json /dev/null/report\.json: cannot create a file in /dev/null",
                              2, REFUSED, argv=["--json", "/dev/null/report.json"], mode="correct"),
    "stdout_full": case(r"cannot write the summary to stdout: No space left on device", 2, QUICK,
                        stdout="/dev/full", mode="correct"),
})
for label, seed in {"negative": "-1", "space": " 7", "plus": "+7",
                    "too_big": "18446744073709551616", "empty": ""}.items():
    CASES["seed_" + label] = case(r"--seed .*: not a whole number", 2, REFUSED,
                                  argv=["--seed", seed], mode="correct")


def tagged_processes(tag):
    """Pids of live processes whose environment holds TAG."""
    found = []
    needle = ("TC_HOSTILE_TAG=" + tag).encode()
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open("/proc/%s/environ" % pid, "rb") as f:
                if needle in f.read().split(b"\0"):
                    found.append(int(pid))
        except OSError:
            pass
    return found


def main():
    parser = argparse.ArgumentParser()
    for flag in ("--checker", "--child", "--lib", "--python"):
        parser.add_argument(flag, required=True)
    parser.add_argument("case", choices=sorted(CASES))
    args = parser.parse_args()
    name, c = args.case, CASES[args.case]
    tag = uuid.uuid4().hex
    env = dict(os.environ, TC_HOSTILE_TAG=tag)
    with tempfile.TemporaryDirectory() as tmp:
        env["TC_HOSTILE_ONCE"] = os.path.join(tmp, "misbehaved")
        if c["prepare"]:
            c["prepare"](tmp, args.lib)
        argv = [args.checker, "--only", "rotate_vector", "--timeout-ms", str(c["timeout_ms"])]
        argv += [a.format(tmp=tmp) for a in (c["argv"] or [])]
        report = os.path.join(tmp, "report.json")
        if c["json"]:
            argv += ["--json", report]
        if c["lib_mode"] is not None:
            env["TC_HOSTILE_LIB_MODE"] = c["lib_mode"]
            argv += ["--lib", (c["lib_path"] or args.lib).format(tmp=tmp)]
        else:
            argv += ["--", args.python, args.child, c["mode"] or name]
        stdout = open(c["stdout"], "wb") if c["stdout"] else subprocess.PIPE
        start = time.monotonic()
        # The bound is enforced here too (twice it): a checker that hangs fails.
        process = subprocess.Popen(argv, env=env, stdout=stdout, stderr=subprocess.PIPE)
        try:
            if c["terminate_after"]:
                try:
                    process.wait(timeout=c["terminate_after"])
                except subprocess.TimeoutExpired:
                    process.send_signal(signal.SIGTERM)
            out, err = process.communicate(timeout=2 * c["bound"] + 10)
            status, out = process.returncode, out or b""
        except subprocess.TimeoutExpired:
            process.kill()
            out, err = process.communicate()
            status, out = "killed after %.0f s" % (2 * c["bound"] + 10), out or b""
        seconds = time.monotonic() - start
        left = tagged_processes(tag)
        for pid in left:  # so that a failing case does not leak into the next
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        text = out + err
        sys.stdout.buffer.write(text[-6000:])
        print("\n--- case %s: exit %s, %.1f s (bound %.0f s), %d process(es) left" %
              (name, status, seconds, c["bound"], len(left)))
        problems = []
        if status != c["status"]:
            problems.append("exit status %s, expected %d" % (status, c["status"]))
        shown = text.decode("utf-8", "replace")
        if not re.search(c["verdict"], shown):
            problems.append("output does not match %r" % c["verdict"])
        if c["not_verdict"] and re.search(c["not_verdict"], shown):
            problems.append("output matches %r, which it must not" % c["not_verdict"])
        if seconds > c["bound"]:
            problems.append("took %.1f s, more than the bound %.0f s" % (seconds, c["bound"]))
        if left:
            problems.append("%d process(es) left behind: %s" % (len(left), left))
        # An outcome is named once ("malformed answer: malformed answer: ..." was).
        doubled = re.search(r"(malformed answer|answered error|crashed|timed out): \1\b", shown)
        if doubled:
            problems.append("the outcome is named twice: %r" % doubled.group(0))
        # Nothing the child wrote reaches the terminal raw.
        for byte in (b"\x1b", b"\x00", b"\x07"):
            if byte in text:
                problems.append("the output holds the raw byte %r" % byte)
        try:
            text.decode("utf-8")
        except UnicodeDecodeError as e:
            problems.append("the output is not valid UTF-8: %s" % e)
        if c["json"]:
            try:
                with open(report, encoding="utf-8") as f:
                    document = json.load(f)
                if document.get("exit_status") != c["status"]:
                    problems.append("the report's exit_status is %r" % document.get("exit_status"))
            except (OSError, ValueError) as e:
                problems.append("no valid JSON report: %s" % e)
        if c["check"]:
            try:
                c["check"](tmp)
            except (AssertionError, OSError, ValueError) as e:
                problems.append(str(e))
    for p in problems:
        print("FAILED: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
