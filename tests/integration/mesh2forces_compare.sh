#!/usr/bin/env bash
# mesh2forces --compare and --radiation (issue 13): both settings in one run,
# the radiation matrices and A(inf) as JSON, and bad values refused with 2.
set -euo pipefail
m2f=$1
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$m2f" builtin:remus100_hull --omega 2 --heading 90 --compare --radiation --json --quiet >"$out"
/usr/bin/python3 - "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["corrections"] == "3d", d["corrections"]
assert d["compare"]["corrections"] == "none"
ours = {m["mode"]: m for m in d["modes"]}
strips = {m["mode"]: m for m in d["compare"]["points"][0]["modes"]}
# Strips alone put 4-9 % too much diffraction on this hull; the 3-D
# corrections take it off, and leave the Froude-Krylov sway and heave alone.
for mode in ("sway", "heave"):
    a, b = ours[mode]["diffraction"]["amplitude"], strips[mode]["diffraction"]["amplitude"]
    assert b > 1.03 * a, (mode, a, b)
    assert ours[mode]["froude_krylov"] == strips[mode]["froude_krylov"], mode
rad = d["radiation"]
p = rad["points"][0]
assert p["omega_rad_s"] == 2
for key in ("added_mass", "damping"):
    mat = p[key]
    assert len(mat) == 6 and all(len(r) == 6 for r in mat), key
    assert all(abs(mat[i][j] - mat[j][i]) <= 1e-9 * abs(mat[2][2]) for i in range(6) for j in range(6)), key
ainf = rad["added_mass_infinite"]
assert abs(ainf[2][2] - p["added_mass"][2][2]) < 1e-9 * ainf[2][2]
assert 29.0 < ainf[2][2] < 30.5, ainf[2][2]   # the BEM: 29.9 kg
assert p["damping"][2][2] > 0
print("mesh2forces --compare --radiation: ok")
PY
if "$m2f" builtin:remus100_hull --corrections sometimes --quiet >/dev/null 2>&1; then
  echo "--corrections sometimes was accepted" >&2; exit 1
else
  rc=$?; [ "$rc" -eq 2 ] || { echo "--corrections sometimes: exit $rc, not 2" >&2; exit 1; }
fi
"$m2f" builtin:remus100_hull --corrections none --radiation --quiet | grep -q "added mass A(inf)"
