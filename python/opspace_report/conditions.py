"""What the runs' configs say is compensated: the config.yaml of each run and the `base:` files
it names (a top-level block of a file replaces the base's, as in the loader)."""

import json
import os

from .text import fmt


def merged_config(path, depth=0):
    import yaml
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f) or {}
    if not isinstance(doc, dict):
        return {}
    base = doc.get("base")
    if isinstance(base, str) and depth < 20:
        merged = merged_config(os.path.join(os.path.dirname(path), base), depth + 1)
        merged.update({k: v for k, v in doc.items() if k != "base"})
        return merged
    return doc


def run_conditions(d, scenarios, ctrls, warnings):
    """scenario -> (friction compensation, imperfections dict) of its first run's config."""
    out = {}
    for s in scenarios:
        for c in ctrls:
            p = os.path.join(d, "runs", s, c, "0", "config.yaml")
            if not os.path.isfile(p):
                continue
            try:
                cfg = merged_config(p)
            except Exception as e:   # noqa: BLE001  (missing base file, no PyYAML, bad YAML)
                warnings.append("cannot read the conditions of %s: %s" % (p, str(e).splitlines()[0]))
                break
            ctl = cfg.get("control") if isinstance(cfg.get("control"), dict) else {}
            imp = cfg.get("imperfections") if isinstance(cfg.get("imperfections"), dict) else {}
            out[s] = (str(ctl.get("friction_compensation", "none")), imp)
            break
    return out


def compensation_lines(conds):
    """What the controller compensates and what it does not, per group of scenarios alike."""
    groups = {}
    for s, (comp, imp) in conds.items():
        groups.setdefault((comp, json.dumps(imp, sort_keys=True)), []).append(s)
    return ["- %s: %s." % (", ".join(scen), "; ".join(condition_parts(comp, json.loads(imp))))
            for (comp, imp), scen in sorted(groups.items(), key=lambda kv: kv[1][0])]


def condition_parts(comp, imp):
    """The phrases of one group: friction, stiction, model errors, sensing."""
    fr, st = bool(imp.get("plant_friction")), bool(imp.get("plant_stiction"))
    err = imp.get("model_friction_error_pct", 0)
    if comp == "model":
        f = ("friction COMPENSATED from the controller's model (viscous + Coulomb, %s %% "
             "seeded coefficient error)" % fmt(float(err)))
    else:
        f = "friction NOT compensated" if fr else "no plant friction, none compensated"
    qd = ("from differenced encoder counts (filtered)"
          if imp.get("qd_estimator") == "encoder_difference"
          else "true speed + %s rad/s noise" % fmt(float(imp.get("qd_noise_std_rad_s", 0))))
    return ["plant friction %s" % ("on" if fr else "off"), f,
            "stiction (breakaway) %s" % ("on, never compensated (the model has none)" if st
                                         else "off"),
            "inertia, Coriolis and gravity compensated from the model with %s %% mass and %s %% "
            "inertia error" % (fmt(float(imp.get("model_mass_error_pct", 0))),
                               fmt(float(imp.get("model_inertia_error_pct", 0)))),
            "q quantum %s rad, q noise %s rad, q' %s" % (
                fmt(float(imp.get("q_quantum_rad", 0))), fmt(float(imp.get("q_noise_std_rad", 0))),
                qd)]
