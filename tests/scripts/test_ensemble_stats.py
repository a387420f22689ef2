"""Tests of scripts/ensemble_stats.py against closed forms (run by ctest as
Scripts.EnsembleStats through pytest)."""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(HERE, "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
import ensemble_stats as es  # noqa: E402


def test_t_quantiles_match_the_table_and_tend_to_the_normal():
    assert es.t975(1) == 12.706
    assert es.t975(7) == 2.365
    assert abs(es.t975(10000) - 1.960) < 1e-3
    assert es.t975(4) > es.t975(4.5) > es.t975(5)


def test_mean_interval_of_one_to_five():
    m, h, n = es.mean_interval([1.0, 2.0, 3.0, 4.0, 5.0])
    # s = sqrt(2.5), t_{0.975,4} = 2.776: h = 2.776 sqrt(2.5 / 5)
    assert (m, n) == (3.0, 5)
    assert abs(h - 2.776 * math.sqrt(0.5)) < 1e-12
    assert es.mean_interval([4.0])[1] == math.inf


def test_paired_difference_uses_per_seed_differences():
    a = {"1": 1.0, "2": 2.0, "3": 3.0}
    b = {"1": 2.0, "2": 3.1, "3": 3.9}
    est, half, kind = es.difference_interval(a, b)
    assert kind == "paired"
    assert abs(est - 1.0) < 1e-12
    assert abs(half - 4.303 * 0.1 / math.sqrt(3.0)) < 1e-9


def test_welch_with_equal_spreads_has_two_n_minus_two_degrees():
    a = {"1": 1.0, "2": 2.0, "3": 3.0}
    b = {"4": 11.0, "5": 12.0, "6": 13.0}
    est, half, kind = es.difference_interval(a, b)
    # Equal variances 1 and n = 3: se = sqrt(2/3), df = 4.
    assert kind == "welch"
    assert abs(est - 10.0) < 1e-12
    assert abs(half - 2.776 * math.sqrt(2.0 / 3.0)) < 1e-9


def test_verdicts():
    assert es.verdict(1.0, 0.5, "b > a") == "reproduced"
    assert es.verdict(-1.0, 0.5, "b > a") == "refuted"
    assert es.verdict(0.2, 0.5, "b > a") == "within scatter"
    assert es.verdict(-1.0, 0.5, "b < a") == "reproduced"
    assert es.verdict(0.0, 0.0, "b < a") == "within scatter"


def test_a_study_directory_gives_its_verdicts(tmp_path):
    # Six cases: key k = 0 / 1 on seeds 1-3; metric x rises by 1 +- 0.1 with k.
    rows = ["case,status,k,microstructure.seed,x,folder"]
    for i, (k, seed, x) in enumerate([(0, 1, 1.0), (0, 2, 2.0), (0, 3, 3.0),
                                      (1, 1, 2.0), (1, 2, 3.1), (1, 3, 3.9)]):
        folder = f"cases/{i:03d}"
        os.makedirs(tmp_path / folder)
        (tmp_path / folder / "crack.csv").write_text(
            "time,length,tip_x,tip_y\n0,0,nan,nan\n1e-06,%g,0,0\n2e-06,%g,0,0\n" % (x, 2 * x))
        rows.append(f"{i + 1},completed,{k},{seed},{x},{folder}")
    (tmp_path / "results.csv").write_text("\n".join(rows) + "\n")
    (tmp_path / "claims.toml").write_text(
        'group_by = ["k"]\nmetrics = ["x"]\nlength_at_times = [1.5e-6]\n'
        '[[claim]]\ntext = "x rises with k"\nmetric = "x"\na = { k = 0 }\nb = { k = 1 }\nexpect = "b > a"\n'
        '[[claim]]\ntext = "length falls with k"\nmetric = "length_at_1.5us"\na = { k = 0 }\nb = { k = 1 }\n'
        'expect = "b < a"\n')
    subprocess.run([sys.executable, os.path.join(SCRIPTS, "ensemble_stats.py"), str(tmp_path),
                    str(tmp_path / "claims.toml")], check=True)
    text = (tmp_path / "ensemble.md").read_text()
    assert "| x rises with k | - | `x` |" in text
    lines = [l for l in text.splitlines() if l.startswith("| x rises")]
    assert lines[0].endswith("| paired | reproduced |")
    # The length at 1.5 us is the sample at 1 us (= x), which rises: refuted.
    lines = [l for l in text.splitlines() if l.startswith("| length falls")]
    assert lines[0].endswith("| paired | refuted |")
    assert "Tally: 1 refuted, 1 reproduced" in text
