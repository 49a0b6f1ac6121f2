#!/usr/bin/env python3
"""UTide's harmonic analysis of the NOAA station s08010's training part, the
oracle that tests/integration/diagnose_test.cpp holds the tool's constituent
table against (noaa_s08010_training.json, written by this script).

UTide is not on Debian and PyPI is not reachable from CI, so the answer is
stored. To make it again (Debian's python3-numpy and python3-scipy):

    git clone https://github.com/wesleybowman/UTide /tmp/UTide   # 8fabe12 was used
    /usr/bin/python3 tests/oracles/utide/run_utide_noaa.py /tmp/UTide \
        ../shared/data/noaa_s08010_adcp.json > tests/oracles/utide/noaa_s08010_training.json

The record is read here on its own (speed cm/s and direction towards, degrees
true), not through the tool's reader. The split is the tool's default: the
first 70 % of the samples in time. The constituents are the 38 the tool fits
on that span; UTide is asked for exactly those, with no trend (the tool fits a
mean), nodal corrections, Greenwich phases, ordinary least squares, and both
of its linearised intervals (white and coloured noise). Each constituent is
stored under the tool's name. Beside them, `auto_heldout`: UTide choosing its own
constituents on the training part and judged on the held-out part.
"""
import json
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import utide  # noqa: E402

NAMES = ("M2 K1 S2 O1 N2 M4 K2 P1 Q1 MS4 M6 MN4 S4 2N2 MU2 NU2 L2 T2 J1 OO1 M3 MK3 2MK3 SN4 "
         "MK4 S6 2MS6 2MN6 M8 LDA2 EPS2 R2 MSN2 MM MF MSF SSA SA").split()

raw = json.load(open(sys.argv[2]))
keys = sorted((k for k in raw["s"] if k in raw["d"]), key=float)
unix = np.array([float(k) / 1000 for k in keys])
speed = np.array([raw["s"][k] for k in keys]) / 100.0
towards = np.radians([raw["d"][k] for k in keys])
u, v = speed * np.sin(towards), speed * np.cos(towards)
n_train = int(np.floor(0.7 * len(unix) + 0.5))
lat = float(raw["metadata"]["lat"])
# UTide takes days on Python's datetime ordinal scale (epoch="python"): 1970-01-01 is 719163.
days = unix[:n_train] / 86400.0 + 719163.0
# UTide names the constituent at 2 M2 - K1 (42.927 deg/h) MO3, as M2 + O1: the same frequency and
# the same astronomical argument, so the same column of the fit.
UTIDE_NAME = {"2MK3": "MO3"}

out = {
    "source": "UTide (wesleybowman/UTide @ 8fabe12) solve() on ../shared/data/noaa_s08010_adcp.json",
    "samples": int(n_train),
    "first_unix_s": float(unix[0]),
    "last_unix_s": float(unix[n_train - 1]),
    "options": {"constit": NAMES, "trend": False, "nodal": True, "phase": "Greenwich",
                "method": "ols", "conf_int": "linear", "lat": lat},
    "units": "Lsmaj, Lsmin m/s (Lsmin < 0: clockwise); theta deg counter-clockwise from east, "
             "0-180; g deg Greenwich lag; *_ci the 95 % half-widths",
}
for white in (False, True):
    coef = utide.solve(days, u[:n_train], v[:n_train], lat=lat, constit=[UTIDE_NAME.get(n, n) for n in NAMES], trend=False,
                       nodal=True, phase="Greenwich", method="ols", conf_int="linear",
                       white=white, epoch="python", verbose=False)
    table = {}
    ours = {UTIDE_NAME.get(n, n): n for n in NAMES}
    for i, name in enumerate(coef["name"]):
        table[ours[str(name)]] = {k: float(coef[k][i]) for k in
                            ("Lsmaj", "Lsmin", "theta", "g", "Lsmaj_ci", "Lsmin_ci", "theta_ci",
                             "g_ci", "SNR")}
    out["white" if white else "coloured"] = {"mean_m_s": [float(coef["umean"]),
                                                          float(coef["vmean"])],
                                             "constituents": table}
# UTide's own choice of constituents (constit="auto": Rayleigh over its 146) on the same
# training part, judged by its reconstruction on the held-out 30 %: the held-out error a
# tidal analyst gets from UTide, OLS (Python UTide's default) and robust (MATLAB UTide's).
out["auto_heldout"] = {}
for method in ("ols", "robust"):
    coef = utide.solve(days, u[:n_train], v[:n_train], lat=lat, constit="auto", trend=False,
                       nodal=True, phase="Greenwich", method=method, conf_int="none",
                       epoch="python", verbose=False)
    rec = utide.reconstruct(unix[n_train:] / 86400.0 + 719163.0, coef, epoch="python",
                            verbose=False)
    rms = np.sqrt(np.mean((u[n_train:] - rec.u) ** 2 + (v[n_train:] - rec.v) ** 2))
    out["auto_heldout"][method] = {"constituents": len(coef["name"]), "heldout_rms_m_s": float(rms)}
json.dump(out, sys.stdout, indent=1)
print()
