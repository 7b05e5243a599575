#!/usr/bin/env python3
"""Forces on the top particle of the dislodgement runs, Hele-Shaw eq (9), the
fitted omega and chi, and the dislodgement number eq (27).

Usage: analyseDislodgement.py RUNS_FOLDER RESULTS_FOLDER
  reads RUNS_FOLDER/runs.json and each run's particles.csv and summary.json
  (lbmDem), writes RESULTS_FOLDER/forces.csv, dislodgement.csv, summary.json.

Which velocity and which H enter eq (9) and eq (27): v is the maximum velocity
of the flow (the fastest lattice cell at the end of the run, lbmDem's
finalMaxSpeed_m_s; the paper plots against the "maximum flow velocity"), H the
fracture aperture, the 10 um between the walls. Drag is the x component of the
hydrodynamic force on the top particle (immersed boundary plus the driving
pressure gradient on its volume), lift its y component (away from the bed).

Fits: omega by least squares of F_drag = omega pi mu r^2 v / H through the
origin; chi likewise for F_lift = chi r^3 sqrt(rho mu v^3 / H^3); and, per
pressure difference, the omega and chi that match that run alone. The lift's
power law F_lift ~ v^n is fitted too (eq (9) has n = 3/2; inertial lift on a
particle at a wall in creeping shear flow grows as v^2, Leighton and Acrivos
1985, and vanishes at zero Reynolds number by the reversibility of Stokes flow).

Dislodgement number, eq (27): eps = mu r^2 v / (H F_N), F_N the net force
holding the particle to the bed: F_elect + F_grav - F_lift, with F_elect the
largest DLVO attraction of a sphere on a plate (colloidForces, eq (2)-(3) with
eq (8), Table 5 parameters, separations from the cut-off up) and F_grav its
buoyant weight, eq (10). Hele-Shaw: F_lift from eq (9) with chi (1190, the
paper's Fig 11; 250, Fig 12). From the simulation: mu r^2 v / H replaced by
F_drag / (omega pi) (omega = 60, so that it is eq (27) where the drag follows
eq (9)) and F_lift by the simulated lift.
"""
import csv
import json
import math
import os
import subprocess
import sys

OMEGA_PAPER = 60.0
CHI_PAPER = 1190.0
CHI_FITTED_PAPER = 250.0


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def top_particle_rows(run_folder):
    rows = [r for r in read_csv(os.path.join(run_folder, "particles.csv")) if r["id"] == "0"]
    if not rows:
        sys.exit("analyseDislodgement: %s/particles.csv has no particle 0" % run_folder)
    return rows


def max_dlvo_attraction(params, radius):
    """Largest attractive DLVO force of a sphere on a plate [N], > 0."""
    out = subprocess.run(
        ["colloidForces", "--geometry", "sphere-plate", "--r1", repr(radius),
         "--hamaker", repr(params["hamaker"]), "--debye-length", repr(params["debyeLength"]),
         "--psi1", repr(params["particlePotential"]), "--cutoff", repr(params["cutoff"]),
         "--h-min", repr(params["cutoff"]), "--h-max", "2e-7", "--n", "400"],
        check=True, capture_output=True, text=True).stdout.splitlines()
    forces = [float(line.split(",")[3]) for line in out[1:]]
    return -min(forces)


def fit_through_origin(x, y):
    return sum(a * b for a, b in zip(x, y)) / sum(a * a for a in x)


def power_law_exponent(v, f):
    """n of f ~ v^n by least squares in log-log; None when f changes sign."""
    if len(v) < 2 or min(f) <= 0.0 or max(f) == min(f) == 0.0:
        return None
    pts = [(math.log(a), math.log(b)) for a, b in zip(v, f)]
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    return (sum((p[0] - mx) * (p[1] - my) for p in pts)
            / sum((p[0] - mx) ** 2 for p in pts))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    runs_folder, results = sys.argv[1:]
    os.makedirs(results, exist_ok=True)
    meta = json.load(open(os.path.join(runs_folder, "runs.json")))
    r, H = meta["radius_m"], meta["height_m"]
    rho = meta["fluidDensity"]
    mu = rho * meta["kinematicViscosity"]
    drag_scale = math.pi * mu * r * r / H  # F_drag = omega drag_scale v
    lift_scale = r ** 3 * math.sqrt(rho * mu / H ** 3)  # F_lift = chi lift_scale v^1.5
    f_grav = 4.0 / 3.0 * math.pi * r ** 3 * (meta["particleDensity"] - rho) * meta["gravity"]
    f_elect = max_dlvo_attraction(meta["dlvo"], r)

    rows = []
    for run in meta["runs"]:
        folder = os.path.join(runs_folder, run["name"])
        summary = json.load(open(os.path.join(folder, "summary.json")))
        if not summary.get("completed"):
            sys.exit("analyseDislodgement: %s did not complete: %s"
                     % (run["name"], summary.get("failure")))
        top = top_particle_rows(folder)
        last = top[-1]
        row = dict(run)
        row["time_s"] = float(last["time_s"])
        row["maxVelocity_m_s"] = summary["finalMaxSpeed_m_s"]
        row["drag_N"] = float(last["fhx_N"])
        row["lift_N"] = float(last["fhy_N"])
        row["topVelocity_m_s"] = float(last["vx_m_s"])
        # Steadiness of the fixed runs: the change of the drag over the last
        # fifth of the run, relative
        ref = top[int(0.8 * (len(top) - 1))]
        row["dragChangeLastFifth"] = abs(row["drag_N"] - float(ref["fhx_N"])) / abs(row["drag_N"])
        row["MLUPS"] = summary["MLUPS"]
        row["wallTime_s"] = summary["wallTime_s"]
        rows.append(row)

    # Numbers only (topFixed 1/0): the CSV is for plotting tools
    for row in rows:
        row["topFixed"] = int(row["topFixed"])
    fields = ["pressureDifference_Pa", "topFixed", "tau", "cellsPerDiameter", "time_s",
              "maxVelocity_m_s", "drag_N", "lift_N", "topVelocity_m_s", "dragChangeLastFifth",
              "omega", "chi", "MLUPS", "wallTime_s"]
    for row in rows:
        row["omega"] = row["drag_N"] / (drag_scale * row["maxVelocity_m_s"])
        row["chi"] = row["lift_N"] / (lift_scale * row["maxVelocity_m_s"] ** 1.5)
    with open(os.path.join(results, "forces.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        w.writerows(rows)

    def series(fixed, tau, cpd=8):
        return sorted((x for x in rows if x["topFixed"] == fixed and x["tau"] == tau
                       and x["cellsPerDiameter"] == cpd),
                      key=lambda x: x["pressureDifference_Pa"])

    def fits(sel):
        v = [x["maxVelocity_m_s"] for x in sel]
        return {"omega": fit_through_origin(v, [x["drag_N"] / drag_scale for x in sel]),
                "chi": fit_through_origin([a ** 1.5 for a in v],
                                          [x["lift_N"] / lift_scale for x in sel]),
                "liftExponent": power_law_exponent(v, [x["lift_N"] for x in sel]),
                "dragExponent": power_law_exponent(v, [x["drag_N"] for x in sel])}

    def eps_hele_shaw(v, chi):
        fn = f_elect + f_grav - chi * lift_scale * v ** 1.5
        return mu * r * r * v / (H * fn) if fn > 0 else float("inf")

    def eps_simulated(x):
        fn = f_elect + f_grav - x["lift_N"]
        return x["drag_N"] / (OMEGA_PAPER * math.pi * fn) if fn > 0 else float("inf")

    taus = sorted({x["tau"] for x in rows})
    main_tau = min(taus)
    dis_rows = []
    for tau in taus:
        for fixed in (True, False):
            for x in series(fixed, tau):
                v = x["maxVelocity_m_s"]
                dis_rows.append({"tau": tau, "topFixed": int(fixed),
                                 "pressureDifference_Pa": x["pressureDifference_Pa"],
                                 "maxVelocity_m_s": v,
                                 "epsSimulated": eps_simulated(x),
                                 "epsHeleShawChi1190": eps_hele_shaw(v, CHI_PAPER),
                                 "epsHeleShawChi250": eps_hele_shaw(v, CHI_FITTED_PAPER),
                                 "dragHeleShawOmega60_N": OMEGA_PAPER * drag_scale * v,
                                 "liftHeleShawChi1190_N": CHI_PAPER * lift_scale * v ** 1.5,
                                 "liftHeleShawChi250_N": CHI_FITTED_PAPER * lift_scale * v ** 1.5})
    with open(os.path.join(results, "dislodgement.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(dis_rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(dis_rows)

    summary = {
        "description": "dislodgement test (paper 4.1): forces on the top particle; v = maximum "
                       "flow velocity, H = %g m (wall to wall)" % H,
        "defaultTau": main_tau,
        "F_elect_N": f_elect, "F_grav_N": f_grav,
        "fits": {}, "perPressureDifference": [],
    }
    for tau in taus:
        for fixed in (True, False):
            sel = series(fixed, tau)
            if sel:
                summary["fits"]["%s_tau%g" % ("fixed" if fixed else "free", tau)] = fits(sel)
    for x in series(True, main_tau):
        dp = x["pressureDifference_Pa"]
        free = [y for y in series(False, main_tau) if y["pressureDifference_Pa"] == dp]
        paper_tau = [y for y in series(True, 1.0) if y["pressureDifference_Pa"] == dp]
        entry = {"pressureDifference_Pa": dp, "maxVelocity_m_s": x["maxVelocity_m_s"],
                 "fixed": {"drag_N": x["drag_N"], "lift_N": x["lift_N"],
                           "omega": x["omega"], "chi": x["chi"],
                           "dragChangeLastFifth": x["dragChangeLastFifth"]}}
        if free:
            y = free[0]
            entry["free"] = {"time_s": y["time_s"], "maxVelocity_m_s": y["maxVelocity_m_s"],
                             "drag_N": y["drag_N"], "lift_N": y["lift_N"],
                             "omega": y["omega"], "chi": y["chi"],
                             "particleVelocity_m_s": y["topVelocity_m_s"]}
        if paper_tau and main_tau != 1.0:
            y = paper_tau[0]
            entry["fixedTau1"] = {"maxVelocity_m_s": y["maxVelocity_m_s"], "drag_N": y["drag_N"],
                                  "lift_N": y["lift_N"], "omega": y["omega"], "chi": y["chi"]}
        summary["perPressureDifference"].append(entry)
    fine = [x for x in rows if x["cellsPerDiameter"] == 16]
    for x in fine:
        coarse = [y for y in series(True, x["tau"]) if
                  y["pressureDifference_Pa"] == x["pressureDifference_Pa"]]
        if coarse:
            c = coarse[0]
            summary["gridCheck"] = {
                "pressureDifference_Pa": x["pressureDifference_Pa"], "tau": x["tau"],
                "drag16_N": x["drag_N"], "drag8_N": c["drag_N"],
                "dragRelativeDifference": c["drag_N"] / x["drag_N"] - 1.0,
                "lift16_N": x["lift_N"], "lift8_N": c["lift_N"],
                "maxVelocity16_m_s": x["maxVelocity_m_s"], "maxVelocity8_m_s": c["maxVelocity_m_s"]}
    summary["coupledMLUPS"] = {x["name"]: x["MLUPS"] for x in rows}
    with open(os.path.join(results, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    for key, fit in summary["fits"].items():
        line = "  %-14s omega = %7.2f  chi = %9.3g" % (key, fit["omega"], fit["chi"])
        for name in ("drag", "lift"):
            n = fit[name + "Exponent"]
            line += "  %s ~ v^%.3f" % (name, n) if n is not None else "  %s changes sign" % name
        print(line)
    if "gridCheck" in summary:
        g = summary["gridCheck"]
        print("  grid check (dP = %g Pa): drag at 8 cells per diameter %+.2f%% from 16"
              % (g["pressureDifference_Pa"], 100 * g["dragRelativeDifference"]))


if __name__ == "__main__":
    main()
