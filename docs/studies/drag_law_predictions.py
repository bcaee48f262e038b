#!/usr/bin/env python3
"""What a drag law itself predicts, for the settling and minimum-fluidization studies.

Independent values for docs/studies/settling.md and docs/studies/min_fluidization.md: this script
does not call hotbed. The drag law is Beetstra et al. (2007) in hotbed's canonical normalisation
F = F_d / (3 pi mu d eps |u - v|), Re = rho_g d eps |u - v| / mu (docs/closures.md); Ergun (1952)
is the classic packed-bed equation.

terminal: one sphere in quiescent fluid falls at the w where drag balances gravity less buoyancy,
    3 pi mu d eps F(eps, Re) w = (rho_p - rho_g) V_p g.
umf: a bed of voidage eps fluidizes at the superficial U where the drag on its particles per bed
volume (with the pressure-gradient force) carries their buoyant weight,
    18 mu (1 - eps) F(eps, Re) U / (eps d^2) = (1 - eps)(rho_p - rho_g) g,   Re = rho_g d U / mu;
for Ergun: 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 (1-eps) rho_g U^2 / (eps^3 d) = (1-eps)(rho_p-rho_g) g.

    python3 docs/studies/drag_law_predictions.py terminal          # the settling study's particle, eps = 1
    python3 docs/studies/drag_law_predictions.py umf --eps 0.4255  # the paper's particles and gas
"""
import argparse
import math


def beetstra(eps, re):
    phi = 1.0 - eps
    f = 10.0 * phi / eps**2 + eps**2 * (1.0 + 1.5 * math.sqrt(phi))
    if re > 0.0:
        f += (0.413 * re / (24.0 * eps**2) * (1.0 / eps + 3.0 * eps * phi + 8.4 * re**-0.343)
              / (1.0 + 10.0**(3.0 * phi) * re**(-(1.0 + 4.0 * phi) / 2.0)))
    return f


def bisect(excess):
    lo, hi = 0.0, 1e-6
    while excess(hi) < 0.0:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if excess(mid) < 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def terminal(d, rho_p, rho_g, mu, g, eps):
    weight = (rho_p - rho_g) * math.pi * d**3 / 6.0 * g
    return bisect(lambda w: 3.0 * math.pi * mu * d * eps * beetstra(eps, rho_g * d * eps * w / mu) * w - weight)


def umf_beetstra(d, rho_p, rho_g, mu, g, eps):
    return bisect(lambda u: 18.0 * mu * (1.0 - eps) * beetstra(eps, rho_g * d * u / mu) * u / (eps * d * d)
                  - (1.0 - eps) * (rho_p - rho_g) * g)


def umf_ergun(d, rho_p, rho_g, mu, g, eps):
    phi = 1.0 - eps
    a = 1.75 * phi * rho_g / (eps**3 * d)
    b = 150.0 * mu * phi**2 / (eps**3 * d * d)
    c = phi * (rho_p - rho_g) * g
    return (-b + math.sqrt(b * b + 4.0 * a * c)) / (2.0 * a)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("what", choices=["terminal", "umf"])
    p.add_argument("--eps", type=float, default=None, help="porosity (terminal: 1; umf: 0.40)")
    p.add_argument("--d", type=float, default=None, help="particle diameter [m] (terminal: 2e-4; umf: 9.95e-4)")
    p.add_argument("--rho-p", type=float, default=None, help="particle density [kg/m^3] (terminal: 2500; umf: 667)")
    p.add_argument("--rho-g", type=float, default=None, help="fluid density [kg/m^3] (terminal: 1000; umf: 1.49)")
    p.add_argument("--mu", type=float, default=None, help="fluid viscosity [Pa s] (terminal: 1e-3; umf: 1e-5)")
    p.add_argument("--g", type=float, default=9.81, help="gravity [m/s^2]")
    a = p.parse_args()
    t = a.what == "terminal"
    d = a.d if a.d is not None else (2.0e-4 if t else 9.95e-4)
    rho_p = a.rho_p if a.rho_p is not None else (2500.0 if t else 667.0)
    rho_g = a.rho_g if a.rho_g is not None else (1000.0 if t else 1.49)
    mu = a.mu if a.mu is not None else (1.0e-3 if t else 1.0e-5)
    eps = a.eps if a.eps is not None else (1.0 if t else 0.40)
    if t:
        w = terminal(d, rho_p, rho_g, mu, a.g, eps)
        print(f"beetstra_2007 terminal velocity at eps = {eps}: {w:.12g} m/s (Re = {rho_g * d * eps * w / mu:.6g})")
    else:
        print(f"u_mf at eps = {eps}: beetstra_2007 {umf_beetstra(d, rho_p, rho_g, mu, a.g, eps):.6g} m/s, "
              f"ergun {umf_ergun(d, rho_p, rho_g, mu, a.g, eps):.6g} m/s")


if __name__ == "__main__":
    main()
