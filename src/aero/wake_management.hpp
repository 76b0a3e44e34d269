#pragma once
/// \file
/// Far-wake management of the free-vortex model: the wake rows that have travelled beyond a
/// distance downstream stop costing a step that grows with the run.
///
/// A row (the bound line released at one step, convected since) is far once the mean of its
/// nodes' x_in is more than x_far = D * 2 R_max downstream of the rotor axis (D =
/// AeroParams::far_wake_diameters, R_max the blade path's largest radius). The mean, not every
/// node: the nodes at a troposkien's hubs sit on the axis, where the wake's own induction holds
/// them back, and one of them would keep a whole row (and every younger one) in. Rows are taken
/// oldest first and only while each is far, so the far wake stays a prefix of the lattice, and
/// the newest row (which the bound ring attaches to) is never taken. Then, per
/// AeroParams::far_wake:
///  - kDrop: the far rows are removed with the rings between them and the next row. The lattice
///    stays a set of closed rings (the new oldest row's spanwise filament carries minus the
///    circulation of its ring, wake.hpp), so Kelvin's theorem still holds; the dropped vorticity
///    induces nothing any more.
///  - kFreeze: BladeWake::frozen counts them; the model no longer evaluates the induced velocity
///    at their nodes and moves them with the free stream alone (no self-induction), while their
///    filaments still induce velocity everywhere else. The targets of a step stop growing; the
///    sources do not (the tree code's cost grows like their logarithm).
/// D <= 0 leaves the wake alone.
///
/// Usage (VortexModel::step, after the convection; max_radius = params.path->max_radius(),
/// computed once: the path is sampled 4000 times for it):
///   vawt::aero::manage_far_wake(state, params, max_radius);
#include "aero/params.hpp"
#include "aero/wake.hpp"

namespace vawt::aero {

/// Drops or freezes the far rows of every blade (see the file comment), the rotor's diameter
/// being 2 max_radius [m]; returns the rows dropped or newly frozen over all blades [-].
std::size_t manage_far_wake(WakeState& s, const AeroParams& p, double max_radius);

}  // namespace vawt::aero
