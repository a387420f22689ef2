#!/usr/bin/env bash
# Regenerates docs/results/dynamic/ for paper sections 4.3 and 5.2 (the
# alpha-Fe polycrystals): the three studies, the time-step check, the s41
# static study (the static side of "m matters more in statics") and the
# crack-path comparison tables.
#
#   scripts/dynamic_studies_s43_s52.sh [BUILD_DIR]        (default build-dyn43)
#
# Environment: THREADS (default 1: the studies were run on a shared 2-core
# machine), SKIP_RUNS=1 only redoes the tables from the case folders already
# under docs/results/dynamic/ (their VTK frames must still be there).
# Cost on that machine: see docs/results/dynamic/sections/s43_s52.md.
# What is committed: report.md, results.csv, study.toml, plots/*.png, the
# contact sheet, each case's damage.png, summary.json and crack.csv; the VTK
# frames (needed by the path comparison only) are not.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-dyn43}
PDSIM=$BUILD/bin/pdsim
THREADS=${THREADS:-1}
OUT=docs/results/dynamic
mkdir -p "$OUT"

if [[ "${SKIP_RUNS:-0}" != 1 ]]; then
  [[ -x $PDSIM ]] || { echo "no $PDSIM: build it first (cmake -S . -B $BUILD -DCMAKE_BUILD_TYPE=Release && cmake --build $BUILD -j2)" >&2; exit 2; }
  for s in s43_convergence s52_anisotropy bb_vs_osb_s43; do
    start=$(date +%s)
    # exit 1 (some case failed) still writes the table and the report
    "$PDSIM" study "share/studies/$s.toml" --out "$OUT/$s" --threads "$THREADS" --resume || [[ $? == 1 ]]
    echo "$s: $(( $(date +%s) - start )) s wall" | tee -a "$OUT/$s/wall_time.txt"
  done
  # Time-step check: the s43 base case (GBC 1) at the paper's 1 ns x 3000
  # steps against the studies' 5 ns x 600.
  for dt in 1 5; do
    steps=$(( 3000 / dt ))
    d=$OUT/s43_dt_check/dt_${dt}ns
    grep -qs '"status": "completed"' "$d/summary.json" && continue   # done before
    "$PDSIM" run share/scenes/paper/s43_fe_poly_dynamic.toml --threads "$THREADS" --quiet \
      --set solver.dt=${dt}.0e-9 --set solver.steps=$steps --set output.every=0 \
      --set 'output.fields=["damage","grain"]' --out "$d"
  done
  # The static side of "m matters more in statics" (paper 4.1, Fig. 4): the
  # s41 study against FEM, a few seconds (also in docs/results/static/).
  "$PDSIM" study share/studies/s41_convergence.toml --out "$OUT/s41_static_reference" --threads "$THREADS" --resume || [[ $? == 1 ]]
fi

# Crack-path comparison: cracked points (damage >= 0.4) of each case's final
# frame binned onto one 0.1 mm grid (the coarsest lattice); for two cases,
# the Jaccard distance of the binned sets and the mean symmetric distance
# between them.  Pure Python (no numpy on the machine the studies ran on).
python3 - "$OUT" <<'PY'
import csv, glob, json, math, os, re, struct, sys

out = sys.argv[1]
BIN = 1.0e-4          # 0.1 mm
X0 = Y0 = -2.5e-3     # the plate is [-2.5, 2.5] mm square

def read_vtu(path):
    data = open(path, 'rb').read()
    head, _, raw = data.partition(b'<AppendedData encoding="raw">')
    raw = raw[raw.index(b'_') + 1:]
    header = re.search(rb'header_type="(\w+)"', head).group(1)
    hsize = 8 if header == b'UInt64' else 4
    arrays = {}
    for m in re.finditer(rb'<DataArray type="(\w+)" Name="(\w+)"(?: NumberOfComponents="(\d+)")? format="appended"[^>]*offset="(\d+)"', head):
        kind, name, comps, off = m.group(1).decode(), m.group(2).decode(), int(m.group(3) or 1), int(m.group(4))
        if name not in ('damage', 'grain', 'orientation_deg', 'Points'):
            continue
        n = struct.unpack_from('<Q' if hsize == 8 else '<I', raw, off)[0]
        fmt = {'Float64': 'd', 'Int32': 'i'}[kind]
        arrays[name] = struct.unpack_from('<%d%s' % (n // struct.calcsize(fmt), fmt), raw, off + hsize)
    return arrays

_frames = {}

def final_frame(case_dir):
    """The arrays of a case's last VTK frame (None without frames)."""
    if case_dir not in _frames:
        frames = sorted(glob.glob(os.path.join(case_dir, '*.vtu')))
        _frames[case_dir] = read_vtu(frames[-1]) if frames else None
    return _frames[case_dir]

def lattice_index(a):
    """Spacing and {(i, j): point} of a frame; points sit at cell centres,
    (x - x0) / dx = i + 1/2, so the floor is exact."""
    pts, n = a['Points'], len(a['damage'])
    xs = sorted({round(pts[3 * k], 9) for k in range(n)})
    dx = min(b - a_ for a_, b in zip(xs, xs[1:]))
    return dx, {(int((pts[3 * k] - X0) / dx), int((pts[3 * k + 1] - Y0) / dx)): k for k in range(n)}

def cracked_bins(case_dir):
    a = final_frame(case_dir)
    if a is None:
        return None
    pts, dmg = a['Points'], a['damage']
    bins = set()
    for k, d in enumerate(dmg):
        if d >= 0.4:
            x, y = pts[3 * k], pts[3 * k + 1]
            bins.add((int((x - X0) // BIN), int((y - Y0) // BIN)))
    return bins

def mean_distance(a, b):
    if not a or not b:
        return float('nan')
    bl = list(b)
    s = 0.0
    for (i, j) in a:
        s += min((i - p) ** 2 + (j - q) ** 2 for (p, q) in bl)
    return math.sqrt(s / len(a)) * BIN * 1e3  # mm (rms distance)

def compare(a, b):
    u = len(a | b)
    jac = 1.0 - len(a & b) / u if u else 0.0
    d = 0.5 * (mean_distance(a, b) + mean_distance(b, a))
    return jac, d

def components(bins):
    """Connected groups of cracked bins (8-neighbours)."""
    left, groups = set(bins), []
    while left:
        stack, group = [left.pop()], set()
        while stack:
            i, j = stack.pop()
            group.add((i, j))
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    q = (i + di, j + dj)
                    if q in left:
                        left.remove(q)
                        stack.append(q)
        groups.append(group)
    return groups

def at_precrack(b):
    """A bin on a pre-crack (x = 0, |y| from 2.1 to 2.5 mm), one bin of slack."""
    x, y = (b[0] + 0.5) * BIN + X0, (b[1] + 0.5) * BIN + Y0
    return abs(x) < 1.6 * BIN and abs(y) > 2.1e-3 - 1.6 * BIN

def shape_metrics(bins):
    """Cracked area (bins), separate pieces, bins of the pieces that do not
    reach a pre-crack (microcracks), and the mean |x| of the cracked bins
    (mm): 0 for a straight crack along the centre line x = 0."""
    if not bins:
        return 0, 0, 0, float('nan')
    g = components(bins)
    off = sum(len(c) for c in g if not any(at_precrack(b) for b in c))
    mean_x = sum(abs((i + 0.5) * BIN + X0) for (i, j) in bins) / len(bins) * 1e3
    return len(bins), len(g), off, mean_x

def misorientation(case_dir):
    """Grain-boundary misorientation (cubic: |o1 - o2| folded into [0, 45]
    deg) averaged over all neighbouring point pairs of two grains, and over
    those pairs whose two points are both cracked (damage >= 0.4).  Needs
    the orientation_deg field in the frame."""
    a = final_frame(case_dir)
    if a is None or 'orientation_deg' not in a:
        return None
    dmg, grain, ori = a['damage'], a['grain'], a['orientation_deg']
    dx, at = lattice_index(a)
    all_s = all_n = cr_s = cr_n = 0
    for (i, j), k in at.items():
        for q in ((i + 1, j), (i, j + 1)):
            l = at.get(q)
            if l is None or grain[k] == grain[l]:
                continue
            d = abs(ori[k] - ori[l]) % 90.0
            t = min(d, 90.0 - d)
            all_s += t
            all_n += 1
            if dmg[k] >= 0.4 and dmg[l] >= 0.4:
                cr_s += t
                cr_n += 1
    return (all_s / all_n if all_n else float('nan'), cr_s / cr_n if cr_n else float('nan'), all_n, cr_n)

def damaged_share(case_dir):
    """Share of the points with damage >= 0.1 (cracked or not): diffuse damage."""
    a = final_frame(case_dir)
    if a is None:
        return float('nan')
    d = a['damage']
    return sum(1 for v in d if v >= 0.1) / len(d)

def time_to_length(case_dir, length):
    path = os.path.join(case_dir, 'crack.csv')
    if not os.path.exists(path):
        return float('nan')
    for r in csv.DictReader(open(path)):
        if float(r['length']) >= length:
            return float(r['time'])
    return float('nan')

def case_table(study, label_keys):
    rows = rows_of(study)
    if not rows:
        return []
    t = ['| ' + ' | '.join(label_keys) + ' | initiation (us) | t at 1 mm (us) | length (mm) | speed (m/s) | '
         'intergranular | broken bonds | cracked bins | pieces | microcrack bins | mean abs(x) (mm) | damage >= 0.1 (%) |',
         '|' + '---|' * (len(label_keys) + 11)]
    for r in rows:
        d = os.path.join(out, study, r['folder'])
        b = cracked_bins(d)
        area, pieces, off, mx = shape_metrics(b) if b is not None else (0, 0, 0, float('nan'))
        ini = r.get('crack.initiation_time') or 'nan'
        summ = json.load(open(os.path.join(d, 'summary.json'))) if os.path.exists(os.path.join(d, 'summary.json')) else {}
        bb = summ.get('crack', {}).get('broken_bonds', '')
        t.append('| ' + ' | '.join(r.get(k, '') for k in label_keys) + ' | %.3f | %.3f | %.3f | %.0f | %.3f | %s | %d | %d | %d | %.3f | %.1f |' % (
            float(ini) * 1e6, time_to_length(d, 1.0e-3) * 1e6, float(r.get('crack.length') or 'nan') * 1e3,
            float(r.get('crack.average_speed') or 'nan'), float(r.get('crack.intergranular_fraction') or 'nan'),
            bb, area, pieces, off, mx, 100.0 * damaged_share(d)))
    return t + ['']

def rows_of(study):
    path = os.path.join(out, study, 'results.csv')
    if not os.path.exists(path):
        return []
    return list(csv.DictReader(open(path)))

lines = ['# Crack-path differences between cases (scripts/dynamic_studies_s43_s52.sh)', '',
         'Cracked points (damage >= 0.4) of the final frame, binned onto one 0.1 mm grid.',
         '"jaccard": 1 - |A and B| / |A or B| of the cracked bins (0: the same bins, 1: none shared);',
         '"rms distance": the rms distance from each cracked bin of one case to the nearest of the',
         'other, averaged both ways, in mm (0.1 mm = one bin).', '']

lines += ['"pieces": connected groups of cracked bins (8-neighbours); "microcrack bins": cracked bins of the',
          'pieces that do not reach a pre-crack; "mean abs(x)": mean distance of the cracked bins from the centre line',
          'x = 0 (0 for a straight crack between the pre-cracks); "t at 1 mm": first time crack.length >= 1 mm;',
          '"damage >= 0.1": share of the points with any marked damage, cracked or not (diffuse damage).', '']
for study, keys in (('s43_convergence', ['scene.name', 'lattice.spacing', 'lattice.horizon_factor']),
                    ('s52_anisotropy', ['scene.name', 'microstructure.grain_boundary_coefficient']),
                    ('bb_vs_osb_s43', ['material.type', 'microstructure.grain_boundary_coefficient'])):
    t = case_table(study, keys)
    if t:
        lines += ['## %s: every case' % study, ''] + t

# s43 convergence: each series, consecutive refinements and against the finest.
rows = rows_of('s43_convergence')
series = {}
for r in rows:
    series.setdefault(r['scene.name'], []).append(r)
table = []
if rows:
    lines += ['## s43_convergence', '',
              '| series | from dx (um) | to dx (um) | jaccard | rms distance (mm) | to finest: jaccard | to finest: rms (mm) |',
              '|---|---|---|---|---|---|---|']
    for name, rs in series.items():
        bins = [cracked_bins(os.path.join(out, 's43_convergence', r['folder'])) for r in rs]
        for k in range(len(rs) - 1):
            if bins[k] is None or bins[k + 1] is None:
                continue
            j, d = compare(bins[k], bins[k + 1])
            jf, df = compare(bins[k], bins[-1])
            lines.append('| %s | %.1f | %.1f | %.3f | %.3f | %.3f | %.3f |' % (
                name, float(rs[k]['lattice.spacing']) * 1e6, float(rs[k + 1]['lattice.spacing']) * 1e6, j, d, jf, df))
            table.append({'series': name, 'from_dx': rs[k]['lattice.spacing'], 'to_dx': rs[k + 1]['lattice.spacing'],
                          'jaccard': j, 'rms_mm': d, 'jaccard_to_finest': jf, 'rms_to_finest_mm': df})
    lines.append('')

# s52: low against high anisotropy, same grains and GBC.
rows = rows_of('s52_anisotropy')
if rows:
    lines += ['## s52_anisotropy: [-10, 10] against [-45, 45] deg', '',
              '| grains | GBC | jaccard | rms distance (mm) | cracked bins high / low |', '|---|---|---|---|---|']
    by = {(r['microstructure.grains'], r['microstructure.grain_boundary_coefficient'], r['microstructure.orientation_range_deg']): r for r in rows}
    for (g, gbc, rng), r in sorted(by.items()):
        if '-45' not in rng:
            continue
        lo = [v for (g2, b2, r2), v in by.items() if g2 == g and b2 == gbc and '-10' in r2]
        if not lo:
            continue
        a = cracked_bins(os.path.join(out, 's52_anisotropy', r['folder']))
        b = cracked_bins(os.path.join(out, 's52_anisotropy', lo[0]['folder']))
        if a is None or b is None:
            continue
        j, d = compare(a, b)
        lines.append('| %s | %s | %.3f | %.3f | %d / %d |' % (g, gbc, j, d, len(a), len(b)))
    lines.append('')

# Do cracks follow the boundaries of larger misorientation (section 5.2)?
if rows:
    lines += ['## s52_anisotropy: misorientation of the cracked grain boundaries', '',
              'Boundary pairs: neighbouring lattice points (right, top) of two grains.  Misorientation',
              '|o1 - o2| folded by the cubic symmetry into [0, 45] deg.', '',
              '| case | GBC | mean misorientation, all boundary pairs (deg) | cracked boundary pairs (deg) | pairs all / cracked |',
              '|---|---|---|---|---|']
    for r in rows:
        m = misorientation(os.path.join(out, 's52_anisotropy', r['folder']))
        if m is None:
            continue
        lines.append('| %s | %s | %.2f | %.2f | %d / %d |' % (r['scene.name'], r['microstructure.grain_boundary_coefficient'], m[0], m[1], m[2], m[3]))
    lines.append('')

# BB against OSB at each GBC.
rows = rows_of('bb_vs_osb_s43')
if rows:
    lines += ['## bb_vs_osb_s43: bb_cubic against osb_cubic', '',
              '| GBC | jaccard | rms distance (mm) | cracked bins OSB / BB |', '|---|---|---|---|']
    by = {(r['material.type'], r['microstructure.grain_boundary_coefficient']): r for r in rows}
    for gbc in sorted({k[1] for k in by}, key=float):
        if ('osb_cubic', gbc) in by and ('bb_cubic', gbc) in by:
            a = cracked_bins(os.path.join(out, 'bb_vs_osb_s43', by[('osb_cubic', gbc)]['folder']))
            b = cracked_bins(os.path.join(out, 'bb_vs_osb_s43', by[('bb_cubic', gbc)]['folder']))
            if a is None or b is None:
                continue
            j, d = compare(a, b)
            lines.append('| %s | %.3f | %.3f | %d / %d |' % (gbc, j, d, len(a), len(b)))
    lines.append('')

# The time-step check.
dirs = [os.path.join(out, 's43_dt_check', 'dt_%dns' % k) for k in (1, 5)]
if all(os.path.exists(os.path.join(d, 'summary.json')) for d in dirs):
    lines += ['## s43_dt_check: 1 ns x 3000 steps against 5 ns x 600 (GBC 1, 100 x 100, m = 6)', '',
              '| dt | initiation (us) | length (mm) | average speed (m/s) | intergranular | broken bonds | wall (s) |',
              '|---|---|---|---|---|---|---|']
    for k, d in zip((1, 5), dirs):
        s = json.load(open(os.path.join(d, 'summary.json')))
        c = s['crack']
        lines.append('| %d ns | %.3f | %.3f | %.0f | %.3f | %s | %.0f |' % (
            k, c['initiation_time'] * 1e6, c['length'] * 1e3, c['average_speed'], c['intergranular_fraction'],
            c.get('broken_bonds', ''), s['wall_seconds']))
    a, b = cracked_bins(dirs[0]), cracked_bins(dirs[1])
    if a is not None and b is not None:
        j, d = compare(a, b)
        lines += ['', 'Paths: jaccard %.3f, rms distance %.3f mm.' % (j, d)]
    lines.append('')

# Pictures like the top rows of the paper's Figs. 9-14 and 21-23: the grains
# coloured by orientation where the frame has it (s52: blue -45 deg, white 0,
# red +45 deg, the same scale for every case, so a [-10, 10] plate looks
# pale), else in arbitrary pale colours (s43, bb_vs_osb); boundaries grey,
# cracked points (damage >= 0.4) black.  One grains_cracks.png per case (SIZE px
# square) and grains_cracks_sheet.png per study, its cells laid out as the
# study's damage sheet (rows and columns in order of appearance).
import zlib

SIZE, GAP = 240, 12

def write_png(path, w, h, rows):
    raw = b''.join(b'\x00' + bytes(r) for r in rows)
    def chunk(t, d):
        c = struct.pack('>I', len(d)) + t + d
        return c + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    open(path, 'wb').write(png)

def colour(o):
    t = max(-1.0, min(1.0, o / 45.0))
    if t < 0:
        return (int(255 * (1 + t) + 40 * -t), int(255 * (1 + t) + 90 * -t), 255)
    return (255, int(255 * (1 - t) + 60 * t), int(255 * (1 - t) + 50 * t))

def grains_picture(case_dir):
    a = final_frame(case_dir)
    if a is None or 'grain' not in a:
        return None
    dmg, grain = a['damage'], a['grain']
    ori = a.get('orientation_deg')
    def pastel(g):  # frames without orientations: grains in arbitrary pale colours
        h = (g * 2654435761) & 0xffffff
        return (150 + (h & 0xff) * 105 // 255, 150 + ((h >> 8) & 0xff) * 105 // 255, 150 + ((h >> 16) & 0xff) * 105 // 255)
    dx, at = lattice_index(a)
    n = int(round(5.0e-3 / dx))
    img = []
    for py in range(SIZE):
        j = n - 1 - py * n // SIZE
        row = []
        for px in range(SIZE):
            i = px * n // SIZE
            k = at.get((i, j))
            if k is None:
                row += (255, 255, 255)
            elif dmg[k] >= 0.4:
                row += (0, 0, 0)
            else:
                edge = any(at.get(q) is not None and grain[at[q]] != grain[k] for q in ((i + 1, j), (i, j + 1)))
                row += (120, 120, 120) if edge else (colour(ori[k]) if ori is not None else pastel(grain[k]))
        img.append(row)
    write_png(os.path.join(case_dir, 'grains_cracks.png'), SIZE, SIZE, img)
    return img

def grains_sheet(study, row_key, col_key):
    rows = rows_of(study)
    if not rows:
        return
    rv, cv = [], []
    for r in rows:
        if r[row_key] not in rv: rv.append(r[row_key])
        if r[col_key] not in cv: cv.append(r[col_key])
    W = len(cv) * (SIZE + GAP) + GAP
    H = len(rv) * (SIZE + GAP) + GAP
    sheet = [[255] * (3 * W) for _ in range(H)]
    for r in rows:
        img = grains_picture(os.path.join(out, study, r['folder']))
        if img is None:
            continue
        y0 = GAP + rv.index(r[row_key]) * (SIZE + GAP)
        x0 = GAP + cv.index(r[col_key]) * (SIZE + GAP)
        for y in range(SIZE):
            sheet[y0 + y][3 * x0:3 * (x0 + SIZE)] = img[y]
    write_png(os.path.join(out, study, 'grains_cracks_sheet.png'), W, H, sheet)
    lines.extend(['## %s: grains_cracks_sheet.png' % study, '',
                  'Rows (%s): %s.  Columns (%s): %s.' % (row_key, '; '.join(rv), col_key, '; '.join(cv)), ''])

grains_sheet('s43_convergence', 'scene.name', 'lattice.spacing')
grains_sheet('s52_anisotropy', 'microstructure.grain_boundary_coefficient', 'scene.name')
grains_sheet('bb_vs_osb_s43', 'material.type', 'microstructure.grain_boundary_coefficient')

open(os.path.join(out, 's43_s52_path_comparison.md'), 'w').write('\n'.join(lines) + '\n')
print('\n'.join(lines))
PY
