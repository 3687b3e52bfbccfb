#pragma once
// The state of one material point as the constitutive update sees it (method.md §6–7).
#include "shard/core/types.hpp"

namespace shard {

/// One material point. The SPH store keeps these fields as separate arrays; the integrator
/// gathers them into a PointState for the constitutive update and scatters the result.
struct PointState {
  double rho = 0;  // density, kg/m3
  double e = 0;    // specific internal energy, J/kg
  double P = 0;    // pressure (compression positive), Pa
  Deviator S;      // deviatoric stress, Pa (zero for hydrodynamic bodies)

  // JH-2 damage state; untouched by the other strength models.
  double D = 0;           // damage 0 (intact) … 1 (failed)
  double dP = 0;          // bulking pressure ΔP >= 0 (method.md §7 step 14)
  double eps_p = 0;       // accumulated equivalent plastic strain
  double sig_e = 0;       // σ_e^n, post-return equivalent stress of the last committed step
  double sig_e_prev = 0;  // σ_e^{n-1}, the one before (Table 1 step 5 lags on both)
  double damage_driver = 0;  // JH-2 plastic strain rate Δε_p/Δt of the last step, 1/s: the
                             // nonlocal damage's driver (jh2_strength.hpp)

  // Johnson–Cook bodies (materials/johnson_cook.hpp): D and eps_p above, and
  double temperature = 0;  // K (0: not tracked by this material)
};

/// How the JH-2 steps 5–15 are solved (interface.md `numerics.jh2_update`).
enum class Jh2Update {
  explicit_lagged,  // the paper's Table 1: σ_e and P lagged one step
  iterative         // steps 5–15 solved consistently within the step
};

}  // namespace shard
