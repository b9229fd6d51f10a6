"""A scene pays only for what it lists: the hydrostatic tank builds no viscosity, shifting,
wavemaker or structure part, registers no phase or field of theirs and sends nothing of theirs
in the halo; a scene that lists viscosity and shifting gets exactly those added."""
import os
import cpmtest as t

a = t.args()
core_phases = ["migrate", "halo", "neighbours", "predict", "free_surface", "wls", "assembly", "solve", "correct"]
# pnd_correction: the density-correction potential of the default method (cpm.pnd_term: position)
core_fields = ["position", "velocity", "vstar", "pressure", "pnd_correction", "global_id", "kind", "free_surface", "ppe_row"]
out = os.path.join(a.work, "plain")
t.run(a, os.path.join(t.ROOT, "input", "hydrostatic.yaml"), 2, out, ["--max-steps", "3"])
s = t.summary(out)
t.check(s["parts"] == ["hydrostatic_check", "diagnostics", "checkpoint"], f"parts built: {s['parts']} (diagnostics and the stop-signal checkpoint are always on)")
t.check(s["phase_names"] == core_phases, f"phases: {s['phase_names']}")
t.check(sorted(s["fields"]) == sorted(core_fields), f"particle fields: {s['fields']}")
t.check(sorted(s["halo_fields"]) == sorted(core_fields), f"halo fields: {s['halo_fields']}")
for word in ("viscosity", "shifting", "wavemaker", "structure"):
    t.check(all(word not in x for x in s["phase_names"] + s["fields"] + s["halo_fields"] + s["parts"]),
            f"nothing named '{word}' in parts, phases, fields or halo")



def variant(name, old, new):
    """The hydrostatic tank with one edit, 3 steps at 2 ranks; its summary."""
    text = open(os.path.join(t.ROOT, "input", "hydrostatic.yaml")).read().replace(old, new)
    path = os.path.join(a.work, name + ".yaml")
    open(path, "w").write(text)
    out = os.path.join(a.work, name)
    t.run(a, path, 2, out, ["--max-steps", "3"])
    return t.summary(out)


s = variant("with_parts", "parts:\n", "parts:\n  viscosity: {nu: 1.0e-6}\n  shifting: {beta: 0.02}\n")
t.check(s["parts"] == ["viscosity", "shifting", "hydrostatic_check", "diagnostics", "checkpoint"], f"parts built: {s['parts']}")
t.check(s["phase_names"] == core_phases + ["viscosity", "viscous_stencils", "shifting"], f"phases: {s['phase_names']}")

# The divergence-only source needs no density-correction field.
s = variant("divergence", "physics:", "cpm: {source: divergence}\nphysics:")
t.check("pnd_correction" not in s["fields"] + s["halo_fields"], f"source: divergence: fields {s['fields']}")
t.done()
