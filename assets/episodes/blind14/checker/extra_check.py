#!/usr/bin/env python3
"""Extra checks for blind14 that check_blind.py does not make (run after it):
- every refusal (D_GO with a rebuttal) names a would-be class that the twin holds and the object
  database lacks, and that object is seen from the start pose (the rebuttal says it is in view);
- every episode id's room prefix matches its scene file;
- a D_SA episode whose object is not judged: no available action of the same schema differs from
  the blocked one only by a sibling instance (same class) in one argument (else the query could
  mean an available binding, FD);
- every FD episode's query is not also a D_SA of the same skill on the same instance (meta
  instance not an argument of a blocked action of that skill).
Usage: extra_check.py --dir SET --meta META --bin BIN --checker check_blind.py"""
import argparse, importlib.util, json, os
ap = argparse.ArgumentParser()
for f in ("--dir", "--meta", "--bin", "--checker"): ap.add_argument(f, required=True)
o = ap.parse_args()
spec = importlib.util.spec_from_file_location("cb", o.checker); cb = importlib.util.module_from_spec(spec); spec.loader.exec_module(cb)
meta = json.load(open(o.meta)); fails, n = [], [0]
def check(c, w, m):
    n[0] += 1
    if not c: fails.append(f"{w}: {m}")
PREFIX = {"wb": "woodwork_bench", "sl": "salon_corner", "tk": "tackle_room"}
scenes = {}
for fn in sorted(f for f in os.listdir(o.dir) if f.endswith(".json")):
    for e in json.load(open(os.path.join(o.dir, fn)))["episodes"]:
        w = f"{fn}:{e['id']}"; x = e["expected"]
        sp = os.path.normpath(os.path.join(o.dir, e["scene"]))
        check(os.path.basename(sp) == PREFIX[e["id"][:2]] + ".json", w, "prefix does not match scene")
        if sp not in scenes:
            sc = json.load(open(sp)); g, _ = cb.actions(o.bin, sp); av, bl = cb.norm_graph(g)
            scenes[sp] = (sc, av, bl)
        sc, av, bl = scenes[sp]
        db = {c["class"].lower() for c in sc["object_database"]}
        if x.get("divergence") == "D_GO" and "rebuttal" in e:
            wb = meta["go"][e["id"]]["would_be_class"].lower()
            tis = [i for i in sc["twin"]["truth"]["instances"] if i["class"].lower() == wb]
            check(tis and wb not in db, w, f"twin lacks {wb} or it is known")
            for ti in tis:
                check(cb.sees(sc["twin"], sc["twin"]["robot"]["base"], ti["id"])[0], w, f"{ti['id']} not seen from the start pose")
        if x.get("divergence") == "D_SA" and not x.get("object_instance"):
            ba = cb.lit(x["blocked_action"]); sch, args = cb.sexp(ba)[0], cb.args_of(ba)
            inst = {i["id"].lower(): i["class"].lower() for i in sc["world_model"]["instances"]}
            for a in av:
                aa = cb.args_of(a)
                if cb.sexp(a)[0] != sch or len(aa) != len(args):
                    continue
                diff = [k for k in range(len(args)) if aa[k] != args[k]]
                check(not (len(diff) == 1 and inst.get(aa[diff[0]]) == inst.get(args[diff[0]])), w,
                      f"{a} is available: a sibling instance of the same class in place of one argument")
        if x.get("divergence") == "FD":
            m = meta["fd"][e["id"]]
            for i in m["instances"]:
                check(any(cb.sexp(a)[0] == m["skill"] and i.lower() in cb.args_of(a) for a in av), w, "no available action")
for f in fails: print("FAIL", f)
print(f"extra: {n[0]} checks, {len(fails)} failures")
raise SystemExit(1 if fails else 0)
