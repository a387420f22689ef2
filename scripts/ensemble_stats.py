#!/usr/bin/env python3
"""Seed-ensemble statistics and verdicts for a pdsim study (theory.md §10).

    scripts/ensemble_stats.py STUDY_DIR CLAIMS.toml [--out FILE]

STUDY_DIR is a study's output directory (results.csv, cases/<n>_<name>/
crack.csv); CLAIMS.toml lists the claims to judge (share/studies/
claims/*.toml).  Writes STUDY_DIR/ensemble.md (or --out): for every group
of cases that differ only in the seed key, the mean and the 95 % Student-t
interval of each metric; then every claim with its verdict:

- "reproduced": the 95 % interval of the difference b - a (paired by seed
  where both groups hold the same seeds, else Welch's) excludes zero on the
  side the claim states;
- "refuted": it excludes zero on the other side;
- "within scatter": it contains zero.

A claim compares one metric between two groups of cases (a and b), or two
metrics of the same cases (metric_a, metric_b).  It is judged once for every value of the keys in its `split_by` (for
example the surface correction), so that a verdict names the correction it
holds for.  Pure Python (no numpy or scipy needed).
"""
import argparse
import csv
import math
import os
import sys
import tomllib

# Two-sided 95 % quantiles of Student's t, t_{0.975, df}, df = 1..30.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
        2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
        2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t975(df):
    """t_{0.975, df}; linear in 1/df between the table's end and the normal 1.960."""
    if df < 1:
        return math.inf
    if df <= 30:
        return T975[int(df) - 1] if df == int(df) else _interp(df)
    return 1.960 + (2.042 - 1.960) * 30.0 / df


def _interp(df):
    lo = int(math.floor(df))
    hi = lo + 1  # df <= 30, so hi <= 30
    w = (1.0 / df - 1.0 / hi) / (1.0 / lo - 1.0 / hi)
    return w * T975[lo - 1] + (1.0 - w) * T975[hi - 1]


def mean_interval(values):
    """(mean, half-width of the 95 % t interval, n); half-width inf for n < 2."""
    n = len(values)
    if n == 0:
        return math.nan, math.inf, 0
    m = sum(values) / n
    if n < 2:
        return m, math.inf, n
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return m, t975(n - 1) * math.sqrt(var / n), n


def difference_interval(a, b):
    """b - a: (estimate, half-width, kind).  a, b: dicts seed -> value.

    Paired (the mean of per-seed differences) when both hold the same seeds,
    else Welch's interval with the Welch-Satterthwaite degrees of freedom."""
    if a and set(a) == set(b):
        d = [b[s] - a[s] for s in sorted(a)]
        m, h, _ = mean_interval(d)
        return m, h, "paired"
    va, vb = list(a.values()), list(b.values())
    ma, _, na = mean_interval(va)
    mb, _, nb = mean_interval(vb)
    if na < 2 or nb < 2:
        return mb - ma, math.inf, "welch"
    sa = sum((v - ma) ** 2 for v in va) / (na - 1) / na
    sb = sum((v - mb) ** 2 for v in vb) / (nb - 1) / nb
    se = math.sqrt(sa + sb)
    if se == 0.0:
        return mb - ma, 0.0, "welch"
    df = (sa + sb) ** 2 / (sa ** 2 / (na - 1) + sb ** 2 / (nb - 1))
    return mb - ma, t975(df) * se, "welch"


def verdict(estimate, half, expect):
    """expect: "b > a" or "b < a"."""
    low, high = estimate - half, estimate + half
    if expect == "b > a":
        return "reproduced" if low > 0 else "refuted" if high < 0 else "within scatter"
    if expect == "b < a":
        return "reproduced" if high < 0 else "refuted" if low > 0 else "within scatter"
    raise ValueError(f"expect must be 'b > a' or 'b < a', not {expect!r}")


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def length_at(crack_csv, t):
    """The crack length in crack.csv at the last sample at or before t (s)."""
    best = None
    with open(crack_csv, newline="") as f:
        for row in csv.DictReader(f):
            tt, ll = number(row["time"]), number(row["length"])
            if tt is not None and ll is not None and tt <= t * (1 + 1e-9):
                best = ll
    return best


def load_rows(study_dir, times):
    with open(os.path.join(study_dir, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("status") == "completed"]
    for r in rows:
        path = os.path.join(study_dir, r.get("folder", ""), "crack.csv")
        for t in times:
            r[f"length_at_{t * 1e6:g}us"] = (length_at(path, t) if os.path.isfile(path) else None)
    return rows


def matches(row, where):
    for k, v in where.items():
        cell = row.get(k)
        if cell is None:
            return False
        want = number(v) if not isinstance(v, str) else None
        got = number(cell)
        if want is not None and got is not None:
            if abs(got - want) > 1e-12 * max(1.0, abs(want)):
                return False
        elif str(cell).strip('"') != str(v):
            return False
    return True


def by_seed(rows, where, metric, seed_key):
    out = {}
    for r in rows:
        if matches(r, where):
            v = number(r.get(metric))
            if v is not None:
                out[r[seed_key]] = v
    return out


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}g}"


def group_table(rows, keys, metrics, seed_key):
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r.get(k, "") for k in keys), []).append(r)
    lines = ["| " + " | ".join(keys + ["seeds"] + metrics) + " |",
             "|" + "---|" * (len(keys) + 1 + len(metrics))]
    for g in sorted(groups):
        members = groups[g]
        cells = list(g) + [str(len({m[seed_key] for m in members}))]
        for metric in metrics:
            vals = [v for v in (number(m.get(metric)) for m in members) if v is not None]
            m, h, n = mean_interval(vals)
            cells.append(f"{fmt(m)} ± {fmt(h, 2)}" if n >= 2 else fmt(m))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def judge(rows, claims, seed_key):
    lines = ["| claim | split | metric | a | b | b - a (95 %) | kind | verdict |", "|---|---|---|---|---|---|---|---|"]
    tally = {}
    for c in claims:
        splits = [{}]
        for key in c.get("split_by", []):
            values = sorted({r.get(key, "") for r in rows})
            splits = [dict(s, **{key: v}) for s in splits for v in values]
        for s in splits:
            where_a = dict(c.get("where", {}), **s, **c["a"])
            where_b = dict(c.get("where", {}), **s, **c["b"])
            metric_a, metric_b = c.get("metric_a", c.get("metric")), c.get("metric_b", c.get("metric"))
            a = by_seed(rows, where_a, metric_a, seed_key)
            b = by_seed(rows, where_b, metric_b, seed_key)
            est, half, kind = difference_interval(a, b)
            v = verdict(est, half, c["expect"]) if a and b else "no data"
            tally[v] = tally.get(v, 0) + 1
            split = ", ".join(f"{k} = {val}" for k, val in s.items()) or "-"
            metric = f"`{metric_a}`" if metric_a == metric_b else f"`{metric_b}` - `{metric_a}`"
            lines.append(f"| {c['text']} | {split} | {metric} | {fmt(sum(a.values()) / len(a)) if a else '-'} "
                         f"(n = {len(a)}) | {fmt(sum(b.values()) / len(b)) if b else '-'} (n = {len(b)}) | "
                         f"{fmt(est)} ± {fmt(half, 2)} | {kind} | {v} |")
    return lines, tally


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study_dir")
    ap.add_argument("claims")
    ap.add_argument("--out")
    args = ap.parse_args(argv)
    with open(args.claims, "rb") as f:
        spec = tomllib.load(f)
    seed_key = spec.get("seed_key", "microstructure.seed")
    times = [t for t in spec.get("length_at_times", [])]
    rows = load_rows(args.study_dir, times)
    if not rows:
        print(f"ensemble_stats: {args.study_dir}/results.csv has no completed case", file=sys.stderr)
        return 2
    metrics = spec.get("metrics", []) + [f"length_at_{t * 1e6:g}us" for t in times]
    table = group_table(rows, spec.get("group_by", []), metrics, seed_key)
    verdicts, tally = judge(rows, spec.get("claim", []), seed_key)
    out = args.out or os.path.join(args.study_dir, "ensemble.md")
    text = [f"# {spec.get('title', 'Seed ensemble')}", "",
            "Generated by `scripts/ensemble_stats.py` from results.csv and the cases' crack.csv; do not edit.",
            "Mean ± half-width of the 95 % Student-t interval over the seeds.", "", *table, "",
            "## Claims", "",
            "reproduced / refuted: the 95 % interval of b - a excludes zero on the claimed / the other side; "
            "within scatter: it contains zero. Paired by seed where a and b hold the same seeds.", "",
            *verdicts, "", "Tally: " + ", ".join(f"{n} {v}" for v, n in sorted(tally.items())), ""]
    tmp = out + ".partial"
    with open(tmp, "w") as f:
        f.write("\n".join(text))
    os.replace(tmp, out)
    print(f"ensemble_stats: wrote {out} ({len(rows)} cases; " + ", ".join(f"{n} {v}" for v, n in sorted(tally.items())) + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
