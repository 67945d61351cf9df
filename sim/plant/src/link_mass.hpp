// The stand-in mass both plants give a massless link (so that they simulate the same arm).
#pragma once

namespace opspace::sim {

/// Mass given to a link described with zero mass (AKB link 1): Simbody drops the inertia of a
/// massless body. It sits on the link's own joint axis, so on link 1 it has no dynamic effect.
inline constexpr double kTinyMassKg = 1e-6;
/// (MuJoCo refuses a massless body; the MuJoCo plant uses the same stand-in.)

}  // namespace opspace::sim
