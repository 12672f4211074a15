#include "solid_solver/solid_system.hpp"

#include <limits>

namespace solid {

template <int D>
SolidBody<D>& SolidSystem<D>::add_body(BodySetup<D> setup) {
  bodies_.push_back(std::make_unique<SolidBody<D>>(std::move(setup)));
  body_pointers_.push_back(bodies_.back().get());
  return *bodies_.back();
}

template <int D>
SolidBody<D>* SolidSystem<D>::find_body(const std::string& name) {
  for (auto& body : bodies_)
    if (body->name() == name) return body.get();
  return nullptr;
}

template <int D>
void SolidSystem<D>::compute_forces(bool chains_changed, double step) {
  sph::StageTimers& timers = timers_ ? *timers_ : own_timers_;
  if (contact_) {
    auto scope = timers.scope("contact");
    contact_->compute(body_pointers_, chains_changed);
  }
  {
    auto scope = timers.scope("stress");
    for (auto* body : body_pointers_) body->compute_stress(step);
  }
  bool changed = false;
  {
    auto scope = timers.scope("fracture");
    for (auto* body : body_pointers_) changed = body->update_fracture() || changed;
  }
  chains_changed_ = changed;
  auto scope = timers.scope("forces");
  for (auto* body : body_pointers_) body->compute_acceleration(step);
}

template <int D>
void SolidSystem<D>::initialise() {
  for (auto* body : body_pointers_) body->drift(0.0);  // displacement field of the start
  compute_forces(true, 0.0);
}

template <int D>
SystemStepProposal SolidSystem<D>::propose_step() const {
  SystemStepProposal best;
  best.limit.step = std::numeric_limits<double>::infinity();
  for (const auto& body : bodies_) {
    const SolidTimeStep limit = body->time_step();
    if (limit.step < best.limit.step) best = {limit, body->name()};
  }
  return best;
}

template <int D>
void SolidSystem<D>::step(double dt) {
  sph::StageTimers& timers = timers_ ? *timers_ : own_timers_;
  {
    auto scope = timers.scope("integration");
    for (auto* body : body_pointers_) body->kick_and_drift(0.5 * dt, dt);
  }
  compute_forces(chains_changed_, dt);
  {
    auto scope = timers.scope("integration");
    for (auto* body : body_pointers_) body->kick(0.5 * dt);
  }
  time_ += dt;
  for (auto* body : body_pointers_) body->settle(time_, dt);
  ++steps_;
}

template <int D>
BodyEnergy SolidSystem<D>::total_energy() const {
  BodyEnergy total;
  for (const auto& body : bodies_) {
    const BodyEnergy e = body->energy();
    total.kinetic += e.kinetic;
    total.stored += e.stored;
    total.hourglass += e.hourglass;
    total.gravity_potential += e.gravity_potential;
    total.plastic_work += e.plastic_work;
    total.damping_work += e.damping_work;
    total.settling_work += e.settling_work;
    total.fracture_release += e.fracture_release;
  }
  return total;
}

template <int D>
double SolidSystem<D>::energy_balance() const {
  const BodyEnergy e = total_energy();
  return e.kinetic + e.stored + e.hourglass + e.gravity_potential + contact_energy() +
         e.plastic_work + e.damping_work + e.settling_work + e.fracture_release;
}

template class SolidSystem<2>;
template class SolidSystem<3>;

}  // namespace solid
