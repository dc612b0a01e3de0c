#!/usr/bin/env python3
"""Writes the generated mutant catalog (set "generated", mutants/catalog/generated.json).

Every source and header of lib/ (lib/src/*.cc, *.h, *.inc, lib/include/transforms/**) is
scanned for mutation sites outside comments, strings and preprocessor lines:

  arith      a binary + - * / (or += -= *= /=) turned into its counterpart
  relational < <= > >= == != turned into a neighbour (in a for header: kind "bound")
  logical    && <-> ||
  negation   a ! or a unary minus dropped
  constant   a numeric literal changed (an integer n -> n + 1, a float x -> 2x, 0 -> 1)
  swap       a component or index read from its neighbour (.x -> .y, [0] -> [1], ...)
  statement  an expression statement (assignment, call, single-line if) removed
  string     a string literal's last character dropped (error names, messages, formats)
  call       an .inverse() / .conjugate() / .normalized() dropped, or a.compose(b) -> b.compose(a)

A seeded sample (--seed, printed) of --count sites is drawn, every file getting its share
(at least one); with --check-build, each drawn mutant is first compiled with -fsyntax-only
(the command the build uses for that file, or for a file that includes the header) and a
mutant that does not compile is replaced by the next draw. Each entry's `find` is the
mutated line, widened by whole lines until it occurs exactly once in its file, as
mutants/catalog.cmake requires. Entries marked "equivalent" (or "survives") in the
existing catalog keep that mark and reason when the same mutation is drawn again.

  python3 mutants/generate.py --seed 17 --count 240 --check-build build/release

Deterministic: the same seed, count and tree give the same catalog, byte for byte.

--add-realistic N appends N mutants of six realistic operators instead (ids r-..., see
realistic_sites), drawn evenly over the operators with --seed, every other entry kept:

  python3 mutants/generate.py --add-realistic 40 --seed 26 --check-build build/release

--add-realistic-debug N appends N of the same kinds of bug in the Debug-only door checks
(door_sites), which only the Debug pass of ci/sanitize.sh runs:

  python3 mutants/generate.py --add-realistic-debug 10 --seed 26 --check-build build/release
"""
import argparse
import json
import os
import random
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUT = ROOT / "mutants" / "catalog" / "generated.json"


def lib_files():
    files = sorted((ROOT / "lib" / "src").glob("*.cc"))
    files += sorted((ROOT / "lib" / "src").glob("*.h"))
    files += sorted((ROOT / "lib" / "src").glob("*.inc"))
    files += sorted((ROOT / "lib" / "include" / "transforms").rglob("*.h"))
    return [f.relative_to(ROOT).as_posix() for f in files]


def code_mask(text):
    """text with comments, string/char literals and preprocessor lines blanked (same length)."""
    out = list(text)

    def blank(start, end, keep_newlines=False):
        for k in range(start, end):
            if not (keep_newlines and out[k] == "\n"):
                out[k] = " "

    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#" or (line_start and c in " \t" and text[i:].lstrip(" \t").startswith("#")):
            j = text.find("\n", i)
            j = n if j < 0 else j
            while j > 0 and text[j - 1] == "\\" and j < n:  # continued macro lines
                j2 = text.find("\n", j + 1)
                j = n if j2 < 0 else j2
            blank(i, j)
            i = j
            continue
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            blank(i, j, keep_newlines=True)
            i = j
            continue
        if c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            blank(i + 1, min(j, n))
            i = j + 1
            line_start = False
            continue
        line_start = c == "\n" or (line_start and c in " \t")
        i += 1
    return "".join(out)


BINARY = {" + ": " - ", " - ": " + ", " * ": " / ", " / ": " * ",
          " += ": " -= ", " -= ": " += ", " *= ": " /= ", " /= ": " *= "}
RELATIONAL = {" < ": " <= ", " <= ": " < ", " > ": " >= ", " >= ": " > ", " == ": " != ",
              " != ": " == "}
LOGICAL = {" && ": " || ", " || ": " && "}
COMPONENT = {"w": "x", "x": "y", "y": "z", "z": "x"}
NUMBER = re.compile(r"(?<![\w.])(0x[0-9a-fA-F.]+p[+-]?\d+|\d+\.\d*(?:e[+-]?\d+)?|\d+e[+-]?\d+|\d+)(?![\w.])")
UNARY_MINUS = re.compile(r"(?:(?<=[(\[{,?:=!])|(?<=[(\[{,?:=] )|(?<=return ))-(?=[\w(.])")
NOT = re.compile(r"!(?!=)")
MEMBER = re.compile(r"(?<=[\w)\]])\.([wxyz])\b(?!\s*\()")
INDEX = re.compile(r"(?<=[\w)\]])\[([0-3])\]")
STATEMENT = re.compile(
    r"^\s*(?:[a-z_]\w*(?:\.\w+|\[[^\]]*\])*\s(?:=|\+=|-=|\*=|/=)\s.*;"  # assignment
    r"|(?:[A-Za-z_][\w:]*)\(.*\);"  # call
    r"|if \(.*\) (?:return|continue|break)\b.*;)\s*$")


def changed_number(literal):
    if literal.lower().startswith("0x"):
        mantissa, exponent = literal.lower().split("p")
        return f"{mantissa}p{int(exponent) + 1:+d}"
    if re.fullmatch(r"\d+", literal):
        return str(int(literal) + 1)
    value = float(literal)
    if value == 0.0:
        return "1.0"
    mantissa, _, exponent = literal.lower().partition("e")
    doubled = repr(float(mantissa) * 2)
    return doubled + (("e" + exponent) if exponent else "")


def _token(op, repl):
    return lambda m, text: (m.start(), len(op), repl, f"'{op.strip()}' -> '{repl.strip()}'")


def _in_group(repl, describe):
    """Replaces group 1 of the match by repl(its text); describe(old, new) names the change."""
    def mutate(m, text):
        new = repl(m.group(1))
        return m.start(1), len(m.group(1)), new, describe(m.group(1), new)
    return mutate


def _dropped(what):
    return lambda m, text: (m.start(), m.end() - m.start(), "", what(m))


def _string_shortened(m, text):
    start, end = m.start(1), m.end(1)
    literal = text[start:end]
    if len(literal) < 2 or literal.endswith("\\"):
        return None
    return end - 1, 1, "", f'"{literal[:30]}" loses its last character'


def _compose_swapped(m, text):
    a, b = m.group(1), m.group(2)
    return m.start(), m.end() - m.start(), f"{b}.compose({a})", f"{a}.compose({b}) -> {b}.compose({a})"


# The operator families, one row each: (kind, pattern over the code mask, mutate), where
# mutate(match, text) gives (offset, length, replacement, description), or None to skip
# the site. The order of the rows is the order sites are listed in before sorting.
OPERATORS = (
    [("arith", re.compile(re.escape(op)), _token(op, repl)) for op, repl in BINARY.items()] +
    [("relational", re.compile(re.escape(op)), _token(op, repl)) for op, repl in RELATIONAL.items()] +
    [("logical", re.compile(re.escape(op)), _token(op, repl)) for op, repl in LOGICAL.items()] + [
        ("negation", NOT, _dropped(lambda m: "'!' dropped")),
        ("negation", UNARY_MINUS, _dropped(lambda m: "unary '-' dropped")),
        ("constant", NUMBER, _in_group(changed_number, lambda old, new: f"{old} -> {new}")),
        ("swap", MEMBER, _in_group(COMPONENT.get, lambda old, new: f".{old} -> .{new}")),
        ("swap", INDEX, _in_group(lambda i: str((int(i) + 1) % 3 if int(i) < 3 else 0),
                                  lambda old, new: f"[{old}] -> [{new}]")),
        ("string", re.compile(r'"( +)"'), _string_shortened),
        ("call", re.compile(r"\.(inverse|conjugate|normalized)\(\)"),
         _dropped(lambda m: f".{m.group(1)}() dropped")),
        ("call", re.compile(r"([\w.]+)\.compose\(([\w.]+(?:\(\))?)\)"), _compose_swapped),
    ])


def sites(path, text, mask):
    """Every mutation site: (offset, length, replacement, kind, description, line)."""
    found = []
    line_of = lambda offset: text.count("\n", 0, offset) + 1

    def in_for_header(offset):
        start = text.rfind("\n", 0, offset) + 1
        return re.match(r"\s*for \(", mask[start:offset + 1]) is not None

    for kind, pattern, mutate in OPERATORS:
        for m in pattern.finditer(mask):
            site = mutate(m, text)
            if site is None:
                continue
            offset, length, repl, description = site
            k = "bound" if kind == "relational" and in_for_header(offset) else kind
            found.append((offset, length, repl, k, description))
    offset = 0
    for line in mask.splitlines(keepends=True):
        if STATEMENT.match(line) and line.rstrip().endswith(";") and "{" not in line:
            body = line.rstrip("\n")
            start = offset + len(body) - len(body.lstrip())
            found.append((start, len(body.strip()), "", "statement",
                          f"statement '{text[start:start + len(body.strip())][:60]}' removed"))
        offset += len(line)
    found.sort(key=lambda s: (s[0], s[3], s[2]))
    return [(o, n, r, k, d, line_of(o)) for o, n, r, k, d in found]


# --- realistic operators (--add-realistic) -------------------------------------------
# The generator's operators above change one token anywhere; these change what a
# reviewer's realistic bugs change: a documented canonical form dropped, a threshold
# moved by x0.5 or x2, a validation removed or narrowed, a message's arguments
# swapped, a guard that reads one component, a convention flipped in one place.
# Only lib/src/*.cc (cheap to build); each site is (offset, length, replacement,
# kind, description), as sites() gives.

THRESHOLD = re.compile(r"\b(k[A-Z]\w*(?:Tolerance|Angle|Gap|MinNorm|Crossover))\b")
RELATION = re.compile(r" (?:<|<=|>|>=) ")
MESSAGE_CALL = re.compile(r"\b(at|std::to_string|detail::format_\w+|format_\w+)\(")
ONE_OF_FOUR = re.compile(
    r"std::fmax\(std::fmax\(std::fabs\(([^()]+)\), std::fabs\([^()]+\)\),\s*"
    r"std::fmax\(std::fabs\([^()]+\), std::fabs\([^()]+\)\)\)")
FINITE_CHAIN = re.compile(r"!std::isfinite\(([^()]+)\)(?:\s*\|\|\s*!std::isfinite\([^()]+\))+")
CONVENTION_CALL = re.compile(r"\b(quat_multiply|cross)\(")


def balanced(text, open_paren):
    """(end, args): the index after the ')' matching text[open_paren], and the
    top-level arguments as (start, end) spans."""
    depth, start, args = 0, open_paren + 1, []
    for k in range(open_paren, len(text)):
        c = text[k]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
            if depth == 0:
                args.append((start, k))
                return k + 1, args
        elif c == "," and depth == 1:
            args.append((start, k))
            start = k + 1
    return len(text), args


def statement_end(mask, start):
    """The index after the ';' ending the statement that starts at start (braces balanced)."""
    depth = 0
    for k in range(start, len(mask)):
        if mask[k] in "({[":
            depth += 1
        elif mask[k] in ")}]":
            depth -= 1
        elif mask[k] == ";" and depth <= 0:
            return k + 1
    return len(mask)


def strip_span(text, a, b):
    while a < b and text[a].isspace():
        a += 1
    while b > a and text[b - 1].isspace():
        b -= 1
    return a, b


def realistic_sites(path, text, mask):
    found = []
    for m in re.finditer(r"\bcanonical\(", mask):
        if re.search(r"Quaternion\s+$", mask[:m.start()]):
            continue  # its definition
        end, args = balanced(mask, m.end() - 1)
        a, b = strip_span(text, *args[0])
        found.append((m.start(), end - m.start(), text[a:b], "canonical",
                      f"canonical({text[a:b][:30]}) dropped"))
    for m in re.finditer(r" \+ 0\.0\b", mask):
        found.append((m.start(), m.end() - m.start(), "", "canonical",
                      "'+ 0.0' (which makes -0 into +0) dropped"))
    for m in THRESHOLD.finditer(mask):
        line_start = mask.rfind("\n", 0, m.start()) + 1
        line_end = mask.find("\n", m.end())
        if not RELATION.search(mask[line_start:line_end]):
            continue
        for factor in ("0.5", "2"):
            found.append((m.start(), m.end() - m.start(), f"({factor} * {m.group(1)})",
                          "threshold", f"{m.group(1)} -> {factor} * {m.group(1)}"))
    for m in re.finditer(r"\bif \(", mask):
        cond_end, cond = balanced(mask, m.end() - 1)
        body_end = statement_end(mask, cond_end) if mask[cond_end:].lstrip()[:1] != "{" else \
            balanced(mask, mask.index("{", cond_end))[0]
        body = text[cond_end:body_end]
        if not re.search(r"return Error\{|\bthrow\b|\breject\(|throw_too_many\(", body):
            continue
        a, b = cond[0]
        found.append((a, b - a, "false", "validation",
                      f"validation 'if ({text[a:b][:40]})' removed"))
        # Narrowed: the last operand of a top-level || dropped.
        depth, last_or = 0, None
        for k in range(a, b):
            if mask[k] in "([{":
                depth += 1
            elif mask[k] in ")]}":
                depth -= 1
            elif depth == 0 and mask.startswith(" || ", k):
                last_or = k
        if last_or is not None:
            found.append((last_or, b - last_or, "", "validation",
                          f"validation narrowed: '{text[last_or + 4:b][:40]}' no longer checked"))
    for m in re.finditer(r"\breturn Error\{|\bthrow std::\w+\(|\breject\(", mask):
        end = statement_end(mask, m.start())
        calls = []  # (function, start, end) of each one-argument call the message makes
        for c in MESSAGE_CALL.finditer(mask, m.start(), end):
            call_end, args = balanced(mask, c.end() - 1)
            if len(args) == 1:
                a, b = strip_span(text, *args[0])
                calls.append((c.group(1), a, b))
        # The first two calls of one function with different arguments (at(a), at(b)).
        pair = next(((x, y) for i, x in enumerate(calls) for y in calls[i + 1:]
                     if x[0] == y[0] and text[x[1]:x[2]] != text[y[1]:y[2]]), None)
        if pair:
            (_, a1, b1), (_, a2, b2) = pair
            if b1 <= a2:
                first, second = text[a1:b1], text[a2:b2]
                found.append((a1, b2 - a1, second + text[b1:a2] + first, "message",
                              f"message arguments {first[:20]} and {second[:20]} swapped"))
        if text.startswith("reject(", m.start()):
            _, args = balanced(mask, m.start() + len("reject"))
            if len(args) == 6:
                (a1, _), (_, b1) = args[2], args[3]
                (a2, _), (_, b2) = args[4], args[5]
                a1, b1 = strip_span(text, a1, b1)
                a2, b2 = strip_span(text, a2, b2)
                found.append((a1, b2 - a1, text[a2:b2] + text[b1:a2] + text[a1:b1], "message",
                              "the two arrays a message names swapped"))
    for m in ONE_OF_FOUR.finditer(mask):
        found.append((m.start(), m.end() - m.start(), f"std::fabs({text[m.start(1):m.end(1)]})",
                      "guard", f"a guard over four components reads {text[m.start(1):m.end(1)]} only"))
    for m in FINITE_CHAIN.finditer(mask):
        first = text[m.start():m.start() + len("!std::isfinite(") + len(m.group(1)) + 1]
        found.append((m.start(), m.end() - m.start(), first, "guard",
                      f"a finiteness check reads {m.group(1)} only"))
    for m in CONVENTION_CALL.finditer(mask):
        if re.search(r"(?:Quaternion|Vec3)\s+$", mask[:m.start()]):
            continue  # a definition
        end, args = balanced(mask, m.end() - 1)
        if len(args) != 2:
            continue
        (a1, b1), (a2, b2) = strip_span(text, *args[0]), strip_span(text, *args[1])
        found.append((a1, b2 - a1, text[a2:b2] + text[b1:a2] + text[a1:b1], "convention",
                      f"{m.group(1)}'s arguments swapped (its order convention flipped here)"))
    found.sort(key=lambda s: (s[0], s[3], s[2]))
    line_of = lambda offset: text.count("\n", 0, offset) + 1
    return [(o, n, r, k, d, line_of(o)) for o, n, r, k, d in found]


REALISTIC_KINDS = ("canonical", "threshold", "validation", "message", "guard", "convention")


# --- realistic operators on the Debug doors (--add-realistic-debug) ------------------
# The same taxonomy where only a Debug build runs the code: the unit-quaternion
# door checks (TRANSFORMS_ASSERT_UNIT[_IN], lib/src/assert.cc). A door dropped; a
# function of two quaternions checking its first twice; a member's door naming
# another member; the tolerance moved x0.5 or x2; the message's function and
# quaternion swapped; an array's door reading its first element only. Only the
# Debug pass of ci/sanitize.sh can kill them (mark_debug_only marks each).

DOOR_KINDS = ("door-dropped", "door-argument", "door-name", "door-threshold", "door-message",
              "door-first-only")
UNIT_NORM_TOLERANCE = re.search(r"kUnitNormTolerance = ([0-9.e+-]+);",
                                (ROOT / "lib/include/transforms/tolerances.h").read_text()).group(1)
ASSERT_CALL = re.compile(r"\bTRANSFORMS_ASSERT_UNIT(_IN)?\(")


def door_sites(rel, text, mask):
    found, calls = [], []
    for m in ASSERT_CALL.finditer(mask):
        end, args = balanced(mask, m.end() - 1)
        calls.append((m, end, args))
        found.append((m.start(), end - m.start(), "static_cast<void>(0)", "door-dropped",
                      f"the Debug check '{text[m.start():end][:50]}' removed"))
    for (_, end1, args1), (m2, _, args2) in zip(calls, calls[1:]):
        if text.count("\n", end1, m2.start()) != 1:
            continue  # not the two doors of one function
        a1, b1 = strip_span(text, *args1[0])
        a2, b2 = strip_span(text, *args2[0])
        if text[a1:b1] != text[a2:b2]:
            found.append((a2, b2 - a2, text[a1:b1], "door-argument",
                          f"the second Debug check reads {text[a1:b1]} again, "
                          f"{text[a2:b2]} unchecked"))
    names = [strip_span(text, *args[1]) for m, _, args in calls if m.group(1)]
    distinct = list(dict.fromkeys(text[a:b] for a, b in names))
    for a, b in names:
        if len(distinct) > 1:
            other = distinct[(distinct.index(text[a:b]) + 1) % len(distinct)]
            found.append((a, b - a, other, "door-name",
                          f"the Debug check names {other} instead of {text[a:b]}"))
    if rel == "lib/src/assert.cc":
        m = re.search(r"\bis_unit\(q\)", mask)
        if m:
            for factor in ("0.5", "2"):
                # (assert.cc sees neither <cmath> nor tolerances.h: spelled without them.)
                bound = f"{factor} * {UNIT_NORM_TOLERANCE}"
                found.append((m.start(), m.end() - m.start(),
                              f"(quat_norm(q) - 1.0 <= {bound} && 1.0 - quat_norm(q) <= {bound})",
                              "door-threshold",
                              f"the Debug check's kUnitNormTolerance -> {factor} * kUnitNormTolerance"))
        m = re.search(r"fprintf\(", mask)
        if m:
            _, args = balanced(mask, m.end() - 1)
            if len(args) >= 4:
                (a1, b1), (a2, b2) = strip_span(text, *args[2]), strip_span(text, *args[3])
                found.append((a1, b2 - a1, text[a2:b2] + text[b1:a2] + text[a1:b1], "door-message",
                              f"the Debug message's {text[a1:b1]} and {text[a2:b2][:20]} swapped"))
    debug_lines = debug_only_lines(rel, text)
    for m in re.finditer(r"for \(std::size_t (\w+) = 0; (\w+) < (\w+);", mask):
        line = text.count("\n", 0, m.start()) + 1
        if line in debug_lines and m.group(1) == m.group(2):
            a, b = m.start(2), m.end(3)
            found.append((a, b - a, f"{text[a:b]} && {m.group(1)} == 0", "door-first-only",
                          "an array's Debug check reads its first element only"))
    found.sort(key=lambda s: (s[0], s[3], s[2]))
    line_of = lambda offset: text.count("\n", 0, offset) + 1
    return [(o, n, r, k, d, line_of(o)) for o, n, r, k, d in found]


def draw_realistic(kinds, site_fn, count, seed, check_build, kept, marked, ids, debug_only):
    """Draws count mutants evenly over kinds from site_fn's sites in lib/src/*.cc, each
    compiled first (check_build) and not already in kept; ids are r-<file>-<line>-<kind>-<n>,
    unique among ids (updated). debug_only: every entry must change Debug-only code.
    Returns (entries, stillborn, sites by kind)."""
    taken = {(e["file"], e["find"], e["replace"]) for e in kept}
    by_kind = {k: [] for k in kinds}
    for rel in lib_files():
        if not (rel.startswith("lib/src/") and rel.endswith(".cc")):
            continue
        text = (ROOT / rel).read_text()
        for site in site_fn(rel, text, code_mask(text)):
            by_kind[site[3]].append((rel, site))
    rng = random.Random(seed)
    for k in kinds:
        rng.shuffle(by_kind[k])
    checker = BuildChecker(check_build) if check_build else None
    entries, stillborn = [], 0
    cursor = {k: 0 for k in kinds}
    while len(entries) < count and any(cursor[k] < len(by_kind[k]) for k in cursor):
        for kind in kinds:
            if len(entries) >= count:
                break
            while cursor[kind] < len(by_kind[kind]):
                rel, (offset, length, repl, _, description, line) = by_kind[kind][cursor[kind]]
                cursor[kind] += 1
                text = (ROOT / rel).read_text()
                mutated = text[:offset] + repl + text[offset + length:]
                start, end = unique_context(text, offset, length)
                find = text[start:end]
                replace = text[start:offset] + repl + text[offset + length:end]
                if mutated == text or (rel, find, replace) in taken:
                    continue
                if checker and not checker.compiles(rel, mutated):
                    stillborn += 1
                    continue
                ident = f"r-{stem_of(rel)}-{line}-{kind}"
                n = 1
                while f"{ident}-{n}" in ids:
                    n += 1
                ident = f"{ident}-{n}"
                entry = {"id": ident, "file": rel, "find": find, "replace": replace,
                         "bug": f"{kind}: {description} (line {line})", "operator": kind,
                         "origin": "realistic"}
                mark_debug_only(entry, text)
                if debug_only and not entry.get("debug_only"):
                    sys.exit(f"generate.py: {ident} changes code a Release build runs")
                if (rel, find, replace) in marked:  # a reason given earlier stays
                    entry["expect"] = marked[(rel, find, replace)]["expect"]
                    entry["reason"] = marked[(rel, find, replace)]["reason"]
                ids.add(ident)
                taken.add((rel, find, replace))
                entries.append(entry)
                break
    return entries, stillborn, by_kind


def add_realistic_debug(args):
    """Appends --add-realistic-debug N door mutants (ids r-...-door-...), drawn (seed
    --seed, printed) evenly over DOOR_KINDS, each compiled first with --check-build and
    each Debug-only; earlier door entries are replaced, every other entry stays."""
    catalog = json.loads(Path(args.output).read_text())
    is_door = lambda e: e["id"].startswith("r-") and e.get("operator", "").startswith("door-")
    kept = [e for e in catalog["mutants"] if not is_door(e)]
    marked = {(e["file"], e["find"], e["replace"]): e for e in catalog["mutants"]
              if is_door(e) and e.get("expect")}
    entries, stillborn, by_kind = draw_realistic(
        DOOR_KINDS, door_sites, args.add_realistic_debug, f"{args.seed}-door", args.check_build,
        kept, marked, {e["id"] for e in kept}, debug_only=True)
    checker = args.check_build
    catalog["mutants"] = kept + entries
    # CI's Debug pass runs up to two of each kind (ci/sanitize.sh; all of them with
    # TRANSFORMS_SANITIZE_DOORS=all), its own seeded draw.
    sample_rng = random.Random(f"{args.seed}-door-ci-sample")
    ci_sample = sorted(i for k in DOOR_KINDS for i in sample_rng.sample(
        sorted(e["id"] for e in entries if e["operator"] == k),
        k=min(2, sum(1 for e in entries if e["operator"] == k))))
    catalog.setdefault("realistic", {})["debug"] = {
        "seed": args.seed, "count": len(entries), "ci_sample": ci_sample,
        "command": f"python3 mutants/generate.py --add-realistic-debug {args.add_realistic_debug} "
                   f"--seed {args.seed}" + (" --check-build <build>" if checker else "")}
    Path(args.output).write_text(json.dumps(catalog, indent=2) + "\n")
    counts = {k: sum(1 for e in entries if e["operator"] == k) for k in DOOR_KINDS}
    print(f"generate.py: seed {args.seed}: {len(entries)} Debug door mutants "
          f"({stillborn} did not compile); sites by kind: "
          + ", ".join(f"{k} {len(by_kind[k])}" for k in DOOR_KINDS)
          + "; drawn: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    for e in entries:
        print(f"  {e['id']}: {e['bug']}")
    return 0


def add_realistic(args):
    """Appends --add-realistic N realistic mutants (ids r-...) to the catalog, drawn
    (seed --seed, printed) evenly over the six kinds, each compiled first with
    --check-build; every existing entry (and the ci_sample) stays, and earlier
    realistic entries are replaced by the new draw."""
    catalog = json.loads(Path(args.output).read_text())
    door = lambda e: e.get("operator", "").startswith("door-")  # --add-realistic-debug's
    kept = [e for e in catalog["mutants"] if not e["id"].startswith("r-") or door(e)]
    marked = {(e["file"], e["find"], e["replace"]): e for e in catalog["mutants"]
              if e["id"].startswith("r-") and not door(e) and e.get("expect")}
    entries, stillborn, by_kind = draw_realistic(
        REALISTIC_KINDS, realistic_sites, args.add_realistic, args.seed, args.check_build,
        kept, marked, set(), debug_only=False)
    checker = args.check_build
    catalog["mutants"] = kept + entries
    debug = catalog.get("realistic", {}).get("debug")
    catalog["realistic"] = {"seed": args.seed, "count": len(entries),
                            "command": f"python3 mutants/generate.py --add-realistic "
                                       f"{args.add_realistic} --seed {args.seed}"
                                       + (" --check-build <build>" if checker else "")}
    if debug:
        catalog["realistic"]["debug"] = debug
    Path(args.output).write_text(json.dumps(catalog, indent=2) + "\n")
    counts = {k: sum(1 for e in entries if e["operator"] == k) for k in REALISTIC_KINDS}
    print(f"generate.py: seed {args.seed}: {len(entries)} realistic mutants "
          f"({stillborn} did not compile); sites by kind: "
          + ", ".join(f"{k} {len(by_kind[k])}" for k in REALISTIC_KINDS)
          + "; drawn: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    for e in entries:
        print(f"  {e['id']}: {e['bug']}")
    return 0


def unique_context(text, offset, length):
    """(start, end) of whole lines around [offset, offset+length) occurring once in text."""
    start = text.rfind("\n", 0, offset) + 1
    end = text.find("\n", offset + length)
    end = len(text) if end < 0 else end + 1
    while text.count(text[start:end]) > 1:
        if start > 0:
            start = text.rfind("\n", 0, start - 1) + 1
        if end < len(text) and text.count(text[start:end]) > 1:
            e = text.find("\n", end)
            end = len(text) if e < 0 else e + 1
    return start, end


class BuildChecker:
    """Compiles a mutated file with -fsyntax-only, with the flags the build uses."""

    def __init__(self, build_dir):
        self.build_dir = Path(build_dir).resolve()
        with open(self.build_dir / "compile_commands.json") as f:
            self.commands = json.load(f)
        self.by_file = {}
        for c in self.commands:
            self.by_file.setdefault(os.path.realpath(c["file"]), c)
        self.tmp = Path(tempfile.mkdtemp(prefix="transforms-generate-"))

    def _command(self, entry):
        args = entry.get("arguments") or shlex.split(entry["command"])
        out = []
        skip = False
        for a in args:
            if skip:
                skip = False
                continue
            if a in ("-o", "-MF", "-MT", "-MQ"):
                skip = True
                continue
            if a in ("-c", "-MD", "-MMD") or a == entry["file"] or a.startswith("-fdiagnostics"):
                continue
            out.append(a)
        return out

    def _includer(self, rel):
        """A compile-command entry whose source includes `rel` (a header), preferring lib/."""
        name = Path(rel).name
        public = rel.startswith("lib/include/")
        needle = ("transforms/" + rel.split("lib/include/transforms/")[1]) if public else name
        best = None
        for path, entry in sorted(self.by_file.items()):
            if not path.startswith(str(ROOT)):
                continue
            try:
                src = Path(path).read_text()
            except OSError:
                continue
            if f'"{needle}"' in src or f"<{needle}>" in src:
                rank = 0 if "/lib/src/" in path else 1 if "/lib/test/" in path else 2
                if best is None or rank < best[0]:
                    best = (rank, path, entry)
        return best

    def compiles(self, rel, mutated):
        work = Path(tempfile.mkdtemp(dir=self.tmp))
        if rel.endswith(".cc"):
            entry = self.by_file.get(str(ROOT / rel))
            if entry is None:
                return True  # not compiled in this build: nothing to check against
            copy = work / Path(rel).name
            copy.write_text(mutated)
            args = self._command(entry) + ["-iquote", str((ROOT / rel).parent), "-fsyntax-only",
                                           str(copy)]
        else:
            found = self._includer(rel)
            if found is None:
                found = None
                # A header no translation unit includes: compile it alone.
                entry = next(iter(self.by_file.values()))
                copy = work / "include_alone.cc"
            else:
                _, source, entry = found
                copy = None
            if rel.startswith("lib/include/"):
                header = work / "include" / rel[len("lib/include/"):]
                header.parent.mkdir(parents=True, exist_ok=True)
                header.write_text(mutated)
                extra = ["-I", str(work / "include")]
                if copy is not None:
                    copy.write_text(f'#include "{rel[len("lib/include/"):]}"\n')
                    source = str(copy)
            else:
                # A private header: the includer and the lib/src headers copied next to it.
                for h in (ROOT / "lib" / "src").iterdir():
                    if h.suffix in (".h", ".inc"):
                        (work / h.name).write_text(h.read_text())
                (work / Path(rel).name).write_text(mutated)
                if copy is None:
                    copy = work / Path(source).name
                    copy.write_text(Path(source).read_text())
                else:
                    copy.write_text(f'#include "{Path(rel).name}"\n')
                source = str(copy)
                extra = []
            args = self._command(entry)
            args = args[:1] + extra + args[1:] + ["-fsyntax-only", source]
        r = subprocess.run(args, cwd=entry["directory"], stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
        return r.returncode == 0


def debug_only_lines(rel, text):
    """Line numbers (1-based) of code that exists only with the Debug checks on:
    inside #ifndef NDEBUG, a TRANSFORMS_ASSERT_* line, or all of assert.cc."""
    lines = text.splitlines()
    if rel == "lib/src/assert.cc":
        return set(range(1, len(lines) + 1))
    result, stack = set(), []
    for number, line in enumerate(lines, 1):
        s = line.strip()
        if s.startswith("#if"):
            stack.append(s.startswith("#ifndef NDEBUG") or s == "#if !defined(NDEBUG)")
        elif s.startswith("#else") and stack:
            stack[-1] = False
        elif s.startswith("#endif") and stack:
            stack.pop()
        if any(stack) or "TRANSFORMS_ASSERT_UNIT" in line:
            result.add(number)
    return result


def mark_debug_only(entry, text):
    """Sets entry["debug_only"] if every line its replacement changes is Debug-only."""
    start = text.index(entry["find"])
    first = text.count("\n", 0, start) + 1
    find, replace = entry["find"].splitlines(), entry["replace"].splitlines()
    changed = {first + i for i, line in enumerate(find) if i >= len(replace) or replace[i] != line}
    if changed and changed <= debug_only_lines(entry["file"], text):
        entry["debug_only"] = True
    else:
        entry.pop("debug_only", None)


def draw_sample(entries, args):
    """The CI sample: its own seeded draw (so it can be redrawn alone, --resample).
    Public-header mutants recompile the suites that include the header; all but
    those of detail/ reach every suite through transforms.h, so the sample's
    header mutants come from detail/ when there are any there."""
    rng = random.Random(f"{args.seed}-ci-sample")
    sources = sorted(e["id"] for e in entries if not e["file"].startswith("lib/include/"))
    headers = sorted(e["id"] for e in entries if e["file"].startswith("lib/include/"))
    narrow = [i for i in headers
              if next(e for e in entries if e["id"] == i)["file"].startswith(
                  "lib/include/transforms/detail/")]
    pool = narrow or headers
    return sorted(rng.sample(sources, k=min(args.sample, len(sources))) +
                  rng.sample(pool, k=min(args.sample_headers, len(pool))))


def replace_stale(args):
    """Replaces each stale entry (its find no longer occurs exactly once) by a
    draw in the same file, of the same operator when the file still has one:
    sites in an order seeded by --seed and the entry's id, the first that is
    new to the catalog (and compiles, with --check-build). Every other entry,
    and the ci_sample, stay as they are, so their measured results stay valid;
    a full regeneration redraws every file after the first whose sites
    changed (one random stream)."""
    catalog = json.loads(Path(args.output).read_text())
    taken = {(e["file"], e["find"], e["replace"]) for e in catalog["mutants"]}
    ids = {e["id"] for e in catalog["mutants"]}
    checker = BuildChecker(args.check_build) if args.check_build else None
    replaced = []
    for i, old in enumerate(catalog["mutants"]):
        rel = old["file"]
        text = (ROOT / rel).read_text()
        if text.count(old["find"]) == 1:
            continue
        if old["id"] in catalog["ci_sample"]:
            sys.exit(f"generate.py: stale entry {old['id']} is in the ci_sample: --resample too")
        candidates = sites(rel, text, code_mask(text))
        order = list(range(len(candidates)))
        random.Random(f"{args.seed}:{old['id']}").shuffle(order)
        order.sort(key=lambda k: candidates[k][3] != old.get("operator"))  # stable: same kind first
        for index in order:
            offset, length, repl, kind, description, line = candidates[index]
            mutated = text[:offset] + repl + text[offset + length:]
            if mutated == text:
                continue
            start, end = unique_context(text, offset, length)
            find = text[start:end]
            replace = text[start:offset] + repl + text[offset + length:end]
            if (rel, find, replace) in taken:
                continue
            if checker and not checker.compiles(rel, mutated):
                continue
            ident = f"g-{stem_of(rel)}-{line}-{kind}"
            k = 1
            while f"{ident}-{k}" in ids:
                k += 1
            ident = f"{ident}-{k}"
            entry = {"id": ident, "file": rel, "find": find, "replace": replace,
                     "bug": f"{kind}: {description} (line {line})", "operator": kind}
            mark_debug_only(entry, text)
            catalog["mutants"][i] = entry
            ids.add(ident)
            taken.add((rel, find, replace))
            replaced.append(f"{old['id']} -> {ident}")
            break
        else:
            sys.exit(f"generate.py: no new site in {rel} to replace stale entry {old['id']}")
    Path(args.output).write_text(json.dumps(catalog, indent=2) + "\n")
    print(f"generate.py: seed {args.seed}: {len(replaced)} stale entries replaced"
          + "".join(f"\n  {r}" for r in replaced))
    return 0


def stem_of(rel):
    return re.sub(r"[^a-z0-9]+", "-", Path(rel).name.lower()).strip("-")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=17)
    parser.add_argument("--count", type=int, default=160,
                        help="mutants of lib/src (sources and private headers)")
    parser.add_argument("--header-count", type=int, default=13,
                        help="mutants of the public headers (each recompiles the suites that "
                             "include it: ~30 source mutants' worth, see mutants/README.md)")
    parser.add_argument("--sample", type=int, default=40,
                        help="lib/src mutants in the CI sample (the catalog's ci_sample)")
    parser.add_argument("--sample-headers", type=int, default=1,
                        help="public-header mutants in the CI sample")
    parser.add_argument("--check-build", help="a configured build dir: drop mutants that do not compile")
    parser.add_argument("--output", default=str(DEFAULT_OUT))
    parser.add_argument("--resample", action="store_true",
                        help="only redraw the existing catalog's ci_sample")
    parser.add_argument("--add-realistic", type=int, metavar="N",
                        help="only append N realistic mutants (ids r-...: canonical form dropped, "
                             "threshold x0.5 / x2, validation removed or narrowed, message "
                             "arguments swapped, one-component guard, convention flipped), "
                             "replacing earlier ones; every other entry stays")
    parser.add_argument("--add-realistic-debug", type=int, metavar="N",
                        help="only append N realistic mutants of the Debug doors (ids r-...-door-...: "
                             "a door dropped, its argument, name, tolerance or message changed, an "
                             "array's door reading one element), replacing earlier ones")
    parser.add_argument("--replace-stale", action="store_true",
                        help="only replace the entries whose text an edit of lib/ removed, each "
                             "by a new draw in the same file (the others, and their results, stay)")
    args = parser.parse_args()
    if args.replace_stale:
        return replace_stale(args)
    if args.add_realistic:
        return add_realistic(args)
    if args.add_realistic_debug:
        return add_realistic_debug(args)
    if args.resample:
        catalog = json.loads(Path(args.output).read_text())
        for entry in catalog["mutants"]:
            text = (ROOT / entry["file"]).read_text()
            if text.count(entry["find"]) == 1:
                mark_debug_only(entry, text)
        catalog["ci_sample"] = draw_sample(catalog["mutants"], args)
        note = catalog["note"]
        catalog["note"] = re.sub(r"--sample \d+ --sample-headers \d+",
                                 f"--sample {args.sample} --sample-headers {args.sample_headers}", note)
        Path(args.output).write_text(json.dumps(catalog, indent=2) + "\n")
        print(f"generate.py: seed {args.seed}: ci_sample redrawn, {len(catalog['ci_sample'])} ids")
        return 0
    print(f"generate.py: seed {args.seed}, count {args.count} + {args.header_count} public-header, "
          f"CI sample {args.sample} + {args.sample_headers}", flush=True)

    previous = {}
    if Path(args.output).exists():
        for e in json.loads(Path(args.output).read_text()).get("mutants", []):
            previous[(e["file"], e["find"], e["replace"])] = e

    per_file = {}
    texts = {}
    for rel in lib_files():
        text = (ROOT / rel).read_text()
        texts[rel] = text
        per_file[rel] = sites(rel, text, code_mask(text))
    total_sites = sum(len(s) for s in per_file.values())
    rng = random.Random(args.seed)
    files = [f for f in per_file if per_file[f]]
    quota = {}
    for group, count in ((lambda f: not f.startswith("lib/include/"), args.count),
                         (lambda f: f.startswith("lib/include/"), args.header_count)):
        members = [f for f in files if group(f)]
        # Every file its share: at least one (while the count lasts: the least
        # mutable files first, the big ones get more below), the rest in
        # proportion to its sites.
        members.sort(key=lambda f: (len(per_file[f]), f))
        for f in members:
            quota[f] = 1 if len([g for g in members if quota.get(g)]) < count else 0
        remaining = count - sum(quota[f] for f in members)
        group_sites = sum(len(per_file[f]) for f in members)
        for f in members:
            quota[f] += int(remaining * len(per_file[f]) / group_sites)
        leftover = count - sum(quota[f] for f in members)
        for f in rng.sample(members, k=min(max(leftover, 0), len(members))):
            quota[f] += 1

    checker = BuildChecker(args.check_build) if args.check_build else None
    entries, stillborn = [], 0
    for rel in files:
        order = list(range(len(per_file[rel])))
        rng.shuffle(order)
        taken = 0
        text = texts[rel]
        used_ids = set()
        for index in order:
            if taken >= quota[rel]:
                break
            offset, length, repl, kind, description, line = per_file[rel][index]
            mutated = text[:offset] + repl + text[offset + length:]
            if mutated == text:
                continue
            if checker and not checker.compiles(rel, mutated):
                stillborn += 1
                continue
            start, end = unique_context(text, offset, length)
            find = text[start:end]
            replace = text[start:offset] + repl + text[offset + length:end]
            ident = f"g-{stem_of(rel)}-{line}-{kind}"
            k = 1
            while f"{ident}-{k}" in used_ids:
                k += 1
            ident = f"{ident}-{k}"
            used_ids.add(ident)
            entry = {"id": ident, "file": rel, "find": find, "replace": replace,
                     "bug": f"{kind}: {description} (line {line})", "operator": kind}
            mark_debug_only(entry, text)
            old = previous.get((rel, find, replace))
            if old and old.get("expect") in ("equivalent", "survives"):
                entry["expect"] = old["expect"]
                entry["reason"] = old["reason"]
            if old and old.get("needs_sanitizer"):
                entry["needs_sanitizer"] = True
                entry["reason"] = old["reason"]
            if old and old.get("must_fail"):
                entry["must_fail"] = old["must_fail"]
            entries.append(entry)
            taken += 1
    ci_sample = draw_sample(entries, args)
    # The realistic entries (--add-realistic) are not redrawn here: kept while their
    # text is still there (else run --add-realistic again).
    realistic = [e for e in previous.values() if e["id"].startswith("r-")
                 and texts.get(e["file"], "").count(e["find"]) == 1]
    old_catalog = json.loads(Path(args.output).read_text()) if Path(args.output).exists() else {}
    catalog = {
        "schema": "transforms.mutant_catalog/1",
        "set": "generated",
        "note": (f"Generated by `python3 mutants/generate.py --seed {args.seed} --count {args.count} "
                 f"--header-count {args.header_count} --sample {args.sample} "
                 f"--sample-headers {args.sample_headers}"
                 f"{' --check-build <build>' if checker else ''}` from {total_sites} sites in "
                 f"{len(files)} files of lib/ (do not edit by hand except expect/reason/must_fail: "
                 "they are kept on regeneration). No signatures: the driver reports killed / survived and "
                 "which labels and suites killed each (mutants/README.md)."),
        "seed": args.seed,
        "ci_sample": ci_sample,
        "mutants": entries + realistic,
    }
    if realistic and "realistic" in old_catalog:
        catalog["realistic"] = old_catalog["realistic"]
    Path(args.output).write_text(json.dumps(catalog, indent=2) + "\n")
    kinds = {}
    for e in entries:
        kinds[e["operator"]] = kinds.get(e["operator"], 0) + 1
    print(f"generate.py: {len(entries)} mutants from {total_sites} sites in {len(files)} files "
          f"({stillborn} drawn ones did not compile and were skipped); by operator: "
          + ", ".join(f"{k} {v}" for k, v in sorted(kinds.items())) + f"; written {args.output}")


if __name__ == "__main__":
    sys.exit(main())
