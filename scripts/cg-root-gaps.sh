#!/bin/sh
# docs/results.md, "Column-generation bound": root gaps. bnb's root bound and the CG bound (bnb --cg-bound true, node limit 1, CG gets a quarter of 40 s),
# best known plan: exact with a 10 s limit. Run from the repository root:
#   scripts/cg-root-gaps.sh build/app/spaplan OUTDIR
# One line per instance and objective: family V n objective root cg cg_seconds cg_status cg_rounds cost lower_bound status proved_by
S=$1; D=$2
for spec in "parallel 2 26" "parallel 3 22" "parallel 4 18" "chain 3 24" "chain 3 30" "mixed 3 18" "mixed 4 24" "sync 3 18" "sync 4 24" "layers 4 20"; do
  set -- $spec; fam=$1; V=$2; T=$3
  f=$D/$fam-v$V-t$T.json
  if [ $fam = layers ]; then python3 scripts/make-layers.py $S $V $T 1 $f; else $S generate --family $fam --vehicles $V --tasks $T --seed 1 -o $f; fi
  for obj in minmax cumulative; do
    r=$(nice -n 10 $S solve $f --method bnb --objective $obj --node-limit 1 --cg-bound true --time-limit 40 --json 2>/dev/null | python3 -c "
import json,sys; d=json.load(sys.stdin); s=d['stats']; print(s['root_bound'], s.get('cg_bound'), round(s.get('cg_seconds',0),2), s.get('cg_status'), s.get('cg_iterations'))")
    b=$(nice -n 10 $S solve $f --method exact --objective $obj --time-limit 10 --json 2>/dev/null | python3 -c "
import json,sys; d=json.load(sys.stdin); print(d['cost'], d.get('lower_bound'), d['status'], d['stats'].get('proved_by'))")
    echo "$fam $V $T $obj $r $b"
  done
done
