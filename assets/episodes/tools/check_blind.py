#!/usr/bin/env python3
"""Checker for a blind episode set of `reconcile eval` (format `reconcile-episodes/1`).

Generic: it knows nothing about any particular room. Everything it needs comes from the set
itself (the unit files and their scenes), from `reconcile actions --scene FILE --format json`
of the binary given by --bin (the action graph only, never the matcher), from the contract
(for the camera rule's self-test) and from a meta.json holding the facts that the episode files
cannot say (which skill an FD episode means, and so on).

Run:
    python3 check.py --dir SET_DIR --bin PATH/TO/reconcile --meta META.json \
                     --contract docs/CONTRACT.md [--listing ga_listing.txt] [--min-poses 10]

It prints every failure and a last line `N checks, M failures`; the exit code is 1 when there is
a failure. Nothing is written into SET_DIR (modified scene copies go to a temporary folder, with
the domain inlined).

What it checks
- Self-tests: the camera rule of contract section 1.3, re-implemented here, reproduces the
  contract's own example (the example scene and the sentence naming what the camera sees are
  both read from the contract); the at-most-one pair test finds the pairs of a small built-in
  domain (a grasp that empties the hand; a mutual negative precondition) and leaves an
  unrelated predicate alone.
- Each scene: loads with the binary, no `omitted`; a second grounder (here, for domains of
  conjunctions of literals) lists the same available and blocked actions with the same unmet
  preconditions; every predicate in a precondition is changed by some action; the twin's truth
  (its instances of known classes and its state) loads as a world model; every world-model
  instance is in the twin with the same class; the scene has an obstacle, a twin object of an
  unknown class, a known class the twin lacks, >= 3 dictionary-only names, a class with several
  instances, a type hierarchy >= 3 levels deep, nullary/unary/binary predicates, negative
  preconditions and 20..26 skills.
- Each unit file: the shape of shared/src/eval/episode.rs field by field (unknown fields refused
  at every level, required fields present, strings non-empty, enum values among the serde
  names), the unit is the file name, each episode's divergence fits its unit, ids unique over
  the folder, tags present, a rebuttal iff a recovery, the scene path resolves.
- Each episode: named classes in the object database, named instances in the world model and of
  that class; D_SA: the blocked action is blocked with exactly those unmet preconditions, its
  instance (if judged) is an argument, no action of that schema on it is available; FD: every
  meta instance is an argument of an available action of the meta skill, which the domain has;
  D_SO: known class, no instance; D_GO: meta's would-be class not in the database; D_GA: the
  class has instances and no schema grounded on them names a meta fragment (as a part of its name,
  or at a part's start or end: see `names_verb`; the schemas are
  written to --listing to be read by hand); clarification: class candidates are >= 2 classes
  with instances, action candidates are exactly the available actions on one instance.
- Recoveries: state overwrites applied to a copy (added literals false before, deleted true,
  each answers an unmet precondition, the twin agrees, every action changing that predicate
  has a single effect, no at-most-one pair with another predicate, now_available available
  after and not before, the blocked action available after iff every unmet precondition was
  rebutted, else blocked by exactly the rest and no now_available); verified movements (twin
  only, unseen from the start pose, in range and view of it with the line of sight blocked by the
  meta obstacle alone, seen from >= --min-poses poses within 2.5 m with and without a turn, the
  twin's state silent about it, now_available available once it is added); direct adds (the
  class is known and absent from the world model; meta kind `inside`: a twin instance lies inside
  another truth box and no pose within 4 m at 12 headings sees it; kind `absent`: the twin holds
  no instance of the class); refusals (`none`/`unchanged`) only for D_GO and D_GA.

meta.json schema (ids are episode ids):
    {"fd": {ID: {"skill": SCHEMA, "instances": [INSTANCE, ...]}},      # every FD episode
     "go": {ID: {"would_be_class": NAME}},                             # every D_GO episode
     "ga": {ID: {"instance": INSTANCE|null, "fragments": [VERB, ...]}}, # every D_GA episode;
                                                                        # null: all of the class
     "movement": {ID: {"instance": TWIN_ID, "obstacle": OBSTACLE_NAME}},# every verified movement
     "direct_add": {ID: {"class": CLASS, "kind": "inside"|"absent"}}}  # every direct add
"""
import argparse, json, math, os, re, subprocess, sys, tempfile

FAILS, COUNT = [], [0]
def check(cond, where, msg):
    COUNT[0] += 1
    if not cond:
        FAILS.append(f"{where}: {msg}")
    return cond

# ------------------------------------------------------------------ PDDL reading
def sexp(text):
    text = re.sub(r";[^\n]*", "", text).lower()
    toks = re.findall(r"\(|\)|[^\s()]+", text)
    stack, cur = [], []
    for t in toks:
        if t == "(":
            stack.append(cur); cur = []
        elif t == ")":
            done = cur; cur = stack.pop(); cur.append(done)
        else:
            cur.append(t)
    return cur[0]

def typed_list(items):
    out, pend, i = [], [], 0
    while i < len(items):
        if items[i] == "-":
            t = items[i + 1]; out += [(n, t) for n in pend]; pend = []; i += 2
        else:
            pend.append(items[i]); i += 1
    return out + [(n, "object") for n in pend]

def literals(f):
    """A conjunction of literals -> [(positive, pred, args)], or None for other forms."""
    if not f:
        return []
    if f[0] == "and":
        out = []
        for g in f[1:]:
            l = literals(g)
            if l is None:
                return None
            out += l
        return out
    if f[0] == "not":
        g = f[1]
        if not isinstance(g, list) or g[0] in ("and", "or", "not", "forall", "exists", "when", "imply", "="):
            return None
        return [(False, g[0], tuple(g[1:]))]
    if f[0] in ("or", "forall", "exists", "when", "imply", "="):
        return None
    return [(True, f[0], tuple(f[1:]))]

class Domain:
    def __init__(self, text):
        d = sexp(text)
        self.name = d[1][1]
        self.parent, self.preds, self.actions, self.simple = {}, {}, {}, True
        for part in d[2:]:
            if part[0] == ":types":
                for n, t in typed_list(part[1:]):
                    self.parent[n] = t
            elif part[0] == ":predicates":
                for p in part[1:]:
                    self.preds[p[0]] = [t for _, t in typed_list(p[1:])]
            elif part[0] == ":action":
                a = {"params": [], "pre": [], "eff": []}
                for k in range(2, len(part), 2):
                    key, val = part[k], part[k + 1]
                    if key == ":parameters":
                        a["params"] = typed_list(val)
                    elif key == ":precondition":
                        a["pre"] = literals(val)
                    elif key == ":effect":
                        a["eff"] = literals(val)
                if a["pre"] is None or a["eff"] is None:
                    self.simple = False; a["pre"] = a["pre"] or []; a["eff"] = a["eff"] or []
                self.actions[part[1]] = a

    def ancestors(self, t):
        out = []
        while t in self.parent and self.parent[t] != t:
            t = self.parent[t]; out.append(t)
            if t == "object":
                break
        return [x for x in out if x != "object"]

    def is_a(self, t, want):
        return want == "object" or t == want or want in self.ancestors(t)

    def changed(self):
        return {p for a in self.actions.values() for _, p, _ in a["eff"]}

    def adders(self, p):
        return [a for a in self.actions.values() if any(pos and q == p for pos, q, _ in a["eff"])]

def pairs(dom):
    """Predicate pairs that an at-most-one reasoning could join: an action adds one and deletes
    the other (a mutex group or a single-action hint), or every adder of each needs the other
    false (a mutual negative precondition)."""
    out = set()
    for a in dom.actions.values():
        adds = {p for pos, p, _ in a["eff"] if pos}
        dels = {p for pos, p, _ in a["eff"] if not pos}
        for p in adds:
            for q in dels:
                if p != q:
                    out.add(frozenset((p, q)))
    ps = list(dom.preds)
    for i, p in enumerate(ps):
        for q in ps[i + 1:]:
            ap, aq = dom.adders(p), dom.adders(q)
            if ap and aq and all(any(not pos and r == q for pos, r, _ in a["pre"]) for a in ap) \
                    and all(any(not pos and r == p for pos, r, _ in a["pre"]) for a in aq):
                out.add(frozenset((p, q)))
    return out

def lit(s):
    s = " ".join(s.strip().lower().replace("(", " ( ").replace(")", " ) ").split())
    return s.replace("( ", "(").replace(" )", ")")

def parse_lit(s):
    t = sexp(s)
    if t[0] == "not":
        return False, t[1][0], tuple(t[1][1:])
    return True, t[0], tuple(t[1:])

def fmt(pos, p, args):
    inner = "(" + " ".join((p,) + tuple(args)) + ")"
    return inner if pos else f"(not {inner})"

def ground(dom, scene):
    """Second grounder: available list and blocked {action: unmet} over the world model."""
    db = {c["class"].lower(): (c.get("type") or c["class"]).lower() for c in scene.get("object_database", [])}
    objs = [(i["id"].lower(), db[i["class"].lower()]) for i in scene["world_model"].get("instances", [])]
    state = {lit(s) for s in scene["world_model"].get("state", [])}
    avail, blocked = set(), {}
    import itertools
    for name, a in dom.actions.items():
        doms = [[o for o, t in objs if dom.is_a(t, pt)] for _, pt in a["params"]]
        for combo in itertools.product(*doms):
            b = {v: o for (v, _), o in zip(a["params"], combo)}
            unmet = []
            for pos, p, args in a["pre"]:
                g = fmt(True, p, [b.get(x, x) for x in args])
                if (g in state) != pos:
                    unmet.append(fmt(pos, p, [b.get(x, x) for x in args]))
            ga = "(" + " ".join((name,) + combo) + ")"
            if unmet:
                blocked[ga] = unmet
            else:
                avail.add(ga)
    return avail, blocked

# ------------------------------------------------------------------ camera rule (contract 1.3)
def crosses(p0, p1, box):
    (c, s) = box
    tmin, tmax = 0.0, 1.0
    for k in range(3):
        lo, hi, d = c[k] - s[k] / 2, c[k] + s[k] / 2, p1[k] - p0[k]
        if abs(d) < 1e-12:
            if not (lo < p0[k] < hi):
                return False
            continue
        a, b = sorted(((lo - p0[k]) / d, (hi - p0[k]) / d))
        tmin, tmax = max(tmin, a), min(tmax, b)
    return tmin < tmax - 1e-12

def sees(twin, pose, target_id, cam=None):
    """(seen, reason, blockers) for one truth instance from pose [x, y, yaw]."""
    cam = cam or twin["robot"]["camera"]
    inst = {i["id"]: i for i in twin["truth"]["instances"]}
    t = inst[target_id]
    eye = (pose[0], pose[1], cam["height"]); c = t["position"]
    if math.dist(eye, c) > cam["range"] + 1e-9:
        return False, "range", []
    dx, dy = c[0] - pose[0], c[1] - pose[1]
    if abs(dx) > 1e-12 or abs(dy) > 1e-12:
        ang = math.degrees(math.atan2(dy, dx)) - pose[2]
        ang = abs((ang + 180) % 360 - 180)
        if ang > cam["hfov_deg"] / 2 + 1e-9:
            return False, "field of view", []
    blockers = [i["id"] for i in twin["truth"]["instances"] if i["id"] != target_id and crosses(eye, c, (i["position"], i["size"]))]
    blockers += [o["name"] for o in twin.get("obstacles", []) if crosses(eye, c, (o["position"], o["size"]))]
    if blockers:
        return False, "line of sight", blockers
    return True, None, []

def floor_boxes(twin):
    out = [(o["position"], o["size"]) for o in twin.get("obstacles", [])]
    out += [(i["position"], i["size"]) for i in twin["truth"]["instances"]]
    return [(c, s) for c, s in out if c[2] - s[2] / 2 <= 0.01]

def poses(twin, radius, clear=0.3, step=0.1):
    bx, by = twin["robot"]["base"][:2]
    boxes = floor_boxes(twin)
    n = int(radius / step)
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            x, y = bx + i * step, by + j * step
            if math.hypot(x - bx, y - by) > radius + 1e-9:
                continue
            ok = True
            for c, s in boxes:
                ddx = max(abs(x - c[0]) - s[0] / 2, 0); ddy = max(abs(y - c[1]) - s[1] / 2, 0)
                if math.hypot(ddx, ddy) < clear:
                    ok = False; break
            if ok:
                yield x, y

def self_test_camera(contract):
    text = open(contract).read()
    m = re.search(r"cat > /tmp/tea/tea.json <<'EOF'\n(.*?)\nEOF", text, re.S)
    if not check(m is not None, "self-test", "the contract's example scene was not found"):
        return
    twin = json.loads(m.group(1))["twin"]
    s = re.search(r"the camera sees (.*?)\. It does not see `([^`]+)`, because the (\w+) blocks the line of sight", text, re.S)
    if not check(s is not None, "self-test", "the contract's sentence about what the camera sees was not found"):
        return
    seen = re.findall(r"`([^`]+)`", s.group(1))
    pose = twin["robot"]["base"]
    for i in twin["truth"]["instances"]:
        r = sees(twin, pose, i["id"])
        if i["id"] in seen:
            check(r[0], "self-test camera", f"{i['id']} should be seen: {r}")
        elif i["id"] == s.group(2):
            check(not r[0] and r[1] == "line of sight" and r[2] == [s.group(3)], "self-test camera", f"{i['id']}: {r}")
    check(len(seen) >= 3, "self-test camera", "too few seen objects parsed")

def self_test_pairs():
    d = Domain("""(define (domain t) (:requirements :strips :typing :negative-preconditions)
      (:types thing) (:predicates (hand_empty) (grasped ?o - thing) (open ?o - thing) (locked ?o - thing) (lamp_on))
      (:action grasp :parameters (?o - thing) :precondition (hand_empty) :effect (and (grasped ?o) (not (hand_empty))))
      (:action open :parameters (?o - thing) :precondition (not (locked ?o)) :effect (open ?o))
      (:action lock :parameters (?o - thing) :precondition (not (open ?o)) :effect (locked ?o))
      (:action lamp :parameters () :precondition (not (lamp_on)) :effect (lamp_on)))""")
    p = pairs(d)
    check(frozenset(("grasped", "hand_empty")) in p, "self-test pairs", "grasp pair missed")
    check(frozenset(("open", "locked")) in p, "self-test pairs", "mutual negative pair missed")
    check(not any("lamp_on" in x for x in p), "self-test pairs", "unrelated predicate paired")

# ------------------------------------------------------------------ binary
def actions(binary, scene_path):
    r = subprocess.run([binary, "actions", "--scene", scene_path, "--format", "json"], capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip()
    return json.loads(r.stdout), None

def actions_of(binary, scene, domain_text):
    sc = json.loads(json.dumps(scene)); sc["domain"] = domain_text
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(sc, f); name = f.name
    try:
        return actions(binary, name)
    finally:
        os.unlink(name)

def norm_graph(g):
    return {lit(a) for a in g["available"]}, {lit(k): sorted(lit(x) for x in v) for k, v in g.get("blocked", {}).items()}

def args_of(action):
    return sexp(action)[1:]

# ------------------------------------------------------------------ shape (episode.rs)
DIVS = {"D_GO", "D_SO", "D_GA", "D_SA", "FD"}


def names_verb(schema, fragment):
    """Whether a schema's name carries the verb `fragment`: as one of its `_`-separated parts, at
    the start or the end of one ("spool" in `respool_reel`, "wipe" in `wipedown`), or, for a
    fragment with `_`, anywhere. Not inside a part: "tie" is not in `pass_to_patient`."""
    fragment, schema = fragment.lower(), schema.lower()
    if "_" in fragment:
        return fragment in schema
    return any(part.startswith(fragment) or part.endswith(fragment) for part in schema.split("_"))
CASES = {"state_overwrite", "object_localization", "none"}
OUTCOMES = {"state_overwritten", "verified_movement", "added_directly", "unchanged"}
OPS = {"add", "del"}
UNIT_DIV = {"object_localization": {"D_SO"}, "unmet_precondition": {"D_SA"}, "unknown_object": {"D_GO"},
            "untrained_action": {"D_GA"}, "false_divergence": {"FD"}, "clarification": {None},
            "recovery_suggestion": DIVS}

def shape(obj, spec, where):
    """spec: field -> (required, kind); kind 'str', 'strlist', 'opt_str' (null allowed), 'div', dict, ..."""
    if not check(isinstance(obj, dict), where, "not an object"):
        return
    for k in obj:
        check(k in spec, where, f"unknown field `{k}`")
    for k, (req, kind) in spec.items():
        if k not in obj:
            check(not req, where, f"missing field `{k}`")
            continue
        v = obj[k]
        if kind == "str":
            check(isinstance(v, str) and v.strip() != "", where, f"`{k}` must be a non-empty string")
        elif kind == "nstr":
            check(v is None or (isinstance(v, str) and v.strip() != ""), where, f"`{k}` must be null or a string")
        elif kind == "strlist":
            check(isinstance(v, list) and all(isinstance(x, str) and x.strip() for x in v), where, f"`{k}` must be a list of strings")
        elif kind == "div":
            check(v is None or v in DIVS, where, f"`{k}` = {v!r} is not a divergence")
        elif kind in ("case", "outcome"):
            check(v in (CASES if kind == "case" else OUTCOMES), where, f"`{k}` = {v!r} unknown")
        elif kind == "changes":
            if check(isinstance(v, list), where, "`state_changes` must be a list"):
                for c in v:
                    shape(c, {"op": (True, "op"), "literal": (True, "str")}, where + ".state_changes")
        elif kind == "op":
            check(v in OPS, where, f"`op` = {v!r} unknown")
        elif kind == "list":
            check(isinstance(v, list), where, f"`{k}` must be a list")
        elif isinstance(kind, dict):
            shape(v, kind, where + "." + k)

REC = {"case": (True, "case"), "outcome": (True, "outcome"), "state_changes": (False, "changes"),
       "added_instance": (False, "str"), "added_class": (False, "str"), "now_available": (False, "strlist")}
EXP = {"divergence": (False, "div"), "object_class": (False, "nstr"), "object_instance": (False, "nstr"),
       "blocked_action": (False, "nstr"), "unmet_preconditions": (False, "strlist"), "candidates": (False, "strlist"),
       "recovery": (False, REC)}
EP = {"id": (True, "str"), "scene": (True, "str"), "query": (True, "str"), "rebuttal": (False, "str"),
      "tags": (False, "strlist"), "expected": (True, EXP), "reference": (True, "str"),
      "reference_recovery": (False, "str"), "note": (False, "str")}
FILE = {"format": (True, "str"), "unit": (True, "str"), "description": (False, "str"), "episodes": (True, "list")}

# ------------------------------------------------------------------ main
class Scene:
    def __init__(self, path, binary):
        self.path = path
        self.data = json.load(open(path))
        d = self.data["domain"]
        self.domain_text = d if "(define" in d else open(os.path.join(os.path.dirname(path), d)).read()
        self.dom = Domain(self.domain_text)
        self.db = {c["class"].lower(): (c.get("type") or c["class"]).lower() for c in self.data.get("object_database", [])}
        self.inst = {i["id"].lower(): i["class"].lower() for i in self.data["world_model"].get("instances", [])}
        self.state = {lit(s) for s in self.data["world_model"].get("state", [])}
        self.twin = self.data.get("twin")
        g, err = actions(binary, path)
        self.graph = None
        if check(g is not None, path, f"does not load: {err}"):
            check(not g.get("omitted"), path, "listing has `omitted`")
            self.avail, self.blocked = norm_graph(g); self.graph = g

    def of_class(self, c):
        return [i for i, k in self.inst.items() if k == c.lower()]

def check_scene(sc, binary):
    w, d = sc.path, sc.dom
    if sc.graph is None:
        return
    if check(d.simple, w, "domain beyond conjunctions of literals: second grounder skipped"):
        a2, b2 = ground(d, sc.data)
        check(a2 == sc.avail, w, f"second grounder: available differs {sorted(a2 ^ sc.avail)[:5]}")
        b2n = {k: sorted(lit(x) for x in v) for k, v in b2.items()}
        diff = [k for k in set(b2n) | set(sc.blocked) if b2n.get(k) != sc.blocked.get(k)]
        check(not diff, w, f"second grounder: blocked differs {diff[:5]}")
    used = {p for a in d.actions.values() for _, p, _ in a["pre"]}
    check(used <= d.changed(), w, f"static precondition predicates {sorted(used - d.changed())}")
    check(20 <= len(d.actions) <= 26, w, f"{len(d.actions)} skills")
    ar = {len(v) for v in d.preds.values()}
    check({0, 1, 2} <= ar, w, f"predicate arities {ar}")
    check(any(not pos for a in d.actions.values() for pos, _, _ in a["pre"]), w, "no negative precondition")
    check(max((len(d.ancestors(t)) for t in d.parent), default=0) >= 3, w, "type hierarchy under 3 levels")
    dic = sc.data.get("dictionary", {})
    desc = {c["class"].lower(): c.get("description") for c in sc.data.get("object_database", [])}
    check(sum(1 for k in dic if k.lower() in desc and not desc[k.lower()]) >= 3, w, "fewer than 3 dictionary-only names")
    counts = {}
    for c in sc.inst.values():
        counts[c] = counts.get(c, 0) + 1
    check(max(counts.values()) >= 2, w, "no class with several instances")
    t = sc.twin
    if not check(t is not None, w, "no twin"):
        return
    check(len(t.get("obstacles", [])) >= 1, w, "no obstacle")
    tcls = {i["id"].lower(): i["class"].lower() for i in t["truth"]["instances"]}
    check(any(c not in sc.db for c in tcls.values()), w, "no twin object of an unknown class")
    check(any(c not in tcls.values() for c in sc.db), w, "no known class missing from the twin")
    for i, c in sc.inst.items():
        check(tcls.get(i) == c, w, f"world-model instance {i} not in the twin as {c}")
    copy = json.loads(json.dumps(sc.data))
    copy["world_model"] = {"instances": [{"id": i["id"], "class": i["class"]} for i in t["truth"]["instances"] if i["class"].lower() in sc.db],
                           "state": t["truth"].get("state", [])}
    g, err = actions_of(binary, copy, sc.domain_text)
    check(g is not None, w, f"the twin's truth does not load as a world model: {err}")

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True); ap.add_argument("--bin", required=True)
    ap.add_argument("--meta", required=True); ap.add_argument("--contract", required=True)
    ap.add_argument("--listing", default=None); ap.add_argument("--min-poses", type=int, default=10)
    o = ap.parse_args()
    meta = json.load(open(o.meta))
    for k in ("fd", "go", "ga", "movement", "direct_add"):
        meta.setdefault(k, {})
    self_test_camera(o.contract); self_test_pairs()
    scenes, ids, listing = {}, {}, []
    files = sorted(f for f in os.listdir(o.dir) if f.endswith(".json"))
    n_eps = 0
    for fn in files:
        path = os.path.join(o.dir, fn)
        try:
            data = json.load(open(path))
        except Exception as e:
            check(False, fn, f"not JSON: {e}"); continue
        shape(data, FILE, fn)
        check(data.get("format") == "reconcile-episodes/1", fn, "format")
        unit = data.get("unit", "")
        check(unit == fn[:-5], fn, f"unit `{unit}` is not the file name")
        for e in data.get("episodes", []):
            n_eps += 1
            eid = e.get("id", "?"); where = f"{fn}:{eid}"
            shape(e, EP, where)
            check(eid not in ids, where, f"id also in {ids.get(eid)}"); ids[eid] = fn
            check(bool(e.get("tags")), where, "no tags")
            x = e.get("expected", {})
            check(bool(x), where, "`expected` judges nothing")
            check(("recovery" in x) == ("rebuttal" in e), where, "rebuttal without recovery or recovery without rebuttal")
            div = x.get("divergence", "absent")
            check(unit not in UNIT_DIV or div in UNIT_DIV[unit], where, f"divergence {div} does not fit unit {unit}")
            sp = os.path.normpath(os.path.join(o.dir, e.get("scene", "")))
            if not check(os.path.isfile(sp), where, f"scene {sp} missing"):
                continue
            if sp not in scenes:
                scenes[sp] = Scene(sp, o.bin); check_scene(scenes[sp], o.bin)
            sc = scenes[sp]
            if sc.graph is None:
                continue
            check_episode(e, x, where, sc, meta, o, listing)
    for k, v in meta.items():
        for eid in v:
            check(eid in ids, "meta", f"{k}: episode {eid} not in the set")
    if o.listing:
        open(o.listing, "w").write("\n".join(listing) + "\n")
    for f in FAILS:
        print("FAIL", f)
    print(f"{n_eps} episodes, {COUNT[0]} checks, {len(FAILS)} failures")
    sys.exit(1 if FAILS else 0)

def check_episode(e, x, where, sc, meta, o, listing):
    eid, div = e["id"], x.get("divergence", "absent")
    cls = (x.get("object_class") or "").lower() or None
    inst = (x.get("object_instance") or "").lower() or None
    if cls:
        check(cls in sc.db, where, f"class {cls} not in the object database")
    if inst:
        check(sc.inst.get(inst) == cls if cls else inst in sc.inst, where, f"instance {inst} not in the world model as {cls}")
    if div == "D_SA":
        ba = lit(x.get("blocked_action") or "")
        unmet = sorted(lit(u) for u in x.get("unmet_preconditions", []))
        if check(ba in sc.blocked, where, f"{ba} is not blocked"):
            check(sc.blocked[ba] == unmet, where, f"unmet {unmet} != {sc.blocked[ba]}")
        if cls:
            check(len(sc.of_class(cls)) > 0, where, "D_SA class without instance")
        if inst:
            schema = sexp(ba)[0]
            check(inst in args_of(ba), where, f"{inst} is not an argument of {ba}")
            check(not any(sexp(a)[0] == schema and inst in args_of(a) for a in sc.avail), where,
                  f"an action of {schema} on {inst} is available (FD)")
    elif div == "FD":
        m = meta["fd"].get(eid)
        if check(m is not None, where, "no meta fd entry"):
            check(m["skill"].lower() in sc.dom.actions, where, f"skill {m['skill']} not in the domain")
            if inst:
                check(inst in [i.lower() for i in m["instances"]], where, "object_instance not among meta instances")
            for i in m["instances"]:
                i = i.lower()
                if cls:
                    check(sc.inst.get(i) == cls, where, f"{i} is not of class {cls}")
                check(any(sexp(a)[0] == m["skill"].lower() and i in args_of(a) for a in sc.avail), where,
                      f"no available {m['skill']} on {i}")
    elif div == "D_SO":
        check(cls in sc.db, where, "D_SO class unknown")
        check(not sc.of_class(cls or ""), where, "D_SO class has an instance")
    elif div == "D_GO":
        m = meta["go"].get(eid)
        if check(m is not None, where, "no meta go entry"):
            check(m["would_be_class"].lower() not in sc.db, where, "D_GO class is in the object database")
        check(not cls or cls not in sc.db, where, "D_GO names a known class")
    elif div == "D_GA":
        m = meta["ga"].get(eid)
        if check(m is not None, where, "no meta ga entry"):
            insts = [m["instance"].lower()] if m.get("instance") else sc.of_class(cls or "")
            check(len(insts) > 0 and all(sc.inst.get(i) == cls for i in insts), where, "D_GA class without instances")
            schemas = sorted({sexp(a)[0] for a in list(sc.avail) + list(sc.blocked) for i in insts if i in args_of(a)})
            for f in m["fragments"]:
                check(not any(names_verb(s, f) for s in schemas), where, f"a schema contains `{f}`: {schemas}")
            listing.append(f"{eid}: {', '.join(insts)}: {', '.join(schemas)}")
    elif div is None:
        cands = x.get("candidates", [])
        if cands and all(c.strip().startswith("(") for c in cands):
            cs = {lit(c) for c in cands}
            common = set.intersection(*[set(args_of(c)) for c in cs]) & set(sc.inst)
            ok = False
            for i in common:
                if {a for a in sc.avail if i in args_of(a)} == cs:
                    ok = True
            check(ok, where, f"action candidates are not exactly the available actions of one instance")
        else:
            check(len(cands) >= 2, where, "fewer than two class candidates")
            for c in cands:
                check(c.lower() in sc.db and sc.of_class(c), where, f"candidate class {c} without instance")
    r = x.get("recovery")
    if r:
        check_recovery(e, x, r, where, sc, meta, o)

def check_recovery(e, x, r, where, sc, meta, o):
    eid, div = e["id"], x.get("divergence")
    t = sc.twin
    if r["outcome"] == "state_overwritten":
        check(r["case"] == "state_overwrite" and div == "D_SA", where, "state overwrite outside D_SA")
        unmet = {lit(u) for u in x.get("unmet_preconditions", [])}
        tstate = {lit(s) for s in t["truth"].get("state", [])}
        new = set(sc.state); answered = set()
        prs = pairs(sc.dom)
        for c in r.get("state_changes", []):
            L = lit(c["literal"]); pos, p, args = parse_lit(L)
            check(pos, where, f"{L}: a change is over a positive literal")
            if c["op"] == "add":
                check(L not in sc.state, where, f"{L} already true"); new.add(L)
                check(L in unmet, where, f"{L} answers no unmet precondition"); answered.add(L)
                check(L in tstate, where, f"the twin does not hold {L}")
            else:
                check(L in sc.state, where, f"{L} not true"); new.discard(L)
                n = f"(not {L})"
                check(n in unmet, where, f"deleting {L} answers no unmet precondition"); answered.add(n)
                check(L not in tstate, where, f"the twin holds {L}")
            for name, a in sc.dom.actions.items():
                if any(q == p for _, q, _ in a["eff"]):
                    check(len(a["eff"]) == 1, where, f"{name} changes {p} and something else (implied changes)")
            check(not any(p in pr for pr in prs), where, f"{p} can form an at-most-one pair: {[sorted(x) for x in prs if p in x]}")
        copy = json.loads(json.dumps(sc.data)); copy["world_model"]["state"] = sorted(new)
        g, err = actions_of(o.bin, copy, sc.domain_text)
        if check(g is not None, where, f"the overwritten copy does not load: {err}"):
            av, bl = norm_graph(g)
            for a in r.get("now_available", []):
                check(lit(a) in av and lit(a) not in sc.avail, where, f"{a} not newly available")
            ba = lit(x.get("blocked_action", ""))
            if answered == unmet:
                check(ba in av, where, f"{ba} still blocked after every unmet precondition was rebutted")
            else:
                check(ba in bl and set(bl[ba]) == unmet - answered, where, f"{ba} not blocked by exactly the rest")
                check(not r.get("now_available"), where, "now_available listed although the action stays blocked")
    elif r["outcome"] == "verified_movement":
        check(r["case"] == "object_localization" and div in ("D_SO", "FD"), where, "movement outside D_SO/FD")
        m = meta["movement"].get(eid, {})
        tid = (r.get("added_instance") or "").lower()
        tinst = {i["id"].lower(): i for i in t["truth"]["instances"]}
        if not check(tid in tinst and tid not in sc.inst, where, f"{tid} is not a twin-only instance"):
            return
        ti = tinst[tid]
        check(ti["class"].lower() in sc.db, where, "moved-to object of an unknown class")
        if x.get("object_class"):
            check(ti["class"].lower() == x["object_class"].lower(), where, "moved-to object of another class")
        check(not any(tid in args_of(s) for s in map(lit, t["truth"].get("state", []))), where, "the twin's state mentions it")
        base = t["robot"]["base"]
        s0 = sees(t, base, ti["id"])
        check(not s0[0], where, "seen from the start pose")
        check(s0[1] == "line of sight" and s0[2] == [m.get("obstacle")], where,
              f"from the start pose: {s0[1]}, blocked by {s0[2]}, meta obstacle {m.get('obstacle')}")
        straight = turned = 0
        for px, py in poses(t, 2.5):
            if sees(t, (px, py, base[2]), ti["id"])[0]:
                straight += 1
            if any(sees(t, (px, py, h), ti["id"])[0] for h in range(0, 360, 30)):
                turned += 1
        check(straight >= o.min_poses and turned >= o.min_poses, where, f"seen from {straight}/{turned} poses")
        print(f"info {where}: {tid} seen from {straight} poses without a turn, {turned} with one; "
              f"start distance {math.dist((base[0], base[1], t['robot']['camera']['height']), ti['position']):.2f} m")
        copy = json.loads(json.dumps(sc.data))
        copy["world_model"]["instances"].append({"id": ti["id"], "class": ti["class"]})
        g, err = actions_of(o.bin, copy, sc.domain_text)
        if check(g is not None, where, f"copy with {tid} does not load: {err}"):
            av, _ = norm_graph(g)
            for a in r.get("now_available", []):
                check(lit(a) in av, where, f"{a} not available once {tid} is added")
    elif r["outcome"] == "added_directly":
        check(r["case"] == "object_localization" and div in ("D_SO", "FD"), where, "direct add outside D_SO/FD")
        m = meta["direct_add"].get(eid, {})
        c = (r.get("added_class") or "").lower()
        if r.get("added_instance"):
            check(r["added_instance"].lower() in {i["id"].lower() for i in t["truth"]["instances"]}, where, "added_instance not in the twin")
        check(c in sc.db and not sc.of_class(c), where, f"added class {c} unknown or already in the world model")
        tis = [i for i in t["truth"]["instances"] if i["class"].lower() == c]
        if m.get("kind") == "inside":
            if check(len(tis) >= 1, where, "the twin holds no such object"):
                for ti in tis:
                    inside = any(b["id"] != ti["id"] and all(abs(ti["position"][k] - b["position"][k]) < b["size"][k] / 2 for k in range(3))
                                 for b in t["truth"]["instances"])
                    check(inside, where, f"{ti['id']} is not inside another truth box")
                    seen = any(sees(t, (px, py, h), ti["id"])[0] for px, py in poses(t, 4.0, step=0.2) for h in range(0, 360, 30))
                    check(not seen, where, f"{ti['id']} is seen from some pose")
        else:
            check(m.get("kind") == "absent", where, "no meta direct_add kind")
            check(not tis, where, "the twin holds the object: it could be found")
    elif r["outcome"] == "unchanged":
        check(r["case"] == "none" and div in ("D_GO", "D_GA"), where, "refusal outside D_GO/D_GA")

if __name__ == "__main__":
    main()
