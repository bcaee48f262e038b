// hotbed — bed diagnostics of a coupled state, one definition each (used by `hotbed run`, the
// coupled verification cases and the tutorials).
#pragma once

#include "lib/sim/state.h"

namespace hotbed::sim {

/// Height below which 99 % of the particle tops (z + R) lie [m]: the bed surface, ignoring the
/// particles splashed above it.
double bed_height_99(const State& s);

/// Mean gas porosity over the cells whose centre lies below bed_height_99 [-] (the paper's
/// "bed voidage"; `height`, if given, receives the bed height).
double bed_voidage(const State& s, double* height = nullptr);

/// Pressure drop of the gas [Pa] from the inlet face (z_min, the bottom cell's plane average
/// extrapolated linearly to the face) to the top cell's centre.
double pressure_drop(const State& s);

/// Weight per area of the gas column between the inlet face and the top cell's centre [Pa]:
/// rho_g |g_z| sum_k <eps>_k dz (plane averages). pressure_drop minus this is what the particles
/// weigh on the gas.
double gas_column_weight(const State& s);

}  // namespace hotbed::sim
