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
    parser.add_argument("--replace-stale", action="store_true",
                        help="only replace the entries whose text an edit of lib/ removed, each "
                             "by a new draw in the same file (the others, and their results, stay)")
    args = parser.parse_args()
    if args.replace_stale:
        return replace_stale(args)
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
        "mutants": entries,
    }
    Path(args.output).write_text(json.dumps(catalog, indent=2) + "\n")
    kinds = {}
    for e in entries:
        kinds[e["operator"]] = kinds.get(e["operator"], 0) + 1
    print(f"generate.py: {len(entries)} mutants from {total_sites} sites in {len(files)} files "
          f"({stillborn} drawn ones did not compile and were skipped); by operator: "
          + ", ".join(f"{k} {v}" for k, v in sorted(kinds.items())) + f"; written {args.output}")


if __name__ == "__main__":
    sys.exit(main())
