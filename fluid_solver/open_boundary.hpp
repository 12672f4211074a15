// Open boundaries of the fluid: inflow and outflow buffer zones named in the scene's `inlets:` and
// `outlets:` lists. Each is a fluid effect (so it rides on the effect hooks of the time loop);
// the particle count changes at the start of advection steps, before the neighbour search.
//
// Method: the buffer-zone conditions of Tafuni, Dominguez, Vacondio & Crespo 2018 (Comput.
// Methods Appl. Mech. Engrg. 342, 604-624; the DualSPHysics buffers) with the emitter/disposer
// particle bookkeeping of SPHinXsys (Zhang, Fan, Ren, Qian & Hu 2024, "Generalized and
// high-efficiency arbitrary-positioned buffer for SPH", arXiv:2406.16786):
//  - inlet: a buffer of whole lattice columns, at least one kernel support long, upstream of the
//    fluid. Buffer particles move rigidly with the prescribed velocity u(x, t) (velocity
//    Dirichlet); their pressure is the zero-order (Neumann) extrapolation of the fluid's: the mean
//    pressure of the fluid particles within one kernel support downstream of the buffer face
//    (Tafuni et al.'s extrapolation, to order zero and averaged over the section), so the inlet
//    fixes no pressure and the outlet alone sets its level. A buffer particle that crosses the
//    face is released into the fluid and a copy is emitted one buffer length upstream, which
//    keeps the lattice.
//  - outlet: fluid particles inside the outlet buffer take the velocity extrapolated to order
//    zero along the flow (the mean velocity of the fluid just upstream, per section bin of one
//    spacing) and move rigidly with it, and take the prescribed pressure p(x, t) + p_b (pressure
//    Dirichlet relative to the fluid's background pressure, density from Eq. 2); particles past
//    the buffer's downstream face are removed. Moving the buffer kinematically matters: its far
//    end has a truncated support, where a uniform pressure does not cancel in Eq. 3's pair sum,
//    and left to its pair forces the buffer would be pushed out and drain the fluid (measured:
//    7.7 % of the mass lost in 3 s of the cylinder channel with p_b = 1 Pa).
// Reflection: by default a prescribed velocity reflects an acoustic wave as a closed end does
// and a prescribed pressure as an open end does, so the weakly compressible start-up waves leave
// only through viscous damping. That is quick at Re = 10 (the Poiseuille test: density within
// 0.974 - 1.033 after the ramp) and slow at Re = 20 with nu = 1e-3 (the cylinder channel keeps
// density swings of +-4 % for seconds). `non_reflecting: {relaxation_time: tau}` on an inlet or
// an outlet makes it a characteristic boundary (acoustic_characteristics.hpp): measured on a
// plane front of 1 Pa (tests/fluid/test_open_boundary_reflection.cpp), the outlet's reflection
// falls from -0.96 to -0.27 and the inlet's from +1.30 to -0.35, independent of tau between
// 0.5 and 1000 s (so the residue comes from the wave's measurement next to the face, not from
// the relaxation). A non-reflecting inlet passes slow pressure changes as arriving waves and
// its inflow departs from the prescribed one for several tau (the cylinder channel with tau =
// 2 s: the pressure at the inlet fell from 1.9 to 1.1 Pa between t = 0.4 and 1.7 s and the
// inflow rose to 0.33 m/s against the prescribed 0.20); a non-reflecting outlet behind a
// prescribed velocity keeps the inflow.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fluid_solver/fluid_effect.hpp"
#include "sph/scene_common.hpp"

namespace fluid {

// What an open boundary carries from one step to the next besides its particles' fields (which
// the particle storage holds): its counters and its last extrapolated value, as they were after
// the last acoustic step (before the next step's emission and removal), the instant whose
// particles a checkpoint holds. A checkpoint saves it (open_boundary_checkpoint.hpp) so that a
// resumed run, which redoes the next step's advection stages, continues bit-identically.
class OpenBoundaryState {
 public:
  virtual ~OpenBoundaryState() = default;
  virtual std::map<std::string, double> state() const = 0;
  // Sets what state() returned; throws std::out_of_range if a value is missing.
  virtual void restore_state(const std::map<std::string, double>& values) = 0;
};

// Reads the scene's `inlets:` and `outlets:` (both optional) and returns one effect per entry.
// The buffers must lie inside the domain, be whole numbers of spacings long (the emitted copies
// continue the lattice) and at least one kernel support long. Throws sph::SceneError.
template <int D>
std::vector<std::unique_ptr<FluidEffect<D>>> build_open_boundaries(
    const sph::SceneNode& root, FluidSystem<D>& system, const sph::DomainSettings<D>& domain);

}  // namespace fluid
