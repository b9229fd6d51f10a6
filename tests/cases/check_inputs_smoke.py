"""Every input/**/*.yaml runs a few steps at 2 ranks (examples cannot rot), and every key of
their used_config.yaml (the inputs with all defaults filled in) has a row in docs/input.md.
docs/input.md's "Complete annotated example" (input/dambreak.yaml with every key written out)
runs too, and its used_config.yaml is the same as input/dambreak.yaml's: the example states the
defaults and the case truly."""
import copy
import glob
import os
import re
import yaml
import cpmtest as t


def annotated_example():
    """The yaml block under '## Complete annotated example' of docs/input.md."""
    with open(os.path.join(t.ROOT, "docs", "input.md")) as f:
        text = f.read()
    part = text.split("## Complete annotated example", 1)[1]
    return re.search(r"```yaml\n(.*?)```", part, re.S).group(1)


def differing_keys(x, y, prefix=""):
    """The key paths at which two loaded configs differ (a list of values compared whole)."""
    if isinstance(x, dict) and isinstance(y, dict):
        keys = sorted(set(x) | set(y))
        return [k for key in keys for k in differing_keys(x.get(key), y.get(key), prefix + str(key) + ".")]
    return [] if x == y else [prefix.rstrip(".")]


def same_option(stated, in_force):
    """A YAML value against PETSc's option string ('1e-12', 'true', 'ext+i')."""
    a, b = str(stated).lower(), str(in_force).lower()
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def comparable(used):
    with open(used) as f:
        c = yaml.safe_load(f)
    c.get("output", {}).pop("dir", None)
    ref = c.get("parts", {}).get("surge_front", {})
    if "reference" in ref:
        ref["reference"] = os.path.basename(str(ref["reference"]))
    return c


a = t.args()
sections = t.input_doc_sections()
configs = []
for path in sorted(glob.glob(os.path.join(t.ROOT, "input", "**", "*.yaml"), recursive=True)):
    name = os.path.splitext(os.path.relpath(path, os.path.join(t.ROOT, "input")))[0]
    out = os.path.join(a.work, name.replace("/", "_"))
    r = t.run(a, path, 2, out, ["--max-steps", "5"], expect_code=None)
    s = t.summary(out) if r.returncode == 0 else {}
    t.check(r.returncode == 0 and s.get("steps") == 5, f"input/{name}.yaml: exit {r.returncode}, {s.get('steps')} steps")
    used = os.path.join(out, "used_config.yaml")
    if os.path.exists(used):
        paths = t.config_key_paths(used)
        configs.append(paths)
        miss = t.undocumented_keys(paths, sections)
        t.check(not miss, f"input/{name}.yaml: {len(paths)} keys in used_config.yaml, "
                f"without a row in docs/input.md: {', '.join(sorted(set(miss))) or 'none'}")

# The annotated example, written beside input/ (its reference path is relative to its folder).
example = os.path.join(t.ROOT, "input", ".annotated_example.yaml")
with open(example, "w") as f:
    f.write(annotated_example())
try:
    out = os.path.join(a.work, "annotated_example")
    r = t.run(a, example, 2, out, ["--max-steps", "5"], expect_code=None)
finally:
    os.remove(example)
t.check(r.returncode == 0, f"docs/input.md's annotated example runs: exit {r.returncode}")
ours, case_used = os.path.join(out, "used_config.yaml"), os.path.join(a.work, "dambreak", "used_config.yaml")
t.check(os.path.exists(ours) and os.path.exists(case_used), "both used_config.yaml files written (example, input/dambreak.yaml)")
if os.path.exists(ours) and os.path.exists(case_used):
    x, y = comparable(ours), comparable(case_used)
    # The example's ppe: block restates the solver defaults, which input/dambreak.yaml leaves to
    # the code: compare it with the options in force (summary.json) instead.
    in_force = t.summary(os.path.join(a.work, "dambreak")).get("ppe_options", {})
    stated = x.pop("ppe", {})
    off = [k for k, v in stated.items() if k not in in_force or not same_option(v, in_force[k])]
    t.check(stated and not off, f"annotated example's ppe: block, {len(stated)} options, the defaults in "
            f"force (differ: {', '.join(off) or 'none'})")
    diff = differing_keys(x, y)
    t.check(not diff, f"annotated example and input/dambreak.yaml: the same used_config.yaml "
            f"(keys that differ: {', '.join(diff) or 'none'})")
    # The comparison can fail: one value changed is reported by its key.
    z = copy.deepcopy(x)
    z["cpm"]["arc_radius"] = 0.9
    t.check(differing_keys(z, y) == ["cpm.arc_radius"], "a changed cpm.arc_radius is reported")

# The coarse twin: input/solitary_coarse.yaml is the paper's case (input/solitary.yaml) at twice
# L0, so a difference between the two is one of resolution (issue 5, K_T and K_R between the two
# finest spacings). Their used_config.yaml may differ only in the spacing, the keys that follow
# it, the step (the paper's fixed 5e-4 s against the Courant limit) and the log's interval.
TWIN_KEYS = {"scene", "particles.spacing", "parts.shifting.beta", "parts.collision.contact_time",
             "time.dt", "time.courant", "time.dt_max", "output.log_interval"}
fine, coarse = (os.path.join(a.work, n, "used_config.yaml") for n in ("solitary", "solitary_coarse"))
t.check(os.path.exists(fine) and os.path.exists(coarse), "used_config.yaml of input/solitary.yaml and its coarse twin")
if os.path.exists(fine) and os.path.exists(coarse):
    x, y = comparable(fine), comparable(coarse)
    extra = [k for k in differing_keys(x, y) if k not in TWIN_KEYS]
    t.check(not extra, f"input/solitary.yaml and input/solitary_coarse.yaml differ only in L0, the keys "
            f"that follow it and the step (other keys that differ: {', '.join(extra) or 'none'})")
    # The keys that follow L0 follow it in proportion (beta / L0 and contact_time / L0 fixed).
    ratio = x["particles"]["spacing"] / y["particles"]["spacing"]
    off = [k for k, v in (("shifting.beta", x["parts"]["shifting"]["beta"] / y["parts"]["shifting"]["beta"]),
                          ("collision.contact_time", x["parts"]["collision"]["contact_time"] /
                           y["parts"]["collision"]["contact_time"])) if abs(v / ratio - 1) > 1e-9]
    t.check(not off, f"the twin's keys that follow L0 scale with it (L0 ratio {ratio:g}; off: {', '.join(off) or 'none'})")
    z = copy.deepcopy(x)
    z["parts"]["shifting"]["strain_length"] = 0.15
    t.check("parts.shifting.strain_length" in differing_keys(z, y), "a changed shifting.strain_length is reported")

# The breakwater inputs start from a perturbed lattice: on the exact one the water under the crest
# is squeezed into rows that the shift never breaks up, and the arc method then flags interior
# particles at the seaward toe as surface (session 49: the short flume's 2.5 mm level and one 10 mm
# seed of four failed there; docs/stability.md). The perturbation is in units of L0 and the error
# ladder leaves it alone, so it holds at every level. The paper's case, its coarse twin and the
# six breakwaters of Table 2 carry it since session 50.
for name in ["solitary", "solitary_coarse", "ladder/breakwater_short", "ladder/breakwater_long"] + [f"table2/case{i}" for i in range(1, 7)]:
    used = os.path.join(a.work, name.replace("/", "_"), "used_config.yaml")
    pert = comparable(used)["particles"].get("perturbation", 0.0) if os.path.exists(used) else 0.0
    t.check(pert >= 0.01, f"input/{name}.yaml starts from a lattice perturbed by >= 0.01 L0 ({pert:g})")

# The documentation check can fail: a key taken out of its section's rows is reported.
sample = [p for paths in configs for p in paths if p.startswith("cpm.")]
if sample:
    key = sample[0]
    cut = copy.deepcopy(sections)
    cut["cpm"].discard(key.split(".")[-1])
    t.check(key in t.undocumented_keys([key], cut) and not t.undocumented_keys([key], sections),
            f"the check reports '{key}' once its row is gone from docs/input.md")
t.check(len(configs) > 0, f"{len(configs)} used_config.yaml files checked against docs/input.md")
t.done()
