#pragma once
/// \file
/// The config's `fatigue` section (README "Fatigue"), read into post::FatigueSettings:
///
///   fatigue:
///     mean_stress: goodman            # goodman (default) | gerber | none
///     ultimate_strength_pa: 241e6     # S_u of the correction (default: 6063-T6 typical)
///     sn: {s_ref_pa: 68.9e6, n_ref: 5e8, m: 11.44}   # power law, or
///     # sn: {table: [[1e3, 217e6], [5e8, 68.9e6]]}   # (N, amplitude Pa) points
///     wind: {mean_mps: 6, shape: 2}   # Weibull (shape 2: Rayleigh, the default), or
///     # wind: {hours: [[5, 1200], [7, 900]]}         # (wind speed m/s, hours per year)
///
/// Errors are core::InputError naming the key path, the value and what was expected.
///
/// Usage:
///   post::FatigueSettings f = vawt::io::read_fatigue(root.optional_child("fatigue"));
#include <optional>

#include "io/yaml_reader.hpp"
#include "post/fatigue_params.hpp"

namespace vawt::io {

/// Reads and validates the section; absent: the defaults with `enabled` false.
post::FatigueSettings read_fatigue(const std::optional<Node>& node);

}  // namespace vawt::io
