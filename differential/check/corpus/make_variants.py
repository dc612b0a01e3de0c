#!/usr/bin/env python3
"""Writes variants.json, the corpus's list: every single convention value,
pairs of them, and every catalog bug, each on both bases.

    python3 differential/check/corpus/make_variants.py   # rewrites variants.json next to it

A variant is {"id", "base", "group", "variant", "expect", "also"}: "variant" is
the TC_CORPUS_VARIANT string the base computes (variant.h), "expect" the tokens
transforms_check should name (CONVENTIONS.md's `axis=value`, or
`catalog:<id>`), "also" the tokens it may name besides without penalty.
"""
import itertools
import json
import pathlib
import re
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
BASES = ["plain", "eigen"]

# The 23 orders other than the ABI's wxyz: a quaternion stored in any of them,
# read (quat_input_order) or written (quat_output_order) so.
ORDERS = ["".join(p) for p in itertools.permutations("wxyz") if "".join(p) != "wxyz"]

# The values of the other axes that differ from the ABI's (CONVENTIONS.md).
AXIS_VALUES = [
    "product=ba", "product=a*b", "product=ab*",
    "rotation=passive",
    "matrix_layout=column-major",
    "frame_compose=ba",
    "frame_point=inverse",
    "angular_velocity=world",
    "precision=single", "precision=worse",
]

# A convention value that computes, on some function, exactly what a catalog
# bug computes there: naming that bug besides the axis is no mistake.
ALSO = {
    "frame_compose=ba": ["catalog:compose-order"],
    "angular_velocity=world": ["catalog:sub-quat-world-frame"],
    "matrix_layout=column-major": ["catalog:matrix-transposed"],
    "rotation=passive": ["catalog:matrix-transposed", "catalog:inverse-point-no-conjugate"],
    "frame_point=inverse": ["catalog:point-vs-frame"],
}
ORDER_ALSO = ["catalog:quat-convention"]  # the catalog's name for a component-order mix-up

# A catalog bug that IS a convention value, everywhere it applies.
BUG_IS_CONVENTION = {"compose-order": ["frame_compose=ba"]}
# A catalog bug that is a convention value on the functions it reaches only:
# naming that value besides the bug is a fair description, not a mistake
# (quat-convention reads [w,x,y,z] as [x,y,z,w] where vectors are rotated:
# in[0] is read as z there).
BUG_ALSO = {"quat-convention": ["quat_input_order=zwxy"]}


def axis_of(token):
    return token.split("=", 1)[0]


def also_of(tokens):
    also = []
    for t in tokens:
        extra = ORDER_ALSO if axis_of(t).startswith("quat_") else ALSO.get(t, [])
        also += [a for a in extra if a not in also]
    return also


def catalog_bugs():
    """The ids of mutation.json's entries with a check_signature, checked
    against the bugs the bases implement (variant.h's kBugIds)."""
    catalog = json.loads((ROOT / "mutants/catalog/mutation.json").read_text())
    ids = [m["id"] for m in catalog["mutants"] if "check_signature" in m]
    text = (HERE / "variant.h").read_text()
    block = text[text.index("kBugIds"):text.index("};", text.index("kBugIds"))]
    implemented = re.findall(r'"([a-z0-9-]+)"', block)
    if sorted(ids) != sorted(implemented):
        sys.exit(f"make_variants.py: the catalog's bugs {sorted(set(ids) ^ set(implemented))} "
                 "are in one of mutation.json and variant.h's kBugIds only")
    return ids


def variants():
    single = [f"quat_input_order={o}" for o in ORDERS] + \
             [f"quat_output_order={o}" for o in ORDERS] + AXIS_VALUES
    # Pairs: a quaternion stored in another order consistently (read and
    # written so: the self-consistent library), and every two values of
    # different axes among AXIS_VALUES and the xyzw order on either side.
    pairs = [[f"quat_input_order={o}", f"quat_output_order={o}"] for o in ORDERS]
    crossing = AXIS_VALUES + ["quat_input_order=xyzw", "quat_output_order=xyzw"]
    for a, b in itertools.combinations(crossing, 2):
        if axis_of(a) != axis_of(b) and sorted([a, b]) != sorted(pairs[ORDERS.index("xyzw")]):
            pairs.append([a, b])
    rows = []
    for base in BASES:
        for tokens in [[t] for t in single]:
            rows.append(row(base, "single", tokens, tokens, also_of(tokens)))
        for tokens in pairs:
            rows.append(row(base, "pair", tokens, tokens, also_of(tokens)))
        for bug in catalog_bugs():
            if bug in BUG_IS_CONVENTION:
                expect = BUG_IS_CONVENTION[bug]
                rows.append(row(base, "bug", [f"bug={bug}"], expect, [f"catalog:{bug}"] + also_of(expect)))
            else:
                rows.append(row(base, "bug", [f"bug={bug}"], [f"catalog:{bug}"], BUG_ALSO.get(bug, [])))
    return rows


def row(base, group, tokens, expect, also):
    variant = ",".join(tokens)
    return {"id": f"{base}:{variant}", "base": base, "group": group, "variant": variant,
            "expect": list(expect), "also": [a for a in dict.fromkeys(also) if a not in expect]}


def main():
    rows = variants()
    ids = [r["id"] for r in rows]
    assert len(ids) == len(set(ids)), "duplicate variant ids"
    document = {
        "schema": "transforms.check_corpus/1",
        "note": "Generated by make_variants.py (do not edit): the corpus that grades "
                "transforms_check's diagnosis (README.md).",
        "variants": rows,
    }
    out = HERE / "variants.json"
    # One variant a line: a diff of the list reads as the variants it changed.
    head = json.dumps({k: v for k, v in document.items() if k != "variants"}, indent=1)[:-2]
    lines = ",\n".join("  " + json.dumps(r) for r in rows)
    out.write_text(f'{head},\n "variants": [\n{lines}\n ]\n}}\n')
    counts = {}
    for r in rows:
        counts[r["group"]] = counts.get(r["group"], 0) + 1
    print(f"{out}: {len(rows)} variants ({', '.join(f'{g} {n}' for g, n in counts.items())})")


if __name__ == "__main__":
    main()
