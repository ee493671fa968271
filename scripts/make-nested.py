#!/usr/bin/env python3
"""Usage: make-nested.py SPAPLAN VEHICLES TASKS SEED OUT.json

Random nested UxAS-style missions: a seeded random binary tree of `||`, `.`
and `+` over the point tasks of a seeded `spaplan generate --family
parallel` instance (each task once), --dot assignment, minmax; what the UxAS
harness (../shared/uxas-harness) can say too."""
import json, random, subprocess, sys
spaplan, V, T, seed, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
text = subprocess.check_output([spaplan, "generate", "--family", "parallel", "--vehicles", str(V),
                                "--tasks", str(T), "--seed", str(seed)])
d = json.loads(text)
ids = [t["id"] for t in d["tasks"]]
rng = random.Random(seed)
ops = [" || ", " || ", " . ", " + "]


def build(lo, hi):
    if hi - lo == 1:
        return ids[lo]
    mid = rng.randint(lo + 1, hi - 1)
    return "(" + build(lo, mid) + rng.choice(ops) + build(mid, hi) + ")"


d["spec"] = build(0, len(ids))
d["objective"] = "minmax"
d["dot"] = "assignment"
d["name"] = f"nested-v{V}-t{T}-s{seed}"
json.dump(d, open(out, "w"), indent=1)
