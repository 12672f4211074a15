// gravity: {g: [gx, gy(, gz)]} — a uniform body force, also the g of the wall pressure (Eq. 18).
#include "fluid_solver/fluid_effects_builtin.hpp"

namespace fluid {

namespace {
template <int D>
class GravityEffect : public FluidEffect<D> {
 public:
  explicit GravityEffect(const Vec<D>& g) : g_(g) {}
  std::string name() const override { return "gravity"; }
  std::map<std::string, double> parameters() const override {
    std::map<std::string, double> p;
    for (int k = 0; k < D; ++k) p["g" + std::to_string(k)] = g_[k];
    return p;
  }

 private:
  Vec<D> g_;
};
}  // namespace

template <int D>
std::unique_ptr<FluidEffect<D>> make_gravity_effect(const sph::SceneNode& params,
                                                    FluidSystem<D>& system) {
  const Vec<D> g = params.get_vec<D>("g");
  // The system adds gravity when it resets the prior acceleration each advection step.
  system.gravity = g;
  return std::make_unique<GravityEffect<D>>(g);
}

template std::unique_ptr<FluidEffect<2>> make_gravity_effect<2>(const sph::SceneNode&,
                                                                FluidSystem<2>&);
template std::unique_ptr<FluidEffect<3>> make_gravity_effect<3>(const sph::SceneNode&,
                                                                FluidSystem<3>&);

}  // namespace fluid
