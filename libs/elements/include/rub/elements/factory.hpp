#pragma once
// Builds elements from case-file tables. Neither solver knows an element class
// by name: cases calls these, solvers see only the Element contract.
//
// [[element]] keys by type (SI units; a DOF is a label "node.x" or "q3"; a node
// id is a string or an integer; [] marks an optional key and its default):
//   cubic_spring     dof | dofs = [a, b]; k3                       (textbook.hpp)
//   gap_spring       dof | dofs = [a, b]; gap; stiffness > 0       (contact when u > gap)
//   dashpot          dof | dofs = [a, b]; c >= 0                   (linear)
//   harmonic_force   dof; amplitude; [order = 1]; [phase = 0]
//   table_force      dof; file (CSV t, force); [scale = 1]        (loads.hpp)
//   unbalance        node (x, y); me >= 0 (kg m); [phase = 0]
//   gyroscopic       node (rx, ry); polar_inertia | ip >= 0 (kg m^2)   (gyroscopic.hpp)
//   centreline_snub  rotor (x, y); [stator = "ground" | node]; clearance >= 0;
//                    stiffness > 0; [friction = 0]; [radius > 0: regularised Coulomb
//                    on the sliding velocity, with slip_velocity = 1e-3 m/s]
//   annular_snub     rotor (x, y); blades >= 1; stiffness > 0 (per blade);
//                    clearance >= 0; [friction = 0]; [blade_angle = 0];
//                    [radius, slip_velocity as above];
//                    [profile = { kind = ..., ... } | profiles = [{...}, ...]]
//                      kinds and keys in casing_profile.hpp;
//                    [ring_nodes = [ids] (x, y each, >= 3) with ring_angles = [rad]
//                      or ring_start = rad (evenly spaced); absent: rigid casing]
// [damping] keys: rayleigh = { alpha >= 0, beta >= 0 }; modal = ratio | [ratios]
// (damping.hpp). Speed schedules: schedule.hpp.

#include <memory>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/params.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// One [[element]] table: params.string("type") selects the element. Every
// parameter is checked here; errors name the table's position and the key.
std::unique_ptr<Element> make_element(const Params& params, const LinearModel& model);

// The [damping] table: rayleigh = { alpha, beta } and/or modal = ratio | [ratios].
std::vector<std::unique_ptr<Element>> make_damping(const Params& damping, const LinearModel& model);

// The element types make_element knows, for messages and --help.
std::vector<std::string> element_types();

}  // namespace rub
