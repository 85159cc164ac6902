#!/usr/bin/env python3
"""openfoamBrownianMotion.py: the diffusivity that OpenFOAM v1912's BrownianMotion force gives.

A re-implementation, line for line, of BrownianMotionForce<CloudType>::calcCoupled (laminar
branch; src/lagrangian/turbulence/submodels/Thermodynamic/ParticleForces/BrownianMotion/
BrownianMotionForce.C in the overlay under ~/.cache/ipe) inside KinematicParcel's step (the
position advanced with the velocity at the start of the step, then the velocity by the cloud's
integration scheme, Euler (implicit) or analytical, with the Stokes drag of the
Cunningham-corrected sphere): F = f |g| e, f = m sqrt(pi S0 / dt), S0 = 216 mu k T /
(pi^2 d^5 rho_p^2 C_c) (Li & Ahmadi 1992), g one standard normal, e a uniform unit vector; and,
for comparison, the source's commented-out "cubic" variant F_i = f eta_i (three normals).
In still air the mean-square displacement 2 D t of each run (N particles, long t) against
Stokes-Einstein D = k T C_c / (3 pi mu d). Not a run of OpenFOAM: the force exists only for
thermo clouds (makeThermoParcelTurbulenceForces.H; it reads td.Tc()), so a kinematicCloud
cannot select it.

Usage: openfoamBrownianMotion.py [N] [STEPS]   (default 2000 particles, 4000 steps)
"""
import math
import random
import sys

KT = 1.380649e-23 * 293.15
MU, RHO_P, D_P, MFP = 1.81e-5, 1000.0, 100e-9, 6.65e-8


def run(dt_over_tau, scheme, variant, n, steps, rng):
    kn = 2 * MFP / D_P
    cc = 1 + kn * (1.257 + 0.4 * math.exp(-1.1 / kn))
    m = RHO_P * math.pi / 6 * D_P ** 3
    tau = RHO_P * D_P ** 2 * cc / (18 * MU)
    dse = KT * cc / (3 * math.pi * MU * D_P)
    dt = dt_over_tau * tau
    s0 = 216 * MU * KT / (math.pi ** 2 * D_P ** 5 * RHO_P ** 2 * cc)
    f = m * math.sqrt(math.pi * s0 / dt)
    b = 1 / tau
    msd = 0.0
    for _ in range(n):
        x = [0.0, 0.0, 0.0]
        u = [0.0, 0.0, 0.0]
        for _ in range(steps):
            if variant == "spherical":
                th = 2 * math.pi * rng.random()
                z = 2 * rng.random() - 1
                a = math.sqrt(1 - z * z)
                g = abs(rng.gauss(0, 1))
                force = [f * g * a * math.cos(th), f * g * a * math.sin(th), f * g * z]
            else:
                force = [f * rng.gauss(0, 1) for _ in range(3)]
            for i in range(3):
                x[i] += u[i] * dt
                acc = force[i] / m
                if scheme == "Euler":
                    u[i] = (u[i] + dt * acc) / (1 + b * dt)
                else:
                    e = math.exp(-b * dt)
                    u[i] = u[i] * e + acc / b * (1 - e)
        msd += sum(c * c for c in x)
    t = steps * dt
    # the start-from-rest deficit of the OU process, 3 tau: negligible at t >> tau
    return msd / n / (6 * (t - 1.5 * tau if t > 10 * tau else t)) / dse


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 4000
    rng = random.Random(24)
    print("variant,scheme,dt_over_tau,D_over_stokes_einstein,se")
    for variant in ("spherical", "cubic"):
        for scheme in ("Euler", "analytical"):
            for r in (0.1, 10.0):
                st = steps if r > 1 else steps * 10
                ratio = run(r, scheme, variant, n, st if r > 1 else st, rng)
                # MSD of n independent 3-D walks: relative se sqrt(2/(3 n))
                print("%s,%s,%g,%.4f,%.4f" % (variant, scheme, r, ratio, ratio * math.sqrt(2 / (3 * n))))


main()
