"""Assemble the figures of ``docs/results.md`` from the files in ``results/`` (never typed).

    python scripts/write_results.py > figures.md

Reads ``results/rows/<row>/summary.json`` (each written by ``terrasketch evaluate`` on the
default dataset's test split; the commands are in ``docs/results.md``), the hand-drawn
protocol's ``handdrawn.json`` where a row has one, and the comparisons of
``results/compare*/`` (budget 0.1 in ``compare/``, 0.5 in ``compare-0.5/``).
"""

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "results"
#: The rows of the main table, in order, with labels.
ROWS = [("spatial", "the default model (`spatial-128`)"),
        ("spatial-teacher", "its teacher, the previous default (`spatial-128-teacher`)"),
        ("tsynthnet", "TSynthNet, pix2pix straight from the map"),
        ("paper", "the paper's VAE + cGAN (`cpu-128`, the first default)"),
        ("contour_strokes", "contour interpolation + strokes burnt in (no training)"),
        ("contour", "contour interpolation (no training)"),
        ("band_blur", "band midpoints, blurred (no training)")]
MAIN = [("rmse_255", "RMSE 0..255", 2), ("rmse_m", "RMSE m", 1), ("slope_err_deg", "slope err deg", 2),
        ("sketch_f1", "sketch F1", 3), ("band_agreement", "band agreement", 3),
        ("ridge_share_one_band", "ridge obedience", 3), ("valley_share_one_band", "valley obedience", 3),
        ("roughness", "roughness", 4)]
EXTRA = [("ridge_share_all", "ridge obedience, all stroke pixels", 3),
         ("valley_share_all", "valley obedience, all stroke pixels", 3),
         ("ridge_contrast_one_band", "ridge contrast (normalised height)", 4),
         ("valley_contrast_one_band", "valley contrast (normalised height)", 4),
         ("mse_255", "MSE 0..255", 1), ("mse_paper", "MSE, paper protocol (for comparison only)", 1),
         ("ssim", "SSIM", 3)]


def fmt(s, digits=2):
    return f"{s['mean']:.{digits}f} [{s['ci_low']:.{digits}f}, {s['ci_high']:.{digits}f}]"


def comparisons():
    """The comparison folders (``results/compare*/``), largest budget first."""
    found = [(json.loads((d / "table.json").read_text()), d) for d in ROOT.glob("compare*")
             if (d / "table.json").exists()]
    return [d for _, d in sorted(found, key=lambda td: -td[0]["budget"])]


def load(name):
    p = ROOT / "rows" / name / "summary.json"
    if p.exists():
        return json.loads(p.read_text())
    for d in comparisons():   # TSynthNet: the comparison's row at the largest budget run
        f = d / name / "summary.json"
        if name == "tsynthnet" and f.exists():
            s = json.loads(f.read_text())
            if "rmse_255" not in s["metrics"]:   # rows from before RMSE was scored: from MSE
                import csv

                from terrasketch.evaluate.metrics import summarise
                rows = list(csv.DictReader((d / name / "patches.csv").open()))
                s["metrics"]["rmse_255"] = summarise(float(r["mse_255"]) ** 0.5 for r in rows)
            budget = json.loads((d / "table.json").read_text())["budget"]
            minutes = s.get("train_seconds_undisturbed", s["train_seconds"]) / 60
            s["budget_note"] = f"{minutes:.0f} min of training (budget {budget:g} of cpu-128)"
            return s
    return None


def main():
    rows = [(n, label, load(n)) for n, label in ROWS]
    rows = [(n, label + (f", {s['budget_note']}" if "budget_note" in s else ""), s) for n, label, s in rows if s]
    ref = rows[0][2]["metrics"]
    print(f"### Held-out test split ({rows[0][2]['patches']} patches), means with 95 % bootstrap intervals\n")
    print("| row | " + " | ".join(h for _, h, _ in MAIN) + " |")
    print("|---|" + "---|" * len(MAIN))
    print("| real terrain (the truth, same rules) | 0 | 0 | 0 | 1 | 1 | "
          f"{fmt(ref['real_ridge_share_one_band'], 3)} | {fmt(ref['real_valley_share_one_band'], 3)} | "
          f"{fmt(ref['real_roughness'], 4)} |")
    for _name, label, s in rows:
        m = s["metrics"]
        print(f"| {label} | " + " | ".join(fmt(m[k], d) if k in m else "" for k, _, d in MAIN) + " |")
    print("\n| row | " + " | ".join(h for _, h, _ in EXTRA) + " |")
    print("|---|" + "---|" * len(EXTRA))
    print("| real terrain | " + " | ".join(fmt(ref[f"real_{k}"], d) if f"real_{k}" in ref else ""
                                          for k, _, d in EXTRA) + " |")
    for _name, label, s in rows:
        m = s["metrics"]
        print(f"| {label} | " + " | ".join(fmt(m[k], d) if k in m else "" for k, _, d in EXTRA) + " |")

    by_source(rows)

    print("\n### Stage 1: the maps the VAEs decode (z = mu), against the input maps\n")
    print("| row | pixels in their band | band 1 (lowest) | band 2 | band 3 | band 4 (top) | ridge F1 (2 px) "
          "| valley F1 (2 px) |")
    print("|---|---|---|---|---|---|---|---|")
    for _name, label, s in rows:
        if "stage1" in s:
            st, m = s["stage1"], s["metrics"]
            print(f"| {label} | {st['band_accuracy']:.4f} | " + " | ".join(f"{x:.4f}" for x in st["per_band_accuracy"])
                  + f" | {fmt(m['s1_ridge_f1'], 3)} | {fmt(m['s1_valley_f1'], 3)} |")

    for _name, label, s in rows:
        if "variants" not in s:
            continue
        maps = s['variants'][0]['diversity_rmse01']['n']
        print(f"\n### Variants: {label} ({maps} test maps, {s['variants'][0].get('variants', 4)} variants each)\n")
        print("| temperature | diversity (mean pairwise RMSE, 0..1 heights) | sketch F1 | band agreement |\n|---|---|---|---|")
        for v in s["variants"]:
            band = fmt(v["band_agreement"], 3) if "band_agreement" in v else ""
            print(f"| {v['temperature']} | {fmt(v['diversity_rmse01'], 4)} | {fmt(v['sketch_f1'], 3)} | {band} |")
        it = s["interpolation"]
        mid = f"; decoded strokes half-way over the endpoints' mean: {fmt(it['midway_stroke_ratio'], 3)}" \
            if "midway_stroke_ratio" in it else ""
        even = (f"; at the weights the app and the CLI use (spaced for even change): "
                f"{fmt(it['max_over_mean_step_even'], 3)}" if "max_over_mean_step_even" in it else "")
        print(f"\nInterpolation ({it['pairs']} pairs, {it['steps']} steps): largest step over mean step "
              f"at uniform g {fmt(it['max_over_mean_step'], 3)} (1 = perfectly even){even}; largest endpoint "
              f"difference from `generate`: {it['endpoint_max_abs_error']:.2e}{mid}.")

    hd = [(n, label, json.loads((ROOT / "rows" / n / "handdrawn.json").read_text()))
          for n, label, _ in rows if (ROOT / "rows" / n / "handdrawn.json").exists()]
    if hd:
        cases = list(hd[0][2]["cases"])
        print(f"\n### The hand-drawn protocol ({hd[0][2]['patches']} test maps per case)\n")
        for key, title, d in (("sketch_f1", "sketch F1", 3),
                              ("drawn_f1", "sketch F1 over the kinds each drawing has (a kind left out "
                               "entirely scores 0 in the F1 above, for any terrain)", 3),
                              ("obedience", "stroke obedience (mean of ridge and valley, one-band rule)", 3),
                              ("band_agreement", "band agreement", 3), ("rmse_255", "RMSE 0..255 against the real DEM", 1)):
            print(f"\n{title}:\n\n| row | " + " | ".join(cases) + " |\n|---|" + "---|" * len(cases))
            for _n, label, h in hd:
                if key not in h["cases"][cases[0]]:
                    continue   # a row scored before the metric was added
                print(f"| {label} | " + " | ".join(fmt(h["cases"][c][key], d) if h["cases"][c][key]["n"] else "n/a"
                                                   for c in cases) + " |")
            real = hd[0][2].get("real")
            if real and key in ("sketch_f1", "drawn_f1", "obedience"):   # the real DEM against the same drawings
                print("| the real terrain, scored against the same drawings (reference) | "
                      + " | ".join(fmt(real[c][key], d) for c in cases) + " |")
        print("\nSingle strokes on plain fields (a stroke is continuous when >= 90 % of its pixels stand "
              "0.03 above / below their ring):\n")
        print("| row | ridges continuous | ridge pixels passing | ridge contrast | valleys continuous "
              "| valley pixels passing | valley contrast |")
        print("|---|---|---|---|---|---|---|")
        for _n, label, h in hd:
            r, v = h["single_strokes"]["ridge"], h["single_strokes"]["valley"]
            print(f"| {label} | {r['continuous']:.3f} | {r['pixels_passing']:.3f} | {r['mean_contrast']:.4f} | "
                  f"{v['continuous']:.3f} | {v['pixels_passing']:.3f} | {v['mean_contrast']:.4f} |")

    targets(rows, hd)

    for d in comparisons():
        t = json.loads((d / "table.json").read_text())
        print(f"\n### The paper's comparison (budget {t['budget']:g} of `{t['base_config']}`, "
              f"{len(t['rows'])} rows, {t['test_patches']} test patches; `{d.relative_to(ROOT.parent)}`)\n")
        print((d / "table.md").read_text())


def same_budget_claim():
    """The paired difference default model - TSynthNet of the largest comparison holding both."""
    for d in comparisons():
        t = json.loads((d / "table.json").read_text())
        for c in t.get("claims", []):
            if (c["a"], c["b"]) == ("spatial", "tsynthnet"):
                return dict(c, folder=d)
    return None


BY_SOURCE = [("rmse_255", "RMSE 0..255", 2), ("sketch_f1", "sketch F1", 3), ("slope_err_deg", "slope err deg", 2),
             ("roughness", "roughness", 4)]


def by_source(rows) -> None:
    """The main figures of the rows scored per source DEM (``summary.json``'s ``by_source``),
    with the real terrain's roughness of each source beside them."""
    scored = [(label, s["by_source"]) for _, label, s in rows if s.get("by_source")]
    if not scored:
        return
    sources = sorted({src for _, b in scored for src in b})
    print("\n### By source DEM (the same test patches, split by the DEM they come from)\n")
    print("| row | source (patches) | " + " | ".join(h for _, h, _ in BY_SOURCE) + " | real terrain's roughness |")
    print("|---|---|" + "---|" * (len(BY_SOURCE) + 1))
    for label, b in scored:
        for src in sources:
            if src in b:
                m = b[src]
                print(f"| {label} | {src} ({m['rmse_255']['n']}) | "
                      + " | ".join(fmt(m[k], d) if k in m else "" for k, _, d in BY_SOURCE)
                      + f" | {fmt(m['real_roughness'], 4)} |")


def targets(rows, hd) -> None:
    """The issue's targets, each checked against the measured figures of the first row."""
    name, label, s = rows[0]
    m = s["metrics"]
    by = {n: r for n, _, r in rows}
    h = dict((n, x) for n, _, x in hd).get(name)
    out = []

    def check(what, value, ok, goal):
        out.append((what, value, goal, "met" if ok else "**not met**"))

    st = s.get("stage1")
    if st:
        check("stage 1: pixels decoded to their band", f"{st['band_accuracy']:.4f}", st["band_accuracy"] >= 0.97, ">= 0.97")
        low = min(st["per_band_accuracy"])
        check("stage 1: the worst band", f"{low:.4f}", low >= 0.90, ">= 0.90")
        f1 = min(m["s1_ridge_f1"]["mean"], m["s1_valley_f1"]["mean"])
        check("stage 1: ridge and valley F1 (2 px), the lower", f"{f1:.3f}", f1 >= 0.90, ">= 0.90")
    check("RMSE 0..255", f"{m['rmse_255']['mean']:.2f}", m["rmse_255"]["mean"] <= 13, "<= 13")
    check("sketch F1", f"{m['sketch_f1']['mean']:.3f}", m["sketch_f1"]["mean"] >= 0.80, ">= 0.80")
    check("band agreement", f"{m['band_agreement']['mean']:.3f}", m["band_agreement"]["mean"] >= 0.95, ">= 0.95")
    if by.get("paper"):
        ref = by["paper"]["metrics"]["slope_err_deg"]["mean"]
        check("slope error, degrees", f"{m['slope_err_deg']['mean']:.2f}", m["slope_err_deg"]["mean"] <= ref,
              f"<= {ref:.2f} (the paper's model)")
    for stroke in ("ridge", "valley"):
        for rule in ("one_band", "all"):
            k = f"{stroke}_share_{rule}"
            real = m[f"real_{k}"]["mean"]
            check(f"{stroke} obedience ({rule.replace('_', '-')} rule)", f"{m[k]['mean']:.3f}",
                  m[k]["mean"] >= real - 0.03, f">= {real - 0.03:.3f} (real terrain - 0.03)")
    for other, metrics in (("band_blur", ("rmse_255",)), ("contour", ("rmse_255", "sketch_f1", "ridge_share_one_band",
                                                                        "valley_share_one_band")),
                           ("tsynthnet", ("rmse_255", "sketch_f1", "band_agreement"))):
        if other == "tsynthnet" and same_budget_claim():
            continue
        if not by.get(other):
            check(f"ahead of {other}", "not measured", False, "a row of this table")
            continue
        for k in metrics:
            a, b = m[k]["mean"], by[other]["metrics"][k]["mean"]
            note = f" ({by[other]['budget_note']}, not the same budget)" if "budget_note" in by[other] else ""
            check(f"{k} ahead of {other}{note}", f"{a:.3f} vs {b:.3f}", a < b if k.startswith("rmse") else a > b,
                  "lower" if k.startswith("rmse") else "higher")
    claim = same_budget_claim()
    if claim:   # the default model's config against TSynthNet, both at the comparison's budget
        budget = json.loads((claim["folder"] / "table.json").read_text())["budget"]
        for k in ("rmse_255", "sketch_f1", "band_agreement"):
            c = claim[k]
            check(f"{k} ahead of TSynthNet, both at budget {budget:g} (paired difference)",
                  f"{c['mean']:+.3f} [{c['ci_low']:+.3f}, {c['ci_high']:+.3f}]", c["verdict"] == "holds",
                  "below 0" if k.startswith("rmse") else "above 0")
    real = m["real_roughness"]["mean"]
    check("roughness", f"{m['roughness']['mean']:.4f}", abs(m["roughness"]["mean"] / real - 1) <= 0.25,
          f"{0.75 * real:.4f} .. {1.25 * real:.4f} (real +- 25 %)")
    for src, b in sorted(s.get("by_source", {}).items()):   # the same target, each source's patches alone
        real = b["real_roughness"]["mean"]
        check(f"roughness, {src} patches only ({b['roughness']['n']})", f"{b['roughness']['mean']:.4f}",
              abs(b["roughness"]["mean"] / real - 1) <= 0.25, f"{0.75 * real:.4f} .. {1.25 * real:.4f} (real +- 25 %)")
    if h:
        worst_f1 = min(h["cases"].items(), key=lambda kv: kv[1]["sketch_f1"]["mean"])
        worst_ob = min(h["cases"].items(), key=lambda kv: kv[1]["obedience"]["mean"])
        real = h.get("real", {})

        def beside(case, key):   # what the real terrain scores on the same drawings
            return f" (real terrain: {real[case][key]['mean']:.3f})" if case in real else ""

        def drawn(case):   # the same over the kinds the drawings have
            c = h["cases"][case]
            if "drawn_f1" not in c or "drawn_f1" not in real.get(case, {}):
                return ""
            return (f"; over the kinds each drawing has {c['drawn_f1']['mean']:.3f}, real terrain "
                    f"{real[case]['drawn_f1']['mean']:.3f}")
        check(f"hand-drawn sketch F1, worst case ({worst_f1[0]})", f"{worst_f1[1]['sketch_f1']['mean']:.3f}",
              worst_f1[1]["sketch_f1"]["mean"] >= 0.70,
              ">= 0.70" + beside(worst_f1[0], "sketch_f1") + drawn(worst_f1[0]))
        check(f"hand-drawn obedience, worst case ({worst_ob[0]})", f"{worst_ob[1]['obedience']['mean']:.3f}",
              worst_ob[1]["obedience"]["mean"] >= 0.85, ">= 0.85" + beside(worst_ob[0], "obedience"))
        for kind in ("ridge", "valley"):
            one = h["single_strokes"][kind]
            check(f"single {kind}s: pixels passing / contrast", f"{one['pixels_passing']:.3f} / {one['mean_contrast']:.4f}",
                  one["pixels_passing"] >= 0.9 and one["mean_contrast"] >= 0.03, ">= 0.90 / >= 0.03")
    var = [v for v in s.get("variants", []) if v["temperature"] == 1.0]
    if var:
        v = var[0]
        check("variants at T = 1: diversity", f"{v['diversity_rmse01']['mean']:.4f}",
              v["diversity_rmse01"]["mean"] >= 0.05, ">= 0.05")
        check("variants at T = 1: sketch F1", f"{v['sketch_f1']['mean']:.3f}", v["sketch_f1"]["mean"] >= 0.75, ">= 0.75")
        if "band_agreement" in v:
            check("variants at T = 1: band agreement", f"{v['band_agreement']['mean']:.3f}",
                  v["band_agreement"]["mean"] >= 0.9, ">= 0.9")
    it = s.get("interpolation")
    if it:
        check("interpolation: largest step / mean step, uniform g", f"{it['max_over_mean_step']['mean']:.3f}",
              it["max_over_mean_step"]["mean"] <= 1.5, "<= 1.5")
        if "max_over_mean_step_even" in it:
            check("interpolation: largest step / mean step, g spaced for even change (the app's and CLI's)",
                  f"{it['max_over_mean_step_even']['mean']:.3f}", it["max_over_mean_step_even"]["mean"] <= 1.5,
                  "<= 1.5")
        check("interpolation: endpoints exact", f"{it['endpoint_max_abs_error']:.1e}",
              it["endpoint_max_abs_error"] < 1e-4, "< 1e-4")
        if "midway_stroke_ratio" in it:
            check("interpolation: strokes at g = 0.5 / endpoints' mean", f"{it['midway_stroke_ratio']['mean']:.3f}",
                  it["midway_stroke_ratio"]["mean"] >= 0.5, ">= 0.5")
    print(f"\n### The targets of the issue, checked against {label}\n")
    print("| target | measured | goal | |\n|---|---|---|---|")
    for row in out:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
