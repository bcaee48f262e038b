// hotbed — the cold-flow CFD-DEM part of a scene as an OpenFOAM v1912 DPMFoam case
// (`hotbed export openfoam SCENE DIR`).
//
// What is written (docs/scale-out.md, "OpenFOAM DPMFoam"):
//   system/blockMeshDict      one hex block = the scene's box and grid (grid.cells), one patch per
//                             box face named after the side (x_min, ..., z_max): `wall` where the
//                             particles have a wall (dem.box_walls), `cyclic` for periodic sides,
//                             `patch` otherwise
//   system/controlDict        DPMFoam, deltaT = time.dt_gas, endTime = time.end, ascii output every
//                             output.interval
//   system/fvSchemes, fvSolution, decomposeParDict (simple, --ranks subdomains)
//   constant/transportProperties (rho, nu = mu / rho), turbulenceProperties.gas (laminar), g
//   constant/kinematicCloudProperties   the cloud: the drag force closest to closures.drag, gravity,
//                             pairCollision with pairSpringSliderDashpot / wallSpringSliderDashpot
//                             (Hertz, b = 1.5; Tsuji damping alpha = sqrt(5) |ln e| / sqrt(ln^2 e +
//                             pi^2), which is hotbed's damped Hertz law), one manualInjection per
//                             particle diameter
//   constant/kinematicCloudPositions.N  the particle centres of diameter group N (%.17g)
//   0/U.gas, 0/p              velocity_inlet -> interstitialInletVelocity (superficial U), pressure_
//                             outlet -> p fixedValue p/rho (DPMFoam's p is kinematic), no_slip ->
//                             noSlip, free_slip -> slip, periodic -> cyclic
//   Allrun, README.md         how to run it (the OpenFOAM environment on Debian), what was carried
//                             over and everything that is not (heat: DPMFoam is isothermal)
// A scene DPMFoam cannot represent is refused with an InputError (exit code 2): no gas, no
// particles, a ramped inlet, plane walls inside the box, more than 64 particle sizes.
#pragma once

#include <string>
#include <vector>

#include "lib/interop/liggghts_export.h"

namespace hotbed {
class Scene;
}

namespace hotbed::interop {

struct OpenFoamExport {
  std::vector<ExportFile> files;          ///< paths relative to the case directory
  std::vector<std::string> not_carried;   ///< what the scene has that the DPMFoam case does not get
  std::vector<std::string> carried;       ///< what was carried over, one line each
  long particles = 0;
  int cells[3] = {0, 0, 0};
  long steps = 0;                         ///< gas steps (time.end / time.dt_gas)
  double dt = 0.0;                        ///< s (deltaT)
  std::string drag_model;                 ///< DPMFoam particle force ("" = no drag)
  bool frozen = false;                    ///< the scene's particles do not move (no particle_motion)
  double density_factor = 1.0;            ///< rho0 = density_factor * particles.density
  int ranks = 2;                          ///< numberOfSubdomains
};

/// The DPMFoam case of a scene (validated the way `hotbed run` validates it). `ranks` >= 1 is the
/// numberOfSubdomains of system/decomposeParDict. Throws InputError for a scene it cannot represent.
OpenFoamExport export_openfoam(const Scene& scene, int ranks = 2);

/// Tsuji's damping coefficient alpha of OpenFOAM's spring-slider-dashpot models that gives the
/// damped Hertz law of hotbed (and LIGGGHTS): eta_n = alpha sqrt(m* k_n) delta^(1/4) with
/// k_n = 4/3 E* sqrt(R*) equals 2 sqrt(5/6) |beta| sqrt(2 E* sqrt(R* delta) m*) when
/// alpha = sqrt(5) |beta|, beta = ln e / sqrt(ln^2 e + pi^2). e in (0, 1].
double tsuji_alpha(double restitution);

/// The per-particle drag coefficient c of DPMFoam's force F = c (U_gas - U_particle) [kg/s] for
/// the model named (ErgunWenYuDrag, WenYuDrag), written out from OpenFOAM v1912's definitions:
/// eps the gas fraction, slip |u - v| [m/s] (interstitial), rho, mu the gas, d the particle.
double openfoam_drag_coefficient(const std::string& model, double eps, double slip, double rho, double mu, double d);

}  // namespace hotbed::interop
