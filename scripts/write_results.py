"""Assemble the figures of ``docs/results.md`` from the files in ``results/`` (never typed).

    python scripts/write_results.py > figures.md
"""

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "results"
KEYS = ("mse_255", "mse_paper", "rmse_m", "mae_m", "slope_err_deg", "ssim", "sketch_f1", "band_agreement")


def fmt(s, digits=2):
    return f"{s['mean']:.{digits}f} [{s['ci_low']:.{digits}f}, {s['ci_high']:.{digits}f}]"


def main():
    shipped = json.loads((ROOT / "shipped" / "summary.json").read_text())
    print("### The shipped model on the test split\n")
    print("| subset | patches | " + " | ".join(KEYS) + " |")
    print("|---|---|" + "---|" * len(KEYS))
    rows = [("all", shipped["metrics"])] + list(shipped["by_source"].items())
    for name, m in rows:
        print(f"| {name} | {m['mse_255']['n']} | " + " | ".join(fmt(m[k], 3 if k in ('ssim', 'sketch_f1', 'band_agreement') else 2) for k in KEYS) + " |")
    print("\n### Variants (12 test maps, 4 variants each)\n")
    print("| temperature | diversity (mean pairwise RMSE, 0..1 heights) | sketch F1 |\n|---|---|---|")
    for v in shipped["variants"]:
        print(f"| {v['temperature']} | {fmt(v['diversity_rmse01'], 4)} | {fmt(v['sketch_f1'], 3)} |")
    it = shipped["interpolation"]
    print(f"\n### Interpolation ({it['pairs']} pairs, {it['steps']} steps)\n")
    print(f"Largest step over mean step: {fmt(it['max_over_mean_step'], 3)} (1 = perfectly even); "
          f"largest endpoint difference from decode(mu): {it['endpoint_max_abs_error']:.2e}.\n")
    cmp_ = ROOT / "compare" / "table.md"
    if cmp_.exists():
        t = json.loads((ROOT / "compare" / "table.json").read_text())
        print(f"### The comparison (budget {t['budget']} of `{t['base_config']}`, {t['test_patches']} test patches)\n")
        print(cmp_.read_text())


if __name__ == "__main__":
    main()
