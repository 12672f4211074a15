// settling: {duration: s, time_constant: s} — damps all fluid velocities as
// v <- v exp(-dt / time_constant) until t = duration, then switches itself off.
//
// A weakly compressible column released from a uniform lattice at zero pressure falls by
// g H / c^2 of its height before the pressure holds it, and the acoustic ringing that follows
// is barely damped by the low-dissipation Riemann solver. Scenes that start from rest in
// equilibrium (a hydrostatic tank, a pre-filled basin) name this effect to reach that
// equilibrium quickly; the flow after `duration` is undamped.
#include <cmath>

#include "fluid_solver/fluid_effects_builtin.hpp"

namespace fluid {

namespace {
template <int D>
class SettlingEffect : public FluidEffect<D> {
 public:
  SettlingEffect(double duration, double time_constant)
      : duration_(duration), time_constant_(time_constant) {}
  std::string name() const override { return "settling"; }
  std::map<std::string, double> parameters() const override {
    return {{"duration", duration_}, {"time_constant", time_constant_}};
  }
  void after_acoustic_step(FluidSystem<D>& system, double time, double dt) override {
    if (time > duration_) return;
    const double factor = std::exp(-dt / time_constant_);
    for (auto& v : system.fluid().velocity) v *= factor;
  }

 private:
  double duration_;
  double time_constant_;
};
}  // namespace

template <int D>
std::unique_ptr<FluidEffect<D>> make_settling_effect(const sph::SceneNode& params,
                                                     FluidSystem<D>&) {
  const double duration = params.get_positive("duration");
  const double time_constant = params.get_positive_or("time_constant", duration / 20.0);
  return std::make_unique<SettlingEffect<D>>(duration, time_constant);
}

template std::unique_ptr<FluidEffect<2>> make_settling_effect<2>(const sph::SceneNode&,
                                                                 FluidSystem<2>&);
template std::unique_ptr<FluidEffect<3>> make_settling_effect<3>(const sph::SceneNode&,
                                                                 FluidSystem<3>&);

}  // namespace fluid
