#!/usr/bin/env python3
"""Helper of scripts/lns-ab.sh (see there): a CSV row from a `spaplan solve
--json` plan, and the comparison of two runs' CSVs."""
import csv
import json
import sys

# Best known minmax costs of the 16 instances of issue 14 (instance seed 5),
# docs/results.md, "Good plans fast" (session 8 of 2026-12-21: chain 4 x 24
# moved from 1197.0 to 1177.6; session 10, from 10-minute runs: chain 4 x 60
# 4549.2 and sync 8 x 24 876.7, both proved optimal, sync 8 x 60 2327.3).
BEST_KNOWN = {
    "parallel-v4-t24-s5": 847.9, "parallel-v4-t60-s5": 1829.4, "parallel-v8-t24-s5": 528.5,
    "parallel-v8-t60-s5": 870.8, "chain-v4-t24-s5": 1177.6, "chain-v4-t60-s5": 4549.2,
    "chain-v8-t24-s5": 509.8, "chain-v8-t60-s5": 3136.9, "sync-v4-t24-s5": 2209.8,
    "sync-v4-t60-s5": 4388.5, "sync-v8-t24-s5": 876.7, "sync-v8-t60-s5": 2327.3,
    "mixed-v4-t24-s5": 1493.5, "mixed-v4-t60-s5": 2859.8, "mixed-v8-t24-s5": 770.4,
    "mixed-v8-t60-s5": 824.7,
}


def row(plan_file, name, family, v, t, s):
    try:
        d = json.load(open(plan_file))
    except (OSError, ValueError):
        print(f"{name},{family},{v},{t},{s},,lns,error,,,,,,no plan")
        return
    st = d.get("stats", {})
    cost = d.get("cost")
    lb = d.get("lower_bound")
    gap = (cost - lb) / cost if cost and lb is not None else ""
    objectives = ""  # (not in the plan JSON; bench's column kept for the layout)
    print(f"{name},{family},{v},{t},{s},{objectives},lns,{d.get('status')},{cost if cost is not None else ''},"
          f"{lb if lb is not None else ''},{gap},{st.get('seconds_to_best', '')},{st.get('iterations', '')},"
          f"restarts {st.get('restarts', '')}")  # seconds: to the best plan; nodes: rounds


def load(path):
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if r.get("cost"):
                out[r["instance"]] = float(r["cost"])
    return out


def compare(paths):
    runs = [load(p) for p in paths]
    tags = [chr(ord("A") + i) for i in range(len(paths))]
    names = sorted(set().union(*runs), key=lambda n: (n.rsplit("-s", 1)[1], n))
    print("| instance | best known | " + " | ".join(tags) + " | " + " | ".join(f"{t} over best of all" for t in tags)
          + " | " + " | ".join(f"{t} over best known" for t in tags) + " |")
    print("|---|---:|" + "---:|" * (3 * len(tags)))
    excess = [[] for _ in tags]
    over_all = [[] for _ in tags]
    alone = [0] * len(tags)  # instances where this run alone is the cheapest
    for n in names:
        cs = [r.get(n) for r in runs]
        have = [c for c in cs if c is not None]
        ref_all = min(have)
        ref = min(BEST_KNOWN.get(n, ref_all), ref_all)
        tol = 1e-6 * max(1.0, ref)
        cheapest = [i for i, c in enumerate(cs) if c is not None and c <= ref_all + tol]
        if len(cheapest) == 1:
            alone[cheapest[0]] += 1
        col_all, col_known = [], []
        for i, c in enumerate(cs):
            if c is None:
                col_all.append("-")
                col_known.append("-")
                continue
            over_all[i].append(100 * (c / ref_all - 1))
            excess[i].append(100 * (c / ref - 1))
            col_all.append(f"{over_all[i][-1]:.1f}%")
            col_known.append(f"{excess[i][-1]:.1f}%")
        known = f"{BEST_KNOWN[n]:.1f}" if n in BEST_KNOWN else "-"
        print(f"| {n} | {known} | " + " | ".join(f"{c:.1f}" if c is not None else "-" for c in cs) + " | "
              + " | ".join(col_all) + " | " + " | ".join(col_known) + " |")
    print()
    print("reference: the best known plan (seed 5, docs/results.md) or the best of these runs, whichever is cheaper")
    for i, (tag, path) in enumerate(zip(tags, paths)):
        xs = excess[i]
        if not xs:
            continue
        print(f"{tag} ({path}): {len(xs)} instances, within 2%: {sum(x <= 2 + 1e-9 for x in xs)}, "
              f"within 1%: {sum(x <= 1 + 1e-9 for x in xs)}, mean excess {sum(xs) / len(xs):.2f}%, max {max(xs):.1f}%, "
              f"mean over the best of these runs {sum(over_all[i]) / len(xs):.2f}%, alone cheapest on {alone[i]}")


if __name__ == "__main__":
    if sys.argv[1] == "row":
        row(*sys.argv[2:8])
    elif sys.argv[1] == "compare":
        compare(sys.argv[2:])
    else:
        sys.exit("usage: lns_ab.py row PLAN NAME FAMILY V T S | compare A.csv B.csv [C.csv ...]")
