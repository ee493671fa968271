#!/usr/bin/env python3
"""Usage: make-layers.py SPAPLAN VEHICLES TASKS SEED OUT.json

Layered UxAS-style missions: (t1||...||t4) . (t5||...||t8) . ... from a
seeded `spaplan generate --family parallel` instance, --dot assignment, minmax."""
import json, subprocess, sys
spaplan, V, T, seed, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
text = subprocess.check_output([spaplan, "generate", "--family", "parallel", "--vehicles", str(V),
                                "--tasks", str(T), "--seed", str(seed)])
d = json.loads(text)
ids = [t["id"] for t in d["tasks"]]
layers = [ids[i:i + 4] for i in range(0, len(ids), 4)]
d["spec"] = " . ".join("(" + " || ".join(l) + ")" if len(l) > 1 else l[0] for l in layers)
d["objective"] = "minmax"
d["dot"] = "assignment"
d["name"] = f"layers-v{V}-t{T}-s{seed}"
json.dump(d, open(out, "w"), indent=1)
