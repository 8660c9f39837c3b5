#include "engine/brain/controller.h"
#include "engine/brain/ctrnn_controller.h"
#include "engine/brain/sims_controller.h"

namespace forage {
namespace {

template <typename Model>
class BuiltinFactory : public ControllerFactory {
 public:
  std::unique_ptr<const ControllerModel> Build(Wiring wiring) const override {
    return std::make_unique<Model>(std::move(wiring));
  }
};

}  // namespace

Registry<ControllerFactory>& Controllers() {
  static Registry<ControllerFactory>* registry = [] {
    auto* r = new Registry<ControllerFactory>();  // never destroyed: plugins may outlive main
    r->RegisterBuiltin(std::string(kSimsController),
                       "the paper's brain: 24 neuron types, synchronous updates (Sims 1994)",
                       std::make_shared<BuiltinFactory<SimsModel>>());
    r->RegisterBuiltin(std::string(kCtrnnController),
                       "continuous-time recurrent network, Euler-integrated (Beer 1995)",
                       std::make_shared<BuiltinFactory<CtrnnModel>>());
    return r;
  }();
  return *registry;
}

Result<std::unique_ptr<const ControllerModel>> BuildController(
    const Genome& genome, const Phenotype& phenotype, const SensorLayout& layout,
    const Knockout& knockout, const std::vector<uint32_t>& food_slots) {
  const ControllerFactory* factory = Controllers().FindComponent(genome.controller);
  if (factory == nullptr) {
    return Status::InvalidInput("no controller named '" + genome.controller +
                                "' is registered (expected " + Controllers().Names() + ")");
  }
  return factory->Build(Wiring::Build(genome, phenotype, layout, knockout, food_slots));
}

}  // namespace forage
